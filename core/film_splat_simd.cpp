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

// Largest footprint (2 ceil(64) + 4); twice that, plus a vector, holds a span's weights.
constexpr size_t kMaxFootprint = 132;
constexpr size_t kMaxSlots = 2 * kMaxFootprint + HWY_MAX_BYTES / sizeof(float);

// A span's sums, P = N / 4 pixels per vector of N lanes (two pixels of double or four of
// float on AVX-512): each lane holds one of a pixel's four sums, the column weights are spread
// over the lanes once per span (lane i takes column i / 4), and a row costs two multiplies and
// an add per vector. A last, partial vector is masked so that it never touches the pixel after
// the footprint. Each sum takes w c in one fused multiply-add (the weight channel's c = 1 adds
// w exactly), as the grid's gather does. Everything a span needs is built from vectors, never
// from scalar stores that a vector load would wait for. Targets whose vectors hold less than
// one pixel take a pixel at a time. wx must be readable N floats past the footprint (the
// weight buffers are padded).
template <typename T>
class SpanAccumulator {
 public:
  SpanAccumulator() {
    if constexpr (kWide) {
      const hn::RebindToSigned<D> di;
      const auto lane = hn::Iota(di, 0);
      index_ = hn::IndicesFromVec(d_, hn::ShiftRight<2>(lane));
      const auto channel = hn::And(lane, hn::Set(di, 3));
      isR_ = hn::RebindMask(d_, hn::Eq(channel, hn::Zero(di)));
      isG_ = hn::RebindMask(d_, hn::Eq(channel, hn::Set(di, 1)));
      isB_ = hn::RebindMask(d_, hn::Eq(channel, hn::Set(di, 2)));
    }
  }

  void operator()(T* sums, size_t width, const SplatSpan& span, const float* wx, const float* wy) const {
    if constexpr (kWide) {
      const size_t P = hn::Lanes(d_) / 4;
      hn::Vec<D> spread[kMaxFootprint / 2 + 1];
      for (size_t g = 0; g < Groups(span); ++g) spread[g] = hn::TableLookupLanes(Columns(wx + g * P), index_);
      AddRows(sums, width, span, spread, [&](uint32_t y) { return hn::Set(d_, T(wy[y])); });
    } else {
      const hn::CappedTag<T, 4> d4;
      const size_t N = hn::Lanes(d4);
      HWY_ALIGN T colour[4] = {T(span.r), T(span.g), T(span.b), T(1)};
      for (uint32_t y = 0; y < span.ny; ++y) {
        T* cell = sums + 4 * (span.firstPixel + y * width);
        const T weightY = T(wy[y]);
        for (uint32_t x = 0; x < span.nx; ++x, cell += 4) {
          const auto w = hn::Set(d4, T(wx[x]) * weightY);
          for (size_t k = 0; k < 4; k += N)
            hn::StoreU(hn::MulAdd(w, hn::Load(d4, colour + k), hn::LoadU(d4, cell + k)), d4, cell + k);
        }
      }
    }
  }

  /// The same sums with the span's weights still in a register: wv holds the columns in lanes
  /// [0, yOffset) and the rows from lane yOffset (the fused gaussian, footprints up to 8 wide):
  /// no store and reload of weights on the way.
  template <class VF>
  void FromLanes(T* sums, size_t width, const SplatSpan& span, VF wv, size_t yOffset) const {
    if constexpr (kWide) {
      const hn::DFromV<VF> df;
      const hn::RebindToSigned<decltype(df)> dfi;
      const hn::RebindToSigned<D> di;
      const size_t P = hn::Lanes(d_) / 4;
      const auto columns = Widen(wv);
      const auto lane = hn::ShiftRight<2>(hn::Iota(di, 0));
      hn::Vec<D> spread[4];  // yOffset <= 8 columns: at most four vectors
      for (size_t g = 0; g < Groups(span); ++g)
        spread[g] = hn::TableLookupLanes(columns, hn::IndicesFromVec(d_, hn::Add(lane, hn::Set(di, int32_t(g * P)))));
      AddRows(sums, width, span, spread, [&](uint32_t y) {
        return Widen(hn::TableLookupLanes(wv, hn::IndicesFromVec(df, hn::Set(dfi, int32_t(yOffset + y)))));
      });
    }
  }

  static constexpr bool Wide() { return kWide; }

 private:
  using D = hn::ScalableTag<T>;
  static constexpr size_t kMaxLanes = hn::MaxLanes(D());
  static constexpr bool kWide = kMaxLanes >= 8 && kMaxLanes <= 16;
  using M = hn::Mask<D>;
  using I = decltype(hn::IndicesFromVec(D(), hn::Zero(hn::RebindToSigned<D>())));

