// The SIMD part of the BSDF kernels: one loop per BSDF type over whole vectors of lane
// buffers, calling the maths of core/bsdf_*-inl.h. Compiled for every Highway target; the
// best one runs (dynamic dispatch). A type left out of the build (WF_BSDF_TYPES, see
// scene/compiled_bsdfs.h) has neither its maths included nor its loop instantiated.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/bsdf_lanes.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "core/bsdf_common-inl.h"
#include "scene/compiled_bsdfs.h"
#if WF_BSDF_COMPILED(DIELECTRIC)
#include "core/bsdf_dielectric-inl.h"
#endif
#if WF_BSDF_COMPILED(DIFFUSE)
#include "core/bsdf_diffuse-inl.h"
#endif
#if WF_BSDF_COMPILED(MICROFACET)
#include "core/bsdf_microfacet-inl.h"
#endif
#if WF_BSDF_COMPILED(MIRROR)
#include "core/bsdf_mirror-inl.h"
#endif
#if WF_BSDF_COMPILED(ROUGHDIELECTRIC)
#include "core/bsdf_roughdielectric-inl.h"
#endif
#include "hwy/highway.h"
#include "kernels/bsdf_lanes.h"
#include "scene/scene_desc.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {

// Each type's parameters, loaded from the lane buffers.
template <class D>
struct LaneParams {
  hn::Vec<D> r, g, b, alpha, intIOR, extIOR;
};

template <BsdfType T, class D, class V = hn::Vec<D>>
HWY_INLINE BsdfEvalLanes<D> EvalPdfOf(D d, V wix, V wiy, V wiz, V wox, V woy, V woz, const LaneParams<D>& p) {
#if WF_BSDF_COMPILED(DIFFUSE)
  if constexpr (T == BsdfType::kDiffuse) return EvalPdfDiffuse(d, wix, wiy, wiz, wox, woy, woz, p.r, p.g, p.b);
#endif
#if WF_BSDF_COMPILED(MIRROR)
  if constexpr (T == BsdfType::kMirror) return EvalPdfMirror(d);
#endif
#if WF_BSDF_COMPILED(DIELECTRIC)
  if constexpr (T == BsdfType::kDielectric) return EvalPdfDielectric(d);
#endif
#if WF_BSDF_COMPILED(MICROFACET)
  if constexpr (T == BsdfType::kMicrofacet)
    return EvalPdfMicrofacet(d, wix, wiy, wiz, wox, woy, woz, p.alpha, p.intIOR, p.extIOR, p.r, p.g, p.b);
#endif
#if WF_BSDF_COMPILED(ROUGHDIELECTRIC)
  if constexpr (T == BsdfType::kRoughDielectric)
    return EvalPdfRoughDielectric(d, wix, wiy, wiz, wox, woy, woz, p.alpha, p.intIOR, p.extIOR);
#endif
}

template <BsdfType T, class D, class V = hn::Vec<D>>
HWY_INLINE BsdfSampleLanes<D> SampleOf(D d, V wix, V wiy, V wiz, V u1, V u2, const LaneParams<D>& p) {
#if WF_BSDF_COMPILED(DIFFUSE)
  if constexpr (T == BsdfType::kDiffuse) return SampleDiffuse(d, wix, wiy, wiz, u1, u2, p.r, p.g, p.b);
#endif
#if WF_BSDF_COMPILED(MIRROR)
  if constexpr (T == BsdfType::kMirror) return SampleMirror(d, wix, wiy, wiz);
#endif
#if WF_BSDF_COMPILED(DIELECTRIC)
  if constexpr (T == BsdfType::kDielectric) return SampleDielectric(d, wix, wiy, wiz, u1, u2, p.intIOR, p.extIOR);
#endif
#if WF_BSDF_COMPILED(MICROFACET)
  if constexpr (T == BsdfType::kMicrofacet)
    return SampleMicrofacet(d, wix, wiy, wiz, u1, u2, p.alpha, p.intIOR, p.extIOR, p.r, p.g, p.b);
#endif
#if WF_BSDF_COMPILED(ROUGHDIELECTRIC)
  if constexpr (T == BsdfType::kRoughDielectric)
    return SampleRoughDielectric(d, wix, wiy, wiz, u1, u2, p.alpha, p.intIOR, p.extIOR);
#endif
}

