// "roughdielectric": Walter et al. 2007, "Microfacet Models for Refraction through Rough
// Surfaces", with the Beckmann distribution and the rational Smith G1 of the microfacet BSDF.
//
// Sides: wi.z > 0 means wi is outside (extIOR), wi.z < 0 inside (intIOR); eta_i is the IOR on
// wi's side, eta_o on wo's side. The generalised half vector h = -(eta_i wi + eta_o wo), flipped
// so that h.z > 0, serves both lobes (for reflection eta_o = eta_i and h is the usual half
// vector). With F = F(wi.h) (exact Fresnel, TIR included) and G = G1(wi, h) G1(wo, h) (chi+ on
// wi.h / wi.z and wo.h / wo.z):
//   reflection    f   = F D G / (4 |cos_i| |cos_o|)
//                 pdf = F D cos_h / (4 |wo.h|)
//   transmission  f   = eta_i^2 (1 - F) D G |wi.h| |wo.h| / (|cos_i| |cos_o| den^2)
//                 pdf = (1 - F) D cos_h eta_o^2 |wo.h| / den^2,  den = eta_i wi.h + eta_o wo.h
// D is the textbook Beckmann D. The transmission f is Walter's BTDF times (eta_i / eta_o)^2, the
// radiance scaling (pbrt's radiance mode), so f(wi, wo) / eta_i^2 = f(wo, wi) / eta_o^2.
// Index matched (|intIOR - extIOR| tiny) lanes are a pass-through Dirac: wo = -wi, weight 1.
// Per-target include guard, as Highway's own *-inl.h headers.

#if defined(WF_CORE_BSDF_ROUGHDIELECTRIC_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_CORE_BSDF_ROUGHDIELECTRIC_INL_H_
#undef WF_CORE_BSDF_ROUGHDIELECTRIC_INL_H_
#else
#define WF_CORE_BSDF_ROUGHDIELECTRIC_INL_H_
#endif

#include <hwy/highway.h>

#include "core/bsdf_common-inl.h"
#include "core/warp-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The lobe choice reuses the low-order part of u1 (see SampleRoughDielectric): frac(u1 * 4096).
inline constexpr float kRoughLobeSplit = 4096.0f;

/// Lanes where the two IORs agree to kBsdfIndexMatchedTolerance (relative).
template <class D, class V = hn::Vec<D>>
HWY_INLINE hn::Mask<D> IndexMatched(D d, V intIOR, V extIOR) {
  const V tol = hn::Mul(hn::Set(d, kBsdfIndexMatchedTolerance), hn::Max(intIOR, extIOR));
  return hn::Le(hn::Abs(hn::Sub(intIOR, extIOR)), tol);
}

/// f and pdf for unit wi, wo and the unit microfacet normal h (h.z > 0) that maps wi to wo.
/// SampleRoughDielectric passes the h it sampled, EvalPdfRoughDielectric the generalised half
/// vector of the pair (recomputing h from nearly opposite grazing directions loses its tilt, see
/// MicrofacetTerms). Zero where G = 0: the chi+ terms reject every h that no reflection or
/// refraction of wi can produce, exactly the samples SampleRoughDielectric rejects.
template <class D, class V = hn::Vec<D>>
HWY_INLINE BsdfEvalLanes<D> RoughDielectricTerms(D d, V wix, V wiy, V wiz, V wox, V woy, V woz,
                                                 V hx, V hy, V hz, V alpha, V intIOR, V extIOR) {
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f), quarter = hn::Set(d, 0.25f);
  const auto iOutside = hn::Gt(wiz, zero), oOutside = hn::Gt(woz, zero);
  const auto reflection = hn::Not(hn::Xor(iOutside, oOutside));
  const V etaI = hn::IfThenElse(iOutside, extIOR, intIOR);
  const V etaO = hn::IfThenElse(oOutside, extIOR, intIOR);
  const V iDotH = Dot3(d, wix, wiy, wiz, hx, hy, hz);
  const V oDotH = Dot3(d, wox, woy, woz, hx, hy, hz);
  const V absODotH = hn::Abs(oDotH);

  const V dCos = BeckmannDCos(d, hx, hy, hz, alpha);
  const V dStd = DivOrZero(d, hn::Gt(hz, zero), dCos, hz);
  const V fresnel = FresnelDielectric(d, iDotH, extIOR, intIOR).F;
  const V gOverCos = hn::Mul(SmithG1OverCos(d, wix, wiy, wiz, iDotH, alpha),
                             SmithG1OverCos(d, wox, woy, woz, oDotH, alpha));  // G / |cos cos|

  // Reflection: F D G / (4 cos cos); pdf F D cos_h / (4 |wo.h|).
  const V fRefl = hn::Mul(hn::Mul(quarter, hn::Mul(fresnel, dStd)), gOverCos);
  const V pdfRefl =
      hn::Mul(hn::Mul(fresnel, dCos), DivOrZero(d, hn::Gt(absODotH, zero), quarter, absODotH));
  // Transmission: the Jacobian's denominator (eta_i wi.h + eta_o wo.h)^2 is at least
  // (eta_o |eta_i / eta_o - 1|)^2 > 0 for a real refraction (index-matched lanes are excluded).
  const V den = hn::MulAdd(etaI, iDotH, hn::Mul(etaO, oDotH));
  const V den2 = hn::Mul(den, den);
  const auto denOk = hn::Gt(den2, zero);
  const V oneMinusF = hn::Sub(one, fresnel);
  const V fTransNum = hn::Mul(hn::Mul(hn::Mul(etaI, etaI), hn::Mul(oneMinusF, dStd)),
                              hn::Mul(gOverCos, hn::Mul(hn::Abs(iDotH), absODotH)));
  const V fTrans = DivOrZero(d, denOk, fTransNum, den2);
  const V pdfTransNum = hn::Mul(hn::Mul(oneMinusF, dCos), hn::Mul(hn::Mul(etaO, etaO), absODotH));
  const V pdfTrans = DivOrZero(d, denOk, pdfTransNum, den2);

  BsdfEvalLanes<D> e;
  e.fR = e.fG = e.fB = hn::IfThenElse(reflection, fRefl, fTrans);
  e.pdf = hn::IfThenElse(reflection, pdfRefl, pdfTrans);
  auto valid = hn::AndNot(IndexMatched(d, intIOR, extIOR), hn::Gt(gOverCos, zero));
  valid = hn::And(valid, hn::And(hn::Ne(wiz, zero), hn::Ne(woz, zero)));
  valid = hn::And(valid, hn::Gt(hz, zero));
  SanitizeEval(d, valid, e);
  return e;
}

