#include "core/bounded_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "core/error.h"
#include "core/memory_budget.h"

namespace wf {
namespace {

// What a stat mode is, for "not a regular file (a FIFO)".
const char* FileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

void CheckMode(mode_t mode) {
  if (S_ISDIR(mode)) throw Error("Is a directory");
  if (!S_ISREG(mode)) throw Error(fmt::format("not a regular file ({})", FileKind(mode)));
}

// Closes the descriptor on every way out.
struct FileDescriptor {
  int fd;
  ~FileDescriptor() {
    if (fd >= 0) close(fd);
  }
};

}  // namespace

void CheckRegularFile(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw Error(std::strerror(errno));
  CheckMode(st.st_mode);
}

std::string ReadBoundedFile(const std::string& path, uint64_t maxBytes) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer before fstat can refuse it.
  const FileDescriptor file{open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) throw Error(std::strerror(errno));
  struct stat st {};
  if (fstat(file.fd, &st) != 0) throw Error(std::strerror(errno));
  CheckMode(st.st_mode);
  const uint64_t size = uint64_t(st.st_size);
  if (size > maxBytes)
    throw Error(fmt::format("the file has {}; at most {} are read", FormatBytes(size), FormatBytes(maxBytes)));
  std::string text(size_t(size), '\0');
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = read(file.fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(std::strerror(errno));
    if (n == 0) break;  // shrunk meanwhile: what is there is the file
    done += size_t(n);
  }
  text.resize(done);
  char extra = 0;
  ssize_t n;
  while ((n = read(file.fd, &extra, 1)) < 0 && errno == EINTR) {
  }
  if (n > 0) throw Error("the file grew while it was read (is it still being written?)");
  return text;
}

}  // namespace wf