  // Vectors of P pixels a footprint row takes.
  size_t Groups(const SplatSpan& span) const {
    const size_t P = hn::Lanes(d_) / 4;
    return (span.nx + P - 1) / P;
  }
  // Every row's sums from the spread column weights (Groups(span) vectors) and rowWeight(y),
  // the row's weight on every lane: two multiplies and an add per vector, the last one masked.
  template <class RowWeight>
  void AddRows(T* sums, size_t width, const SplatSpan& span, const hn::Vec<D>* spread, RowWeight rowWeight) const {
    const size_t N = hn::Lanes(d_), P = N / 4;
    const auto c = Colour(span);
    const size_t groups = Groups(span), full = span.nx / P;
    const auto tail = hn::FirstN(d_, 4 * (span.nx - full * P));
    for (uint32_t y = 0; y < span.ny; ++y) {
      T* cell = sums + 4 * (span.firstPixel + y * width);
      const auto weightY = rowWeight(y);
      for (size_t g = 0; g < groups; ++g, cell += N) {
        // One fused multiply-add per sum (w c + sum, rounded once), as the grid's gather.
        const auto w = hn::Mul(spread[g], weightY);
        if (g < full) hn::StoreU(hn::MulAdd(w, c, hn::LoadU(d_, cell)), d_, cell);
        else hn::BlendedStore(hn::MulAdd(w, c, hn::MaskedLoad(tail, d_, cell)), tail, d_, cell);
      }
    }
  }
  // (r, g, b, 1) repeated over the lanes.
  hn::Vec<D> Colour(const SplatSpan& span) const {
    return hn::IfThenElse(isR_, hn::Set(d_, T(span.r)),
                          hn::IfThenElse(isG_, hn::Set(d_, T(span.g)),
                                         hn::IfThenElse(isB_, hn::Set(d_, T(span.b)), hn::Set(d_, T(1)))));
  }
  // The first N float lanes of v in T.
  template <class VF>
  hn::Vec<D> Widen(VF v) const {
    if constexpr (sizeof(T) == sizeof(float)) {
      return v;
    } else {
      return hn::PromoteTo(d_, hn::LowerHalf(v));
    }
  }
  // N column weights from wx in T (lanes past the footprint are read but never used).
  hn::Vec<D> Columns(const float* wx) const {
    if constexpr (sizeof(T) == sizeof(float)) {
      return hn::LoadU(d_, wx);
    } else {
      return hn::PromoteTo(d_, hn::LoadU(hn::Rebind<float, D>(), wx));
    }
  }

  D d_;
  I index_;
  M isR_, isG_, isB_;
};

template <typename T>
void AccumulateSplatsT(T* sums, size_t width, const SplatSpan* spans, size_t count, const float* weights,
                       size_t stride, size_t yOffset) {
  const SpanAccumulator<T> accumulate;
  for (size_t s = 0; s < count; ++s) {
    const float* wx = weights + s * stride;
    accumulate(sums, width, spans[s], wx, wx + yOffset);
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
  const SpanAccumulator<T> accumulate;
  // Nori's default gaussian (radius 2: footprints up to 8 pixels) fits one 16-lane vector of
  // slots: its weights never leave the register.
  const bool inRegister = SpanAccumulator<T>::Wide() && N == 16 && slots <= N;
  WithGaussianLanes(df, g.alpha, g.offset, g.radius, [&](const auto& gaussian) {
    for (size_t s = 0; s < count; ++s) {
      const SplatSpan& span = spans[s];
      const auto x0 = hn::Set(di, span.x0), y0 = hn::Sub(hn::Set(di, span.y0), rowStart);
      const auto px = hn::Set(df, span.px), py = hn::Set(df, span.py);
      auto weights = [&](size_t k) {
        const auto slot = hn::Add(iota, hn::Set(di, int32_t(k)));
        const auto isColumn = hn::Lt(slot, rowStart);
        const auto pixel = hn::Add(slot, hn::IfThenElse(isColumn, x0, y0));
        const auto p = hn::IfThenElse(hn::RebindMask(df, isColumn), px, py);
        return gaussian(hn::Sub(hn::Add(hn::ConvertTo(df, pixel), half), p));
      };
      if (inRegister) {
        accumulate.FromLanes(sums, width, span, weights(0), maxFootprint);
        continue;
      }
      for (size_t k = 0; k < slots; k += N) hn::Store(weights(k), df, w + k);
      accumulate(sums, width, span, w, w + maxFootprint);
    }
  });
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
