// Per-target bodies of WarpBatch (Highway's skeleton pattern): foreach_target.h compiles this
// file once per SIMD target, HWY_EXPORT builds the table and HWY_DYNAMIC_DISPATCH picks the
// best target at run time.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/warp_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include "core/warp-inl.h"
#include "core/warp_simd.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;

// One vector (or one lane) of warp T starting at index i. Templated on the tag so the loop
// below runs full vectors with the native tag and the tail with a one-lane tag.
template <WarpType T, class D>
HWY_INLINE void WarpChunk(D d, const float* u1, const float* u2, float* x, float* y, float* z,
                          float* pdf, size_t i, float param) {
  using V = hn::Vec<D>;
  const V a = hn::LoadU(d, u1 + i), b = hn::LoadU(d, u2 + i);
  V px, py, pz = hn::Zero(d), p;
  if constexpr (T == WarpType::kSquare) {
    SquareToUniformSquare(d, a, b, px, py);
    p = SquareToUniformSquarePdf(d, px, py);
  } else if constexpr (T == WarpType::kTent) {
    SquareToTent(d, a, b, px, py);
    p = SquareToTentPdf(d, px, py);
  } else if constexpr (T == WarpType::kDisk) {
    SquareToUniformDisk(d, a, b, px, py);
    p = SquareToUniformDiskPdf(d, px, py);
  } else if constexpr (T == WarpType::kTriangle) {
    SquareToUniformTriangle(d, a, b, px, py);
    p = SquareToUniformTrianglePdf(d, px, py);
  } else if constexpr (T == WarpType::kSphere) {
    SquareToUniformSphere(d, a, b, px, py, pz);
    p = SquareToUniformSpherePdf(d, px, py, pz);
  } else if constexpr (T == WarpType::kHemisphere) {
    SquareToUniformHemisphere(d, a, b, px, py, pz);
    p = SquareToUniformHemispherePdf(d, px, py, pz);
  } else if constexpr (T == WarpType::kCosineHemisphere) {
    SquareToCosineHemisphere(d, a, b, px, py, pz);
    p = SquareToCosineHemispherePdf(d, px, py, pz);
  } else {
    static_assert(T == WarpType::kBeckmann);
    const V alpha = hn::Set(d, param);
    SquareToBeckmann(d, a, b, alpha, px, py, pz);
    p = SquareToBeckmannPdf(d, px, py, pz, alpha);
  }
  hn::StoreU(px, d, x + i);
  hn::StoreU(py, d, y + i);
  hn::StoreU(pz, d, z + i);
  hn::StoreU(p, d, pdf + i);
}

template <WarpType T>
void WarpLoop(const float* u1, const float* u2, float* x, float* y, float* z, float* pdf, size_t n,
              float param) {
  const hn::ScalableTag<float> d;
  const size_t lanes = hn::Lanes(d);
  size_t i = 0;
  for (; i + lanes <= n; i += lanes) WarpChunk<T>(d, u1, u2, x, y, z, pdf, i, param);
  // Tail one lane at a time: callers' arrays are not padded.
  const hn::CappedTag<float, 1> d1;
  for (; i < n; ++i) WarpChunk<T>(d1, u1, u2, x, y, z, pdf, i, param);
}

}  // namespace

void WarpBatchImpl(WarpType type, const float* u1, const float* u2, float* x, float* y, float* z,
                   float* pdf, size_t n, float param) {
  switch (type) {
    case WarpType::kSquare: return WarpLoop<WarpType::kSquare>(u1, u2, x, y, z, pdf, n, param);
    case WarpType::kTent: return WarpLoop<WarpType::kTent>(u1, u2, x, y, z, pdf, n, param);
    case WarpType::kDisk: return WarpLoop<WarpType::kDisk>(u1, u2, x, y, z, pdf, n, param);
    case WarpType::kTriangle: return WarpLoop<WarpType::kTriangle>(u1, u2, x, y, z, pdf, n, param);
    case WarpType::kSphere: return WarpLoop<WarpType::kSphere>(u1, u2, x, y, z, pdf, n, param);
    case WarpType::kHemisphere:
      return WarpLoop<WarpType::kHemisphere>(u1, u2, x, y, z, pdf, n, param);
    case WarpType::kCosineHemisphere:
      return WarpLoop<WarpType::kCosineHemisphere>(u1, u2, x, y, z, pdf, n, param);
    case WarpType::kBeckmann: return WarpLoop<WarpType::kBeckmann>(u1, u2, x, y, z, pdf, n, param);
  }
}

int64_t WarpBatchTargetImpl() { return HWY_TARGET; }

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {

HWY_EXPORT(WarpBatchImpl);
HWY_EXPORT(WarpBatchTargetImpl);

void WarpBatch(WarpType type, const float* u1, const float* u2, float* x, float* y, float* z,
               float* pdf, size_t n, float param) {
  HWY_DYNAMIC_DISPATCH(WarpBatchImpl)(type, u1, u2, x, y, z, pdf, n, param);
}

int64_t WarpBatchTarget() { return HWY_DYNAMIC_DISPATCH(WarpBatchTargetImpl)(); }

}  // namespace wf
#endif  // HWY_ONCE
