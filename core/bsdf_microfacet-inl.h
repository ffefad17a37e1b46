// "microfacet" exactly as Nori's assignment states it (Walter et al. 2007 on a diffuse base):
//   f = kd / pi + ks D(wh) F((wh.wi), extIOR, intIOR) G(wi, wo, wh) / (4 cos_i cos_o cos_h)
// with wh = normalize(wi + wo), ks = 1 - max(kd), D Nori's Beckmann density "D(theta) cos(theta)"
// (so D / cos_h is the textbook D of Walter), G = G1(wi, wh) G1(wo, wh) with the rational G1 and
// its chi+ term. pdf = ks D(wh) / (4 (wh.wo)) + (1 - ks) cos_o / pi. Reflection only: wi or wo
// below the surface gives 0.
// Per-target include guard, as Highway's own *-inl.h headers.

#if defined(WF_CORE_BSDF_MICROFACET_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_CORE_BSDF_MICROFACET_INL_H_
#undef WF_CORE_BSDF_MICROFACET_INL_H_
#else
#define WF_CORE_BSDF_MICROFACET_INL_H_
#endif

#include <hwy/highway.h>

#include "core/bsdf_common-inl.h"
#include "core/warp-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// ks = 1 - max(kd), clamped to [0, 1].
template <class D, class V = hn::Vec<D>>
HWY_INLINE V MicrofacetKs(D d, V kdR, V kdG, V kdB) {
  const V ks = hn::Sub(hn::Set(d, 1.0f), hn::Max(kdR, hn::Max(kdG, kdB)));
  return hn::Min(hn::Max(ks, hn::Zero(d)), hn::Set(d, 1.0f));
}

/// f and pdf for unit wi, wo and the unit half vector h of the pair. Sample passes the h it
/// sampled: recomputing it from wi + wo loses the tilt of h when wi and wo are nearly opposite
/// (grazing, alpha ~ 1e-4: 1 + wo.x rounds to 0), which inflated grazing weights to ~1.8.
template <class D, class V = hn::Vec<D>>
HWY_INLINE BsdfEvalLanes<D> MicrofacetTerms(D d, V wix, V wiy, V wiz, V wox, V woy, V woz, V hx,
                                            V hy, V hz, V alpha, V intIOR, V extIOR, V kdR, V kdG,
                                            V kdB) {
  const V zero = hn::Zero(d), invPi = hn::Set(d, kBsdfInvPi);
  const auto valid = hn::And(hn::Gt(wiz, zero), hn::Gt(woz, zero));
  const V iDotH = Dot3(d, wix, wiy, wiz, hx, hy, hz);
  const V oDotH = Dot3(d, wox, woy, woz, hx, hy, hz);

  // Specular part: ks F (D / cos_h) (G1_i / cos_i) (G1_o / cos_o) / 4; G1/cos stays finite at
  // grazing angles where the textbook G / (cos_i cos_o) is 0/0.
  const V ks = MicrofacetKs(d, kdR, kdG, kdB);
  const V dCos = BeckmannDCos(d, hx, hy, hz, alpha);
  const V dStd = DivOrZero(d, hn::Gt(hz, zero), dCos, hz);
  const V fresnel = FresnelDielectric(d, iDotH, extIOR, intIOR).F;
  const V gOverCos = hn::Mul(SmithG1OverCos(d, wix, wiy, wiz, iDotH, alpha),
                             SmithG1OverCos(d, wox, woy, woz, oDotH, alpha));
  const V spec = hn::Mul(hn::Mul(hn::Mul(hn::Set(d, 0.25f), ks), hn::Mul(dStd, fresnel)), gOverCos);

  BsdfEvalLanes<D> e;
  e.fR = hn::MulAdd(kdR, invPi, spec);
  e.fG = hn::MulAdd(kdG, invPi, spec);
  e.fB = hn::MulAdd(kdB, invPi, spec);
  // Jacobian of wo = reflect(wi, wh): 1 / (4 wh.wo); wh.wo = |wi + wo| / 2 > 0 here.
  const V jacobian = DivOrZero(d, hn::Gt(oDotH, zero), hn::Set(d, 0.25f), oDotH);
  const V diffusePdf = hn::Mul(hn::Mul(hn::Sub(hn::Set(d, 1.0f), ks), woz), invPi);
  e.pdf = hn::MulAdd(hn::Mul(ks, dCos), jacobian, diffusePdf);
  SanitizeEval(d, valid, e);
  return e;
}

/// f (without the cosine) and the solid-angle pdf of SampleMicrofacet. wi and wo are
/// normalised first.
template <class D, class V = hn::Vec<D>>
HWY_INLINE BsdfEvalLanes<D> EvalPdfMicrofacet(D d, V wix, V wiy, V wiz, V wox, V woy, V woz,
                                              V alpha, V intIOR, V extIOR, V kdR, V kdG, V kdB) {
  const auto valid = hn::And(Normalize3(d, wix, wiy, wiz), Normalize3(d, wox, woy, woz));
  // Half vector. Opposite grazing directions have |wi + wo| -> 0; Normalize3 then returns
  // the normal itself, which is the limit of wh.
  V hx = hn::Add(wix, wox), hy = hn::Add(wiy, woy), hz = hn::Add(wiz, woz);
  Normalize3(d, hx, hy, hz);
  BsdfEvalLanes<D> e = MicrofacetTerms(d, wix, wiy, wiz, wox, woy, woz, hx, hy, hz, alpha, intIOR,
                                       extIOR, kdR, kdG, kdB);
  SanitizeEval(d, valid, e);
  return e;
}

