// Per-target bodies of AccumulateSplats and AccumulateGaussianSplats (Highway's skeleton
// pattern, as core/filter_simd.cpp).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/film_splat_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include "core/film_splat_simd.h"
#include "core/filter_gaussian-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Largest footprint (2 ceil(64) + 4) times two, rounded up to the widest vector.
constexpr size_t kMaxSlots = 2 * 132 + HWY_MAX_BYTES / sizeof(float);

// One span's sums: a pixel's four sums in vectors of up to four lanes (two halves for double
// on 128-bit targets, one lane at a time on the scalar target).
template <typename T>
HWY_INLINE void AccumulateSpan(T* sums, size_t width, const SplatSpan& span, const float* wx, const float* wy) {
  const hn::CappedTag<T, 4> d;
  const size_t N = hn::Lanes(d);
  HWY_ALIGN T colour[4] = {T(span.r), T(span.g), T(span.b), T(1)};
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

template <typename T>
void AccumulateSplatsT(T* sums, size_t width, const SplatSpan* spans, size_t count, const float* weights,
                       size_t stride, size_t yOffset) {
  for (size_t s = 0; s < count; ++s) {
    const float* wx = weights + s * stride;
    AccumulateSpan(sums, width, spans[s], wx, wx + yOffset);
  }
}

// Slots [0, maxFootprint) hold the column offsets (x0 + k) + 0.5 - px, the next maxFootprint
// the row offsets: the same float operations as the scalar film, so the same weights.
template <typename T>
void AccumulateGaussianSplatsT(T* sums, size_t width, const SplatSpan* spans, size_t count,
                               const GaussianParams& g, size_t maxFootprint) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const size_t N = hn::Lanes(df);
  const size_t slots = 2 * maxFootprint;
  HWY_ALIGN float w[kMaxSlots];
  const auto iota = hn::Iota(di, 0);
  const auto half = hn::Set(df, 0.5f);
  const auto rowStart = hn::Set(di, int32_t(maxFootprint));
  for (size_t s = 0; s < count; ++s) {
    const SplatSpan& span = spans[s];
    const auto x0 = hn::Set(di, span.x0), y0 = hn::Sub(hn::Set(di, span.y0), rowStart);
    const auto px = hn::Set(df, span.px), py = hn::Set(df, span.py);
    for (size_t k = 0; k < slots; k += N) {
      const auto slot = hn::Add(iota, hn::Set(di, int32_t(k)));
      const auto isColumn = hn::Lt(slot, rowStart);
      const auto pixel = hn::Add(slot, hn::IfThenElse(isColumn, x0, y0));
      const auto p = hn::IfThenElse(hn::RebindMask(df, isColumn), px, py);
      const auto offset = hn::Sub(hn::Add(hn::ConvertTo(df, pixel), half), p);
      hn::Store(GaussianWeightLanes(df, g.alpha, g.offset, g.radius, offset), df, w + k);
    }
    AccumulateSpan(sums, width, span, w, w + maxFootprint);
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
void GaussianDoubleImpl(double* sums, size_t width, const SplatSpan* spans, size_t count,
                        const GaussianParams& g, size_t maxFootprint) {
  AccumulateGaussianSplatsT(sums, width, spans, count, g, maxFootprint);
}
void GaussianFloatImpl(float* sums, size_t width, const SplatSpan* spans, size_t count, const GaussianParams& g,
                       size_t maxFootprint) {
  AccumulateGaussianSplatsT(sums, width, spans, count, g, maxFootprint);
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(AccumulateDoubleImpl);
HWY_EXPORT(AccumulateFloatImpl);
HWY_EXPORT(GaussianDoubleImpl);
HWY_EXPORT(GaussianFloatImpl);
void AccumulateSplats(double* sums, size_t width, const SplatSpan* spans, size_t count, const float* weights,
                      size_t stride, size_t yOffset) {
  HWY_DYNAMIC_DISPATCH(AccumulateDoubleImpl)(sums, width, spans, count, weights, stride, yOffset);
}
void AccumulateSplats(float* sums, size_t width, const SplatSpan* spans, size_t count, const float* weights,
                      size_t stride, size_t yOffset) {
  HWY_DYNAMIC_DISPATCH(AccumulateFloatImpl)(sums, width, spans, count, weights, stride, yOffset);
}
void AccumulateGaussianSplats(double* sums, size_t width, const SplatSpan* spans, size_t count,
                              const GaussianParams& g, size_t maxFootprint) {
  HWY_DYNAMIC_DISPATCH(GaussianDoubleImpl)(sums, width, spans, count, g, maxFootprint);
}
void AccumulateGaussianSplats(float* sums, size_t width, const SplatSpan* spans, size_t count,
                              const GaussianParams& g, size_t maxFootprint) {
  HWY_DYNAMIC_DISPATCH(GaussianFloatImpl)(sums, width, spans, count, g, maxFootprint);
}
}  // namespace wf
#endif  // HWY_ONCE
