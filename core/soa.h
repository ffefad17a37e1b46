#pragma once
// Structure-of-arrays storage: each column is its own 64-byte aligned array whose capacity is
// rounded up to a multiple of kLaneCapacity, so SIMD kernels can process whole vectors with no
// tail code (the padding lanes hold valid but unused values).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>

#include "core/aligned_allocator.h"

namespace wf {

/// Widest SIMD vector we target (AVX-512: 16 floats). Capacities are multiples of this.
inline constexpr size_t kLaneCapacity = 16;

inline constexpr size_t RoundUpToLanes(size_t n) {
  return (n + kLaneCapacity - 1) / kLaneCapacity * kLaneCapacity;
}

/// One 64-byte aligned column of trivially copyable T. Contents are uninitialised after Resize.
template <class T>
class Column {
 public:
  Column() = default;
  explicit Column(size_t capacity) { Reserve(capacity); }
  Column(Column&&) noexcept = default;
  Column& operator=(Column&&) noexcept = default;

  /// Makes room for at least `capacity` elements (rounded up to lanes); old contents are lost.
  void Reserve(size_t capacity) {
    const size_t n = RoundUpToLanes(capacity);
    if (n <= capacity_) return;
    data_.reset(static_cast<T*>(AllocateAligned(n * sizeof(T))));
    capacity_ = n;
  }
  void Fill(T value, size_t count) {
    for (size_t i = 0; i < count; ++i) data_.get()[i] = value;
  }
  size_t Capacity() const { return capacity_; }
  size_t Bytes() const { return capacity_ * sizeof(T); }
  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }
  T& operator[](size_t i) { return data_.get()[i]; }
  const T& operator[](size_t i) const { return data_.get()[i]; }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T, Free> data_;
  size_t capacity_ = 0;
};

}  // namespace wf
