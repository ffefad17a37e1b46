#include "core/content_hash.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"

namespace wf {

void ContentHash::Add(const void* data, size_t size) {
  constexpr uint64_t kPrime = 0x100000001b3ull;  // the FNV-1a 64-bit prime
  const auto* p = static_cast<const unsigned char*>(data);
  uint64_t h = state_;
  for (size_t i = 0; i < size; ++i) h = (h ^ p[i]) * kPrime;
  state_ = h;
}

void ContentHash::AddField(const std::string& s) {
  Add(s.data(), s.size());
  const uint64_t n = s.size();
  Add(&n, sizeof n);
}

void ContentHash::AddFile(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error(fmt::format("cannot read '{}' to hash it: {}", path, std::strerror(errno)));
  std::vector<unsigned char> buffer(size_t(1) << 20);
  uint64_t total = 0;
  size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), f)) > 0) {
    Add(buffer.data(), n);
    total += n;
  }
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw Error(fmt::format("cannot read '{}' to hash it: read error", path));
  Add(&total, sizeof total);
}

std::string ContentHash::Hex() const { return fmt::format("{:016x}", state_); }

}  // namespace wf