/// Nori's sampling with sample reuse: u1 < ks picks the specular lobe and (u1 / ks, u2) samples
/// wh ~ D cos_h, wo = reflect(wi, wh); otherwise ((u1 - ks) / (1 - ks), u2) samples a cosine-
/// weighted wo. weight = f cos_o / pdf with the mixture pdf above, both evaluated with the
/// sampled wh for the specular lobe (see MicrofacetTerms). Samples below the surface (a
/// reflection through a tilted wh) are invalid: weight 0, pdf 0.
template <class D, class V = hn::Vec<D>>
HWY_INLINE BsdfSampleLanes<D> SampleMicrofacet(D d, V wix, V wiy, V wiz, V u1, V u2, V alpha,
                                               V intIOR, V extIOR, V kdR, V kdG, V kdB) {
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  auto valid = Normalize3(d, wix, wiy, wiz);
  valid = hn::And(valid, hn::Gt(wiz, zero));

  // Lobe choice, and each lobe's rescaled sample (its divisor guarded).
  const V ks = MicrofacetKs(d, kdR, kdG, kdB);
  const V u = ClampSample(d, u1);
  const auto specular = hn::Lt(u, ks);

  // Each lane takes one lobe; a lobe no lane of the vector takes is not computed (a vector of
  // lanes that all chose the same lobe, the usual case where ks is near 0 or 1). The lanes'
  // values are the same either way.
  const bool anySpecular = !hn::AllFalse(d, specular), anyDiffuse = !hn::AllTrue(d, specular);
  V hx = zero, hy = zero, hz = one, rx = zero, ry = zero, rz = one, cx = zero, cy = zero, cz = one;
  if (anySpecular) {
    const V uSpec = DivOrZero(d, hn::Gt(ks, zero), u, ks);
    SquareToBeckmann(d, uSpec, u2, alpha, hx, hy, hz);
    Reflect(d, wix, wiy, wiz, hx, hy, hz, rx, ry, rz);
  }
  if (anyDiffuse) {
    const V oneMinusKs = hn::Sub(one, ks);
    const V uDiff = DivOrZero(d, hn::Gt(oneMinusKs, zero), hn::Sub(u, ks), oneMinusKs);
    SquareToCosineHemisphere(d, uDiff, u2, cx, cy, cz);
  }

  BsdfSampleLanes<D> s;
  s.wox = hn::IfThenElse(specular, rx, cx);
  s.woy = hn::IfThenElse(specular, ry, cy);
  s.woz = hn::IfThenElse(specular, rz, cz);
  valid = hn::And(valid, Normalize3(d, s.wox, s.woy, s.woz));
  valid = hn::And(valid, hn::Gt(s.woz, zero));

  // The diffuse lobe's wo has no sampled wh: use the half vector of the pair.
  if (anyDiffuse) {
    V px = hn::Add(wix, s.wox), py = hn::Add(wiy, s.woy), pz = hn::Add(wiz, s.woz);
    Normalize3(d, px, py, pz);
    hx = hn::IfThenElse(specular, hx, px);
    hy = hn::IfThenElse(specular, hy, py);
    hz = hn::IfThenElse(specular, hz, pz);
  }
  const BsdfEvalLanes<D> e = MicrofacetTerms(d, wix, wiy, wiz, s.wox, s.woy, s.woz, hx, hy, hz,
                                             alpha, intIOR, extIOR, kdR, kdG, kdB);
  valid = hn::And(valid, hn::Gt(e.pdf, zero));
  const V cosOverPdf = DivOrZero(d, valid, s.woz, e.pdf);
  s.weightR = hn::Mul(e.fR, cosOverPdf);
  s.weightG = hn::Mul(e.fG, cosOverPdf);
  s.weightB = hn::Mul(e.fB, cosOverPdf);
  s.pdf = e.pdf;
  s.eta = one;
  s.isDelta = hn::Lt(one, one);  // all false
  SanitizeSample(d, valid, s);
  return s;
}

/// The registry's traits of the Beckmann "microfacet" (core/bsdf_types.h): alpha, intIOR and extIOR, kd in the colour slot.
/// Sample and EvalPdf take the common lane parameters (core/bsdf_common-inl.h).
struct MicrofacetBsdf {
  static constexpr std::array<BsdfParam, 3> kParams = {{{"alpha", BsdfSlot::kAlpha}, {"", BsdfSlot::kIor}, {"kd", BsdfSlot::kColour}}};
  template <class D, class V = hn::Vec<D>>
  static HWY_INLINE BsdfSampleLanes<D> Sample(D d, V wix, V wiy, V wiz, V u1, V u2, const BsdfParamLanes<D>& p) {
    return SampleMicrofacet(d, wix, wiy, wiz, u1, u2, p.alpha, p.intIOR, p.extIOR, p.r, p.g, p.b);
  }
  template <class D, class V = hn::Vec<D>>
  static HWY_INLINE BsdfEvalLanes<D> EvalPdf(D d, V wix, V wiy, V wiz, V wox, V woy, V woz,
                                             const BsdfParamLanes<D>& p) {
    return EvalPdfMicrofacet(d, wix, wiy, wiz, wox, woy, woz, p.alpha, p.intIOR, p.extIOR, p.r, p.g, p.b);
  }
};

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_CORE_BSDF_MICROFACET_INL_H_ per-target guard