/// f (without the cosine, radiance transport) and the solid-angle pdf of SampleRoughDielectric,
/// wi and wo on any side. wi and wo are normalised first. Index-matched lanes return 0.
template <class D, class V = hn::Vec<D>>
HWY_INLINE BsdfEvalLanes<D> EvalPdfRoughDielectric(D d, V wix, V wiy, V wiz, V wox, V woy, V woz,
                                                   V alpha, V intIOR, V extIOR) {
  const V zero = hn::Zero(d);
  auto valid = hn::And(Normalize3(d, wix, wiy, wiz), Normalize3(d, wox, woy, woz));
  const V etaI = hn::IfThenElse(hn::Gt(wiz, zero), extIOR, intIOR);
  const V etaO = hn::IfThenElse(hn::Gt(woz, zero), extIOR, intIOR);
  // Generalised half vector -(eta_i wi + eta_o wo), flipped to h.z > 0 (so the sign is moot).
  V hx = hn::MulAdd(etaI, wix, hn::Mul(etaO, wox));
  V hy = hn::MulAdd(etaI, wiy, hn::Mul(etaO, woy));
  V hz = hn::MulAdd(etaI, wiz, hn::Mul(etaO, woz));
  const V flip = hn::IfThenElse(hn::Lt(hz, zero), hn::Set(d, -1.0f), hn::Set(d, 1.0f));
  hx = hn::Mul(hx, flip);
  hy = hn::Mul(hy, flip);
  hz = hn::Mul(hz, flip);
  valid = hn::And(valid, Normalize3(d, hx, hy, hz));
  BsdfEvalLanes<D> e =
      RoughDielectricTerms(d, wix, wiy, wiz, wox, woy, woz, hx, hy, hz, alpha, intIOR, extIOR);
  SanitizeEval(d, valid, e);
  return e;
}

