// Per-target bodies of the BSDF batch functions (Highway's skeleton pattern): foreach_target.h
// compiles this file once per SIMD target, HWY_EXPORT builds the table and HWY_DYNAMIC_DISPATCH
// picks the best target at run time.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/bsdf_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "core/bsdfs-inl.h"
#include "core/bsdf_simd.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;

// Loads column `p` at lane i, or a harmless constant when the type does not read it.
template <class D>
HWY_INLINE hn::Vec<D> LoadOr(D d, const float* p, size_t i, float fallback) {
  return p ? hn::LoadU(d, p + i) : hn::Set(d, fallback);
}

// The parameters of lanes i .. i + Lanes(d) - 1.
template <class D>
HWY_INLINE BsdfParamLanes<D> ParamsAt(D d, const BsdfParamColumns& p, size_t i) {
  return {LoadOr(d, p.colorR, i, 0.5f),     LoadOr(d, p.colorG, i, 0.5f),   LoadOr(d, p.colorB, i, 0.5f),
          LoadOr(d, p.alpha, i, 0.1f),      LoadOr(d, p.intIOR, i, 1.5046f), LoadOr(d, p.extIOR, i, 1.000277f)};
}

// One vector (or one lane) of type T starting at lane i.
template <BsdfType T, class D>
HWY_INLINE void SampleChunk(D d, const BsdfParamColumns& params, const float* wix, const float* wiy,
                            const float* wiz, const float* u1, const float* u2,
                            const BsdfSampleColumns& out, size_t i) {
  using V = hn::Vec<D>;
  const V ix = hn::LoadU(d, wix + i), iy = hn::LoadU(d, wiy + i), iz = hn::LoadU(d, wiz + i);
  const BsdfSampleLanes<D> s =
      BsdfOf<T>::Sample(d, ix, iy, iz, hn::LoadU(d, u1 + i), hn::LoadU(d, u2 + i), ParamsAt(d, params, i));
  hn::StoreU(s.wox, d, out.wox + i);
  hn::StoreU(s.woy, d, out.woy + i);
  hn::StoreU(s.woz, d, out.woz + i);
  hn::StoreU(s.weightR, d, out.weightR + i);
  hn::StoreU(s.weightG, d, out.weightG + i);
  hn::StoreU(s.weightB, d, out.weightB + i);
  hn::StoreU(s.pdf, d, out.pdf + i);
  hn::StoreU(s.eta, d, out.eta + i);
  // The mask as 0/1 bytes, lane by lane (a test and tool path; the kernels keep the mask).
  HWY_ALIGN float flags[hn::MaxLanes(d)];
  hn::Store(hn::IfThenElseZero(s.isDelta, hn::Set(d, 1.0f)), d, flags);
  for (size_t k = 0; k < hn::Lanes(d); ++k) out.isDelta[i + k] = flags[k] != 0.0f ? 1 : 0;
}

// Eval and Pdf of one vector (or one lane) of type T starting at lane i; dirs holds the six
// direction columns wi x, y, z, wo x, y, z.
template <BsdfType T, class D>
HWY_INLINE void EvalChunk(D d, const BsdfParamColumns& params, const float* const* dirs, float* fR,
                          float* fG, float* fB, float* pdf, size_t i) {
  using V = hn::Vec<D>;
  const V ix = hn::LoadU(d, dirs[0] + i), iy = hn::LoadU(d, dirs[1] + i);
  const V iz = hn::LoadU(d, dirs[2] + i), ox = hn::LoadU(d, dirs[3] + i);
  const V oy = hn::LoadU(d, dirs[4] + i), oz = hn::LoadU(d, dirs[5] + i);
  const BsdfEvalLanes<D> e = BsdfOf<T>::EvalPdf(d, ix, iy, iz, ox, oy, oz, ParamsAt(d, params, i));
  hn::StoreU(e.fR, d, fR + i);
  hn::StoreU(e.fG, d, fG + i);
  hn::StoreU(e.fB, d, fB + i);
  hn::StoreU(e.pdf, d, pdf + i);
}

// Full vectors with the native tag, then the tail one lane at a time (arrays are not padded).
template <BsdfType T>
void SampleLoop(const BsdfParamColumns& params, const float* wix, const float* wiy,
                const float* wiz, const float* u1, const float* u2, const BsdfSampleColumns& out,
                size_t n) {
  const hn::ScalableTag<float> d;
  const size_t lanes = hn::Lanes(d);
  size_t i = 0;
  for (; i + lanes <= n; i += lanes) SampleChunk<T>(d, params, wix, wiy, wiz, u1, u2, out, i);
  const hn::CappedTag<float, 1> d1;
  for (; i < n; ++i) SampleChunk<T>(d1, params, wix, wiy, wiz, u1, u2, out, i);
}

template <BsdfType T>
void EvalLoop(const BsdfParamColumns& params, const float* const* dirs, float* fR, float* fG,
              float* fB, float* pdf, size_t n) {
  const hn::ScalableTag<float> d;
  const size_t lanes = hn::Lanes(d);
  size_t i = 0;
  for (; i + lanes <= n; i += lanes) EvalChunk<T>(d, params, dirs, fR, fG, fB, pdf, i);
  const hn::CappedTag<float, 1> d1;
  for (; i < n; ++i) EvalChunk<T>(d1, params, dirs, fR, fG, fB, pdf, i);
}

}  // namespace

// ---- Per-target entry points: the runtime type picks one compile-time loop.

void SampleBsdfBatchImpl(BsdfType type, const BsdfParamColumns& params, const float* wix,
                         const float* wiy, const float* wiz, const float* u1, const float* u2,
                         const BsdfSampleColumns& out, size_t n) {
  VisitBsdf(
      type, [&](auto tag) { SampleLoop<decltype(tag)::value>(params, wix, wiy, wiz, u1, u2, out, n); }, [] {});
}

void EvalBsdfBatchImpl(BsdfType type, const BsdfParamColumns& params, const float* const* dirs,
                       float* fR, float* fG, float* fB, float* pdf, size_t n) {
  VisitBsdf(
      type, [&](auto tag) { EvalLoop<decltype(tag)::value>(params, dirs, fR, fG, fB, pdf, n); }, [] {});
}

int64_t BsdfBatchTargetImpl() { return HWY_TARGET; }

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {

HWY_EXPORT(SampleBsdfBatchImpl);
HWY_EXPORT(EvalBsdfBatchImpl);
HWY_EXPORT(BsdfBatchTargetImpl);

void SampleBsdfBatch(BsdfType type, const BsdfParamColumns& params, const float* wix,
                     const float* wiy, const float* wiz, const float* u1, const float* u2,
                     const BsdfSampleColumns& out, size_t n) {
  HWY_DYNAMIC_DISPATCH(SampleBsdfBatchImpl)(type, params, wix, wiy, wiz, u1, u2, out, n);
}

void EvalBsdfBatch(BsdfType type, const BsdfParamColumns& params, const float* wix,
                   const float* wiy, const float* wiz, const float* wox, const float* woy,
                   const float* woz, float* fR, float* fG, float* fB, float* pdf, size_t n) {
  // Six direction columns in one array keep the per-target signature short.
  const float* const dirs[6] = {wix, wiy, wiz, wox, woy, woz};
  HWY_DYNAMIC_DISPATCH(EvalBsdfBatchImpl)(type, params, dirs, fR, fG, fB, pdf, n);
}

int64_t BsdfBatchTarget() { return HWY_DYNAMIC_DISPATCH(BsdfBatchTargetImpl)(); }

}  // namespace wf
#endif  // HWY_ONCE
