#include "core/memory_budget.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "core/error.h"

namespace wf {
namespace {

std::atomic<uint64_t> gLimitOverride{0};

uint64_t PhysicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && pageSize > 0 ? uint64_t(pages) * uint64_t(pageSize) : 0;
}

// The cgroup v2 (memory.max) or v1 (memory.limit_in_bytes) limit of this process's group, or 0.
// Only the root of the mounted hierarchy is read: inside a container that is the container's.
uint64_t CgroupLimitBytes() {
  for (const char* path : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(path);
    std::string text;
    if (!(in >> text) || text == "max") continue;
    try {
      return std::stoull(text);
    } catch (const std::exception&) {
      continue;
    }
  }
  return 0;
}

}  // namespace

uint64_t MemoryLimitBytes() {
  if (const uint64_t o = gLimitOverride.load()) return o;
  static const uint64_t machine = [] {
    const uint64_t physical = PhysicalMemoryBytes(), group = CgroupLimitBytes();
    return group > 0 && (physical == 0 || group < physical) ? group : physical;
  }();
  return machine > 0 ? machine : ~uint64_t(0);  // unknown: nothing is refused
}

void SetMemoryLimit(uint64_t bytes) { gLimitOverride.store(bytes); }

std::string FormatBytes(uint64_t bytes) {
  static const char* const kUnits[] = {"bytes", "KB", "MB", "GB", "TB", "PB", "EB"};
  double v = double(bytes);
  int unit = 0;
  while (v >= 1024 && unit < 6) v /= 1024, ++unit;
  if (unit == 0) return fmt::format("{} bytes", bytes);
  // Three significant digits ("1.5 GB", "23.4 GB"), whole units from 100 ("596 GB").
  return v < 100 ? fmt::format("{:.3g} {}", v, kUnits[unit]) : fmt::format("{:.0f} {}", v, kUnits[unit]);
}

void CheckFitsInMemory(const std::string& what, uint64_t bytes) {
  const uint64_t limit = MemoryLimitBytes();
  if (bytes > limit)
    throw Error(fmt::format("{} needs {}; this machine has {}", what, FormatBytes(bytes), FormatBytes(limit)));
}

}  // namespace wf
