#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "core/error.h"

namespace wf {
namespace {

// A per-process counter keeps temporaries of concurrent writers in one process apart; the pid
// keeps different processes (distributed renders sharing a directory) apart.
std::string TempPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return fmt::format("{}.tmp-{}-{}", path, static_cast<long>(::getpid()), counter++);
}

// Flushes the file contents to disk before the rename, so that after a power failure the
// target is either the old file or the complete new one, never an empty one.
void SyncFile(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;  // The rename still gives atomicity against errors; durability is a bonus.
  ::fsync(fd);
  ::close(fd);
}

void RemoveQuietly(const std::string& path) {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

}  // namespace

void WriteFileAtomically(const std::string& path,
                         const std::function<void(const std::string& tempPath)>& write) {
  const std::string temp = TempPathFor(path);

  // Create the temporary first: this turns "directory missing / not writable" into a clear
  // errno message about the target, instead of a library's message about the temporary name.
  if (std::FILE* probe = std::fopen(temp.c_str(), "wb")) {
    std::fclose(probe);
  } else {
    throw Error(fmt::format("cannot write '{}': {}", path, std::strerror(errno)));
  }

  try {
    write(temp);
  } catch (const Error&) {
    RemoveQuietly(temp);
    throw;
  } catch (const std::exception& e) {
    RemoveQuietly(temp);
    throw Error(fmt::format("cannot write '{}': {}", path, e.what()));
  } catch (...) {
    RemoveQuietly(temp);
    throw Error(fmt::format("cannot write '{}': unknown error", path));
  }

  SyncFile(temp);
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    RemoveQuietly(temp);
    throw Error(fmt::format("cannot write '{}': rename failed: {}", path, ec.message()));
  }
}

}  // namespace wf
