// Per-target bodies of AccumulateSplats (Highway's skeleton pattern, as core/filter_simd.cpp).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/film_splat_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include "core/film_splat_simd.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// A pixel's four sums in vectors of up to four lanes (two halves for double on 128-bit
// targets, one lane at a time on the scalar target).
template <typename T>
void AccumulateSplatsT(T* sums, size_t width, const SplatSpan* spans, size_t count, const float* weights,
                       size_t stride, size_t yOffset) {
  const hn::CappedTag<T, 4> d;
  const size_t N = hn::Lanes(d);
  for (size_t s = 0; s < count; ++s) {
    const SplatSpan& span = spans[s];
    HWY_ALIGN T colour[4] = {T(span.r), T(span.g), T(span.b), T(1)};
    const float* wx = weights + s * stride;
    const float* wy = wx + yOffset;
    for (uint32_t y = 0; y < span.ny; ++y) {
      T* cell = sums + 4 * (span.firstPixel + y * width);
      const T weightY = T(wy[y]);
      for (uint32_t x = 0; x < span.nx; ++x, cell += 4) {
        const auto w = hn::Set(d, T(wx[x]) * weightY);
        for (size_t c = 0; c < 4; c += N)
          hn::StoreU(hn::Add(hn::LoadU(d, cell + c), hn::Mul(w, hn::Load(d, colour + c))), d, cell + c);
      }
    }
  }
}

void AccumulateDoubleImpl(double* sums, size_t width, const SplatSpan* spans, size_t count,
                          const float* weights, size_t stride, size_t yOffset) {
  AccumulateSplatsT(sums, width, spans, count, weights, stride, yOffset);
}
void AccumulateFloatImpl(float* sums, size_t width, const SplatSpan* spans, size_t count, const float* weights,
                         size_t stride, size_t yOffset) {
  AccumulateSplatsT(sums, width, spans, count, weights, stride, yOffset);
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(AccumulateDoubleImpl);
HWY_EXPORT(AccumulateFloatImpl);
void AccumulateSplats(double* sums, size_t width, const SplatSpan* spans, size_t count, const float* weights,
                      size_t stride, size_t yOffset) {
  HWY_DYNAMIC_DISPATCH(AccumulateDoubleImpl)(sums, width, spans, count, weights, stride, yOffset);
}
void AccumulateSplats(float* sums, size_t width, const SplatSpan* spans, size_t count, const float* weights,
                      size_t stride, size_t yOffset) {
  HWY_DYNAMIC_DISPATCH(AccumulateFloatImpl)(sums, width, spans, count, weights, stride, yOffset);
}
}  // namespace wf
#endif  // HWY_ONCE