template <BsdfType T>
void LanesOfType(bool evalLight, size_t n, BsdfLaneBuffers* b) {
  using D = hn::ScalableTag<float>;
  const D d;
  using V = hn::Vec<D>;
  const size_t N = hn::Lanes(d);
  for (size_t i = 0; i < n; i += N) {
    const LaneParams<D> p{hn::Load(d, b->colR + i),   hn::Load(d, b->colG + i),
                                    hn::Load(d, b->colB + i),   hn::Load(d, b->alpha + i),
                                    hn::Load(d, b->intIOR + i), hn::Load(d, b->extIOR + i)};
    const V wix = hn::Load(d, b->wix + i), wiy = hn::Load(d, b->wiy + i), wiz = hn::Load(d, b->wiz + i);
    if (evalLight) {
      const BsdfEvalLanes<D> e = EvalPdfOf<T>(d, wix, wiy, wiz, hn::Load(d, b->wlx + i),
                                                        hn::Load(d, b->wly + i), hn::Load(d, b->wlz + i), p);
      hn::Store(e.fR, d, b->fR + i);
      hn::Store(e.fG, d, b->fG + i);
      hn::Store(e.fB, d, b->fB + i);
      hn::Store(e.pdf, d, b->pdfLight + i);
    }
    const BsdfSampleLanes<D> s =
        SampleOf<T>(d, wix, wiy, wiz, hn::Load(d, b->u1 + i), hn::Load(d, b->u2 + i), p);
    hn::Store(s.wox, d, b->wox + i);
    hn::Store(s.woy, d, b->woy + i);
    hn::Store(s.woz, d, b->woz + i);
    hn::Store(s.weightR, d, b->wR + i);
    hn::Store(s.weightG, d, b->wG + i);
    hn::Store(s.weightB, d, b->wB + i);
    hn::Store(s.pdf, d, b->pdf + i);
    hn::Store(s.eta, d, b->eta + i);
    hn::Store(hn::IfThenElseZero(s.isDelta, hn::Set(d, 1.0f)), d, b->delta + i);
  }
}

void BsdfLanesImpl(int type, bool evalLight, size_t n, BsdfLaneBuffers* b) {
  switch (BsdfType(type)) {
#if WF_BSDF_COMPILED(DIFFUSE)
    case BsdfType::kDiffuse: return LanesOfType<BsdfType::kDiffuse>(evalLight, n, b);
#endif
#if WF_BSDF_COMPILED(MIRROR)
    case BsdfType::kMirror: return LanesOfType<BsdfType::kMirror>(evalLight, n, b);
#endif
#if WF_BSDF_COMPILED(DIELECTRIC)
    case BsdfType::kDielectric: return LanesOfType<BsdfType::kDielectric>(evalLight, n, b);
#endif
#if WF_BSDF_COMPILED(MICROFACET)
    case BsdfType::kMicrofacet: return LanesOfType<BsdfType::kMicrofacet>(evalLight, n, b);
#endif
#if WF_BSDF_COMPILED(ROUGHDIELECTRIC)
    case BsdfType::kRoughDielectric: return LanesOfType<BsdfType::kRoughDielectric>(evalLight, n, b);
#endif
    default: break;  // a type left out of the build: MakePlan gives it no stage
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(BsdfLanesImpl);
void BsdfLanes(int type, bool evalLight, size_t n, BsdfLaneBuffers* b) {
  HWY_DYNAMIC_DISPATCH(BsdfLanesImpl)(type, evalLight, n, b);
}
}  // namespace wf
#endif
