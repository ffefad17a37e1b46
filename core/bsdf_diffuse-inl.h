// Lambertian BSDF "diffuse" (Nori): f = albedo / pi on the upper hemisphere, cosine-weighted
// sampling. One-sided like Nori: wi or wo below the surface (z <= 0) gives 0.
// Per-target include guard, as Highway's own *-inl.h headers.

#if defined(WF_CORE_BSDF_DIFFUSE_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_CORE_BSDF_DIFFUSE_INL_H_
#undef WF_CORE_BSDF_DIFFUSE_INL_H_
#else
#define WF_CORE_BSDF_DIFFUSE_INL_H_
#endif

#include <hwy/highway.h>

#include "core/bsdf_common-inl.h"
#include "core/warp-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// f = albedo / pi and pdf = cos(theta_o) / pi where wi.z > 0 and wo.z > 0, else 0. Only the
/// signs of wi.z and wo.z matter, so directions need not be normalised (the pdf assumes |wo| = 1).
template <class D, class V = hn::Vec<D>>
HWY_INLINE BsdfEvalLanes<D> EvalPdfDiffuse(D d, V /*wix*/, V /*wiy*/, V wiz, V /*wox*/, V /*woy*/,
                                           V woz, V albedoR, V albedoG, V albedoB) {
  const V zero = hn::Zero(d), invPi = hn::Set(d, kBsdfInvPi);
  const auto valid = hn::And(hn::Gt(wiz, zero), hn::Gt(woz, zero));
  BsdfEvalLanes<D> e;
  e.fR = hn::Mul(albedoR, invPi);
  e.fG = hn::Mul(albedoG, invPi);
  e.fB = hn::Mul(albedoB, invPi);
  e.pdf = hn::Mul(woz, invPi);
  SanitizeEval(d, valid, e);
  return e;
}

/// Cosine-weighted wo (u1, u2 as SquareToCosineHemisphere); weight = albedo exactly, because
/// f cos / pdf = (albedo / pi) cos / (cos / pi). wi.z <= 0 gives weight 0 and pdf 0.
template <class D, class V = hn::Vec<D>>
HWY_INLINE BsdfSampleLanes<D> SampleDiffuse(D d, V /*wix*/, V /*wiy*/, V wiz, V u1, V u2, V albedoR,
                                            V albedoG, V albedoB) {
  BsdfSampleLanes<D> s;
  SquareToCosineHemisphere(d, u1, u2, s.wox, s.woy, s.woz);
  s.pdf = SquareToCosineHemispherePdf(d, s.wox, s.woy, s.woz);
  s.weightR = albedoR;
  s.weightG = albedoG;
  s.weightB = albedoB;
  s.eta = hn::Set(d, 1.0f);
  s.isDelta = hn::Lt(s.eta, s.eta);  // all false
  // woz >= 2^-12 by construction, so the pdf is positive wherever wi is above the surface.
  SanitizeSample(d, hn::Gt(wiz, hn::Zero(d)), s);
  return s;
}

/// The registry's traits of the Lambertian "diffuse" (core/bsdf_types.h): albedo in the colour slot.
/// Sample and EvalPdf take the common lane parameters (core/bsdf_common-inl.h).
struct DiffuseBsdf {
  static constexpr std::array<BsdfParam, 1> kParams = {{{"albedo", BsdfSlot::kColour}}};
  template <class D, class V = hn::Vec<D>>
  static HWY_INLINE BsdfSampleLanes<D> Sample(D d, V wix, V wiy, V wiz, V u1, V u2, const BsdfParamLanes<D>& p) {
    return SampleDiffuse(d, wix, wiy, wiz, u1, u2, p.r, p.g, p.b);
  }
  template <class D, class V = hn::Vec<D>>
  static HWY_INLINE BsdfEvalLanes<D> EvalPdf(D d, V wix, V wiy, V wiz, V wox, V woy, V woz,
                                             const BsdfParamLanes<D>& p) {
    return EvalPdfDiffuse(d, wix, wiy, wiz, wox, woy, woz, p.r, p.g, p.b);
  }
};

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_CORE_BSDF_DIFFUSE_INL_H_ per-target guard