/// Walter's sampling: h ~ D cos_h from (u1, u2) (SquareToBeckmann), then reflection with
/// probability F(wi.h), else refraction through h. The lobe choice reuses u1: its low-order
/// part v = frac(4096 u1) (+ half a step) is uniform and, to first order, independent of the
/// azimuth 2 pi u1 it leaves behind (u1 has 24 bits: 12 drive the choice). Samples that land on
/// the wrong side (a reflection through a tilted h going below, ...) or where G = 0 are invalid.
/// weight = f |cos_o| / pdf with both at the sampled h (see RoughDielectricTerms), which is
/// G |wi.h| / (|cos_i| cos_h), times (eta_i / eta_o)^2 when refracted.
template <class D, class V = hn::Vec<D>>
HWY_INLINE BsdfSampleLanes<D> SampleRoughDielectric(D d, V wix, V wiy, V wiz, V u1, V u2, V alpha,
                                                    V intIOR, V extIOR) {
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  const auto wiOk = hn::And(Normalize3(d, wix, wiy, wiz), hn::Ne(wiz, zero));
  auto valid = wiOk;
  const auto matched = IndexMatched(d, intIOR, extIOR);

  // Microfacet normal and the Fresnel term it sees.
  const V u = ClampSample(d, u1);
  V hx, hy, hz;
  SquareToBeckmann(d, u, u2, alpha, hx, hy, hz);
  const V c = Dot3(d, wix, wiy, wiz, hx, hy, hz);
  const FresnelLanes<D> fr = FresnelDielectric(d, c, extIOR, intIOR);
  const V scaled = hn::Mul(u, hn::Set(d, kRoughLobeSplit));
  const V v =
      hn::Min(hn::Add(hn::Sub(scaled, hn::Floor(scaled)), hn::Set(d, 0.5f / kRoughLobeSplit)),
              hn::Set(d, kWarpOneMinusEpsilon));
  const auto reflect = hn::Lt(v, fr.F);

  V rx, ry, rz, tx, ty, tz;
  Reflect(d, wix, wiy, wiz, hx, hy, hz, rx, ry, rz);
  Refract(d, wix, wiy, wiz, hx, hy, hz, c, fr, tx, ty, tz);
  BsdfSampleLanes<D> s;
  s.wox = hn::IfThenElse(reflect, rx, tx);
  s.woy = hn::IfThenElse(reflect, ry, ty);
  s.woz = hn::IfThenElse(reflect, rz, tz);
  // Reflection must stay on wi's side, refraction must cross. And h must face both wi and wo
  // (chi+ for the sampled h): through a backfacing h, wo would be a "refraction" whose
  // generalised half vector is another h' (with its own density), so the sample is invalid.
  const auto sameSide = hn::Gt(hn::Mul(s.woz, wiz), zero);
  const auto crossed = hn::Lt(hn::Mul(s.woz, wiz), zero);
  valid = hn::And(valid, hn::Or(hn::And(reflect, sameSide), hn::AndNot(reflect, crossed)));
  const V oDotH = Dot3(d, s.wox, s.woy, s.woz, hx, hy, hz);
  valid =
      hn::And(valid, hn::And(hn::Gt(hn::Mul(c, wiz), zero), hn::Gt(hn::Mul(oDotH, s.woz), zero)));

  valid = hn::And(valid, Normalize3(d, s.wox, s.woy, s.woz));
  const BsdfEvalLanes<D> e = RoughDielectricTerms(d, wix, wiy, wiz, s.wox, s.woy, s.woz, hx, hy, hz,
                                                  alpha, intIOR, extIOR);
  valid = hn::And(valid, hn::Gt(e.pdf, zero));
  const V cosOverPdf = DivOrZero(d, valid, hn::Abs(s.woz), e.pdf);
  s.weightR = s.weightG = s.weightB = hn::Mul(e.fR, cosOverPdf);
  s.pdf = e.pdf;
  s.eta = hn::IfThenElse(reflect, one, hn::Div(fr.etaT, fr.etaI));
  s.isDelta = matched;

  // Index matched: straight through, a Dirac of weight 1.
  s.wox = hn::IfThenElse(matched, hn::Neg(wix), s.wox);
  s.woy = hn::IfThenElse(matched, hn::Neg(wiy), s.woy);
  s.woz = hn::IfThenElse(matched, hn::Neg(wiz), s.woz);
  s.weightR = hn::IfThenElse(matched, one, s.weightR);
  s.weightG = s.weightB = s.weightR;
  s.pdf = hn::IfThenZeroElse(matched, s.pdf);
  s.eta = hn::IfThenElse(matched, one, s.eta);
  SanitizeSample(d, hn::Or(valid, hn::And(matched, wiOk)), s);
  return s;
}

/// The registry's traits of the rough "roughdielectric" (core/bsdf_types.h): alpha, intIOR and extIOR.
/// Sample and EvalPdf take the common lane parameters (core/bsdf_common-inl.h).
struct RoughDielectricBsdf {
  static constexpr std::array<BsdfParam, 2> kParams = {{{"alpha", BsdfSlot::kAlpha}, {"", BsdfSlot::kIor}}};
  template <class D, class V = hn::Vec<D>>
  static HWY_INLINE BsdfSampleLanes<D> Sample(D d, V wix, V wiy, V wiz, V u1, V u2, const BsdfParamLanes<D>& p) {
    return SampleRoughDielectric(d, wix, wiy, wiz, u1, u2, p.alpha, p.intIOR, p.extIOR);
  }
  template <class D, class V = hn::Vec<D>>
  static HWY_INLINE BsdfEvalLanes<D> EvalPdf(D d, V wix, V wiy, V wiz, V wox, V woy, V woz,
                                             const BsdfParamLanes<D>& p) {
    return EvalPdfRoughDielectric(d, wix, wiy, wiz, wox, woy, woz, p.alpha, p.intIOR, p.extIOR);
  }
};

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_CORE_BSDF_ROUGHDIELECTRIC_INL_H_ per-target guard
