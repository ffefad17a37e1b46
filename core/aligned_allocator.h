#pragma once
// Allocation of big SIMD buffers (the film's sums, queue and sample columns).
//  - Aligned to a cache line: a vector of 64 bytes never straddles two lines. (A plain
//    std::vector's large blocks come from mmap with a 16-byte header: every 64-byte vector of
//    such a buffer straddled two lines.)
//  - From 1 MB up, rounded up to whole 2 MB transparent huge pages where the kernel offers them
//    (madvise): a render touches tens of MB of fresh buffers, and first touches cost much
//    less within huge pages than a fault per 4 KB page (docs/performance.md). The
//    wavefront's 1 MB sample columns are the reason for 1 MB, not 2: they then take twice
//    their size in memory, the price of ~1800 faults fewer.

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>

namespace wf {

inline constexpr size_t kHugePage = size_t(2) << 20;

/// At least `bytes` (rounded up to 64, or from 1 MB up to a multiple of 2 MB), aligned to 64
/// (2 MB); free with std::free. Throws std::bad_alloc.
inline void* AllocateAligned(size_t bytes) {
  const bool huge = bytes >= kHugePage / 2;  // from 1 MB
  const size_t align = huge ? kHugePage : 64;
  const size_t rounded = (bytes + align - 1) / align * align;
  void* p = std::aligned_alloc(align, rounded > 0 ? rounded : align);
  if (!p) throw std::bad_alloc();
  if (huge) madvise(p, rounded, MADV_HUGEPAGE);  // a hint: without THP it changes nothing
  return p;
}

/// A std::allocator over AllocateAligned.
template <typename T>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() = default;
  template <typename U>
  AlignedAllocator(const AlignedAllocator<U>&) {}  // NOLINT(google-explicit-constructor)
  T* allocate(size_t n) { return static_cast<T*>(AllocateAligned(n * sizeof(T))); }
  void deallocate(T* p, size_t) { std::free(p); }
  friend bool operator==(const AlignedAllocator&, const AlignedAllocator&) { return true; }
};

}  // namespace wf
