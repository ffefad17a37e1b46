#pragma once
// Structure-of-arrays storage: each column is its own 64-byte aligned array whose capacity is
// rounded up to a multiple of kLaneCapacity, so SIMD kernels can process whole vectors with no
// tail code (the padding lanes hold valid but unused values).

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <utility>

#include "core/aligned_allocator.h"

namespace wf {

/// Widest SIMD vector we target (AVX-512: 16 floats). Capacities are multiples of this.
inline constexpr size_t kLaneCapacity = 16;

inline constexpr size_t RoundUpToLanes(size_t n) {
  return (n + kLaneCapacity - 1) / kLaneCapacity * kLaneCapacity;
}

/// One 64-byte aligned column of trivially copyable T. Contents are uninitialised after Resize.
///
/// Columns of 1 MB and more (the wavefront's per-sample columns) sit on 2 MB huge pages
/// (core/aligned_allocator.h). Aligned alike, element i of every such column would fall in the
/// same cache set, and the camera stage writes five of them side by side; so each big column
/// starts a different number of 4 KB + 64 bytes into its block (16 colours in turn). The
/// default wavefront's 1 MB columns still take one 2 MB page each.
template <class T>
class Column {
 public:
  Column() = default;
  explicit Column(size_t capacity) { Reserve(capacity); }
  Column(Column&& o) noexcept
      : block_(std::move(o.block_)),
        data_(std::exchange(o.data_, nullptr)),
        capacity_(std::exchange(o.capacity_, 0)) {}
  Column& operator=(Column&& o) noexcept {
    block_ = std::move(o.block_);
    data_ = std::exchange(o.data_, nullptr);
    capacity_ = std::exchange(o.capacity_, 0);
    return *this;
  }

  /// Makes room for at least `capacity` elements (rounded up to lanes); old contents are lost.
  void Reserve(size_t capacity) {
    const size_t n = RoundUpToLanes(capacity);
    if (n <= capacity_) return;
    const size_t bytes = n * sizeof(T);
    const size_t offset = bytes >= kHugePage / 2 ? NextColour() * kColourStep : 0;
    block_.reset(static_cast<char*>(AllocateAligned(bytes + offset)));
    data_ = reinterpret_cast<T*>(block_.get() + offset);
    capacity_ = n;
  }
  void Fill(T value, size_t count) {
    for (size_t i = 0; i < count; ++i) data_[i] = value;
  }
  size_t Capacity() const { return capacity_; }
  size_t Bytes() const { return capacity_ * sizeof(T); }
  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](size_t i) { return data_[i]; }
  const T& operator[](size_t i) const { return data_[i]; }

 private:
  static constexpr size_t kColourStep = 4096 + 64;  // a page and a line: other L1 and L2 sets
  static size_t NextColour() {
    static std::atomic<unsigned> next{0};
    return next.fetch_add(1, std::memory_order_relaxed) % 16;
  }
  struct Free {
    void operator()(char* p) const { std::free(p); }
  };
  std::unique_ptr<char, Free> block_;
  T* data_ = nullptr;
  size_t capacity_ = 0;
};

}  // namespace wf
