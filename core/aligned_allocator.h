#pragma once
// A std::allocator that aligns to a cache line: big buffers that SIMD code reads and writes a
// vector at a time (the film's sums) then never split a vector over two lines. (A plain
// std::vector's large blocks come from mmap with a 16-byte header: every 64-byte vector of
// such a buffer straddled two lines.)

#include <cstddef>
#include <new>

namespace wf {

template <typename T, size_t kAlign = 64>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() = default;
  template <typename U>
  AlignedAllocator(const AlignedAllocator<U, kAlign>&) {}  // NOLINT(google-explicit-constructor)
  T* allocate(size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(kAlign))); }
  void deallocate(T* p, size_t) { ::operator delete(p, std::align_val_t(kAlign)); }
  template <typename U>
  struct rebind {
    using other = AlignedAllocator<U, kAlign>;
  };
  friend bool operator==(const AlignedAllocator&, const AlignedAllocator&) { return true; }
};

}  // namespace wf
