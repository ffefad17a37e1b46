// Ideal mirror "mirror" (Nori): a Dirac lobe in the mirror direction wo = (-wi.x, -wi.y, wi.z)
// with weight 1 (no Fresnel). One-sided like Nori: wi.z <= 0 gives weight 0. Eval and Pdf of
// a Dirac lobe are 0 for every direction pair (the lobe has no density in solid angle).
// Per-target include guard, as Highway's own *-inl.h headers.

#if defined(WF_CORE_BSDF_MIRROR_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_CORE_BSDF_MIRROR_INL_H_
#undef WF_CORE_BSDF_MIRROR_INL_H_
#else
#define WF_CORE_BSDF_MIRROR_INL_H_
#endif

#include <hwy/highway.h>

#include "core/bsdf_common-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// Always f = 0, pdf = 0: a Dirac lobe is reached only through SampleMirror.
template <class D, class V = hn::Vec<D>>
HWY_INLINE BsdfEvalLanes<D> EvalPdfMirror(D d) {
  const V zero = hn::Zero(d);
  return {zero, zero, zero, zero};
}

/// wo = (-wi.x, -wi.y, wi.z) exactly (as long as wi, no normalisation), weight 1, pdf 0,
/// isDelta in every lane. The sample values are not used.
template <class D, class V = hn::Vec<D>>
HWY_INLINE BsdfSampleLanes<D> SampleMirror(D d, V wix, V wiy, V wiz) {
  BsdfSampleLanes<D> s;
  s.wox = hn::Neg(wix);
  s.woy = hn::Neg(wiy);
  s.woz = wiz;
  const V one = hn::Set(d, 1.0f);
  s.weightR = s.weightG = s.weightB = one;
  s.pdf = hn::Zero(d);
  s.eta = one;
  s.isDelta = hn::Eq(one, one);  // all true
  SanitizeSample(d, hn::Gt(wiz, hn::Zero(d)), s);
  return s;
}

/// The registry's traits of the ideal "mirror" (core/bsdf_types.h): no parameters.
/// Sample and EvalPdf take the common lane parameters (core/bsdf_common-inl.h).
struct MirrorBsdf {
  static constexpr std::array<BsdfParam, 0> kParams = {};
  template <class D, class V = hn::Vec<D>>
  static HWY_INLINE BsdfSampleLanes<D> Sample(D d, V wix, V wiy, V wiz, V u1, V u2, const BsdfParamLanes<D>& p) {
    return SampleMirror(d, wix, wiy, wiz);
  }
  template <class D, class V = hn::Vec<D>>
  static HWY_INLINE BsdfEvalLanes<D> EvalPdf(D d, V wix, V wiy, V wiz, V wox, V woy, V woz,
                                             const BsdfParamLanes<D>& p) {
    return EvalPdfMirror(d);
  }
};

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_CORE_BSDF_MIRROR_INL_H_ per-target guard
