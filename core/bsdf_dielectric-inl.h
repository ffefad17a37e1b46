// Smooth dielectric "dielectric" (Nori): Snell's law and the exact Fresnel term, from either
// side. u1 < F picks the mirror reflection (weight 1), otherwise the refraction with weight
// (eta_i / eta_t)^2, the radiance scaling of a ray crossing into a medium of other index. Under
// total internal reflection F = 1 and u1 < F always holds. Both lobes are Dirac: Eval and Pdf
// are 0.
// Per-target include guard, as Highway's own *-inl.h headers.

#if defined(WF_CORE_BSDF_DIELECTRIC_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_CORE_BSDF_DIELECTRIC_INL_H_
#undef WF_CORE_BSDF_DIELECTRIC_INL_H_
#else
#define WF_CORE_BSDF_DIELECTRIC_INL_H_
#endif

#include <hwy/highway.h>

#include "core/bsdf_common-inl.h"
#include "core/warp-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// Always f = 0, pdf = 0: both lobes are Dirac.
template <class D, class V = hn::Vec<D>>
HWY_INLINE BsdfEvalLanes<D> EvalPdfDielectric(D d) {
  const V zero = hn::Zero(d);
  return {zero, zero, zero, zero};
}

/// Samples reflection (probability F(cos theta_i)) or refraction using u1; u2 is not used.
/// wi.z < 0 means wi is inside (intIOR side). wi is normalised first; wo is a unit vector.
template <class D, class V = hn::Vec<D>>
HWY_INLINE BsdfSampleLanes<D> SampleDielectric(D d, V wix, V wiy, V wiz, V u1, V /*u2*/, V intIOR,
                                               V extIOR) {
  const V one = hn::Set(d, 1.0f);
  const auto valid = Normalize3(d, wix, wiy, wiz);
  const FresnelLanes<D> fr = FresnelDielectric(d, wiz, extIOR, intIOR);
  const auto reflect = hn::Lt(ClampSample(d, u1), fr.F);

  // Refraction about n = (0, 0, 1): the tangential part scales by etaI / etaT and the normal
  // part takes the far side. |wo| = 1 up to rounding because cosT comes from the same Snell law.
  const V negEta = hn::Neg(fr.relEta);
  const V tz = hn::Neg(hn::CopySign(fr.cosT, wiz));
  BsdfSampleLanes<D> s;
  s.wox = hn::IfThenElse(reflect, hn::Neg(wix), hn::Mul(negEta, wix));
  s.woy = hn::IfThenElse(reflect, hn::Neg(wiy), hn::Mul(negEta, wiy));
  s.woz = hn::IfThenElse(reflect, wiz, tz);
  const V scale = hn::Mul(fr.relEta, fr.relEta);  // (eta_i / eta_t)^2
  s.weightR = s.weightG = s.weightB = hn::IfThenElse(reflect, one, scale);
  s.pdf = hn::Zero(d);
  s.eta = hn::IfThenElse(reflect, one, hn::Div(fr.etaT, fr.etaI));
  s.isDelta = hn::Eq(one, one);  // all true
  SanitizeSample(d, valid, s);
  return s;
}

/// The registry's traits of the smooth "dielectric" (core/bsdf_types.h): intIOR and extIOR.
/// Sample and EvalPdf take the common lane parameters (core/bsdf_common-inl.h).
struct DielectricBsdf {
  static constexpr std::array<BsdfParam, 1> kParams = {{{"", BsdfSlot::kIor}}};
  template <class D, class V = hn::Vec<D>>
  static HWY_INLINE BsdfSampleLanes<D> Sample(D d, V wix, V wiy, V wiz, V u1, V u2, const BsdfParamLanes<D>& p) {
    return SampleDielectric(d, wix, wiy, wiz, u1, u2, p.intIOR, p.extIOR);
  }
  template <class D, class V = hn::Vec<D>>
  static HWY_INLINE BsdfEvalLanes<D> EvalPdf(D d, V wix, V wiy, V wiz, V wox, V woy, V woz,
                                             const BsdfParamLanes<D>& p) {
    return EvalPdfDielectric(d);
  }
};

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_CORE_BSDF_DIELECTRIC_INL_H_ per-target guard
