// Shared pieces of the BSDF kernels, written once as Highway code over a descriptor D: the lane
// structs that carry a sample or an evaluation, exact dielectric Fresnel, reflection and
// refraction, the Beckmann distribution and Walter's rational Smith G1. The convention (local
// frame, wi towards the previous vertex, what Sample/Eval/Pdf return) is stated once, in
// core/bsdf.h.
//
// Numerical policy: every function is total. Lanes whose inputs are degenerate (zero-length
// vectors, grazing angles, 0/0) produce 0 through masks, never NaN or Inf, and no branch looks
// at lane values, so lanes of different materials can share a vector.
//
// Per-target include guard, as Highway's own *-inl.h headers.

#if defined(WF_CORE_BSDF_COMMON_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_CORE_BSDF_COMMON_INL_H_
#undef WF_CORE_BSDF_COMMON_INL_H_
#else
#define WF_CORE_BSDF_COMMON_INL_H_
#endif

#include <array>

#include <hwy/highway.h>

#include "core/bsdf_types.h"
#include "core/warp-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

inline constexpr float kBsdfInvPi = 0.31830988618379067154f;
// Squared lengths below this count as zero-length vectors (h = wi + wo of opposite grazing
// directions, a zero wi from a careless caller); 1e-30 leaves room for squaring without
// reaching the denormal range.
inline constexpr float kBsdfMinLength2 = 1e-30f;
// |intIOR - extIOR| at or below this (relative) means index matched: the rough dielectric is
// then a pass-through Dirac, because its transmission lobe collapses onto wo = -wi and the
// Jacobian's denominator (eta_i wi.h + eta_o wo.h)^2 goes to 0.
inline constexpr float kBsdfIndexMatchedTolerance = 1e-5f;

/// One BSDF sample per lane (local frame). weight = f |cos theta_o| / pdf (Dirac: the lobe's
/// weight), pdf in solid angle (0 for Dirac lobes and invalid lanes), eta = eta_t / eta_i of the
/// interface crossed (1 for reflection). Invalid lanes: weight 0, pdf 0, finite wo.
template <class D>
struct BsdfSampleLanes {
  hn::Vec<D> wox, woy, woz;
  hn::Vec<D> weightR, weightG, weightB;
  hn::Vec<D> pdf, eta;
  hn::Mask<D> isDelta;
};

/// f(wi, wo) without the cosine, and the solid-angle pdf of sampling wo given wi.
template <class D>
struct BsdfEvalLanes {
  hn::Vec<D> fR, fG, fB;
  hn::Vec<D> pdf;
};

/// The parameters of one vector of lanes, by slot (BsdfSlot); a type reads only the slots its
/// traits list in kParams, and callers may leave the others at any value.
template <class D>
struct BsdfParamLanes {
  hn::Vec<D> r, g, b;  ///< kColour
  hn::Vec<D> alpha;    ///< kAlpha
  hn::Vec<D> intIOR, extIOR;  ///< kIor
};

/// Whether a type's parameter list (a traits struct's kParams) reads `slot`.
template <size_t N>
constexpr bool ReadsSlot(const std::array<BsdfParam, N>& params, BsdfSlot slot) {
  for (const BsdfParam& p : params)
    if (p.slot == slot) return true;
  return false;
}

/// Exact dielectric Fresnel term and the refraction quantities that come with it.
template <class D>
struct FresnelLanes {
  hn::Vec<D> F;           ///< reflectance for unpolarised light, 1 under total internal reflection
  hn::Vec<D> cosT;        ///< |cos| of the refracted direction (0 under TIR)
  hn::Vec<D> etaI, etaT;  ///< IOR on the incident side and on the other side
  hn::Vec<D> relEta;      ///< etaI / etaT
};

/// num / den where `ok`, else 0; dead lanes divide by 1 so no lane ever computes x/0.
template <class D, class V = hn::Vec<D>, class M = hn::Mask<D>>
HWY_INLINE V DivOrZero(D d, M ok, V num, V den) {
  return hn::IfThenElseZero(ok, hn::Div(num, hn::IfThenElse(ok, den, hn::Set(d, 1.0f))));
}

/// a . b of lane vectors.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V Dot3(D, V ax, V ay, V az, V bx, V by, V bz) {
  return hn::MulAdd(ax, bx, hn::MulAdd(ay, by, hn::Mul(az, bz)));
}

/// Normalises (x, y, z) in place; returns the lanes whose length was usable. Unusable lanes
/// become (0, 0, 1) so later arithmetic on them stays finite.
template <class D, class V = hn::Vec<D>>
HWY_INLINE hn::Mask<D> Normalize3(D d, V& x, V& y, V& z) {
  const V len2 = Dot3(d, x, y, z, x, y, z);
  const auto ok = hn::And(hn::Gt(len2, hn::Set(d, kBsdfMinLength2)), hn::IsFinite(len2));
  const V inv = hn::Div(hn::Set(d, 1.0f), hn::Sqrt(hn::IfThenElse(ok, len2, hn::Set(d, 1.0f))));
  x = hn::IfThenElseZero(ok, hn::Mul(x, inv));
  y = hn::IfThenElseZero(ok, hn::Mul(y, inv));
  z = hn::IfThenElse(ok, hn::Mul(z, inv), hn::Set(d, 1.0f));
  return ok;
}

/// Exact Fresnel reflectance of a smooth dielectric interface for unpolarised light.
/// cosI = cos of the incident direction against the interface normal; cosI < 0 means the
/// direction is on the interior (intIOR) side, so the IORs swap. Index matched -> 0 (as Nori),
/// total internal reflection -> 1, grazing (cosI = 0) -> 1.
template <class D, class V = hn::Vec<D>>
HWY_INLINE FresnelLanes<D> FresnelDielectric(D d, V cosI, V extIOR, V intIOR) {
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  const V c0 = hn::Min(hn::Max(cosI, hn::Set(d, -1.0f)), one);  // not-quite-unit inputs
  const auto inside = hn::Lt(c0, zero);
  FresnelLanes<D> r;
  r.etaI = hn::IfThenElse(inside, intIOR, extIOR);
  r.etaT = hn::IfThenElse(inside, extIOR, intIOR);
  r.relEta = hn::Div(r.etaI, r.etaT);
  const V c = hn::Abs(c0);
  // cos^2 theta_t = 1 - relEta^2 (1 - c^2) by Snell, written as (1 - relEta^2) + relEta^2 c^2:
  // exact (= c^2) when the indices match and accurate at grazing c, where 1 - sin^2 rounds.
  const V eta2 = hn::Mul(r.relEta, r.relEta);
  const V oneMinusEta2 = hn::Mul(hn::Sub(one, r.relEta), hn::Add(one, r.relEta));
  const V cos2T = hn::MulAdd(eta2, hn::Mul(c, c), oneMinusEta2);
  const auto tir = hn::Le(cos2T, zero);
  r.cosT = hn::IfThenZeroElse(tir, hn::Sqrt(hn::Max(cos2T, zero)));
  // Both denominators vanish only when c = cosT = 0 (grazing, relEta = 1): F = 1 there.
  const V iC = hn::Mul(r.etaI, c), tC = hn::Mul(r.etaT, c);
  const V iT = hn::Mul(r.etaI, r.cosT), tT = hn::Mul(r.etaT, r.cosT);
  const V denS = hn::Add(iC, tT), denP = hn::Add(tC, iT);
  const auto ok = hn::And(hn::Gt(denS, zero), hn::Gt(denP, zero));
  const V rs = DivOrZero(d, ok, hn::Sub(iC, tT), denS);
  const V rp = DivOrZero(d, ok, hn::Sub(tC, iT), denP);
  const V f = hn::Mul(hn::Set(d, 0.5f), hn::MulAdd(rs, rs, hn::Mul(rp, rp)));
  const auto matched = hn::Eq(extIOR, intIOR);
  r.F = hn::IfThenZeroElse(matched, hn::IfThenElse(hn::Or(tir, hn::Not(ok)), one, hn::Min(f, one)));
  return r;
}

/// Mirror reflection of w about the unit normal (hx, hy, hz): 2 (w.h) h - w.
template <class D, class V = hn::Vec<D>>
HWY_INLINE void Reflect(D d, V wx, V wy, V wz, V hx, V hy, V hz, V& ox, V& oy, V& oz) {
  const V c = Dot3(d, wx, wy, wz, hx, hy, hz);
  const V c2 = hn::Add(c, c);
  ox = hn::MulSub(c2, hx, wx);
  oy = hn::MulSub(c2, hy, wy);
  oz = hn::MulSub(c2, hz, wz);
}

/// Refraction of the unit vector w through the interface with unit normal h, given c = w.h and
/// the Fresnel quantities for c: -relEta w + (relEta c - sign(c) cosT) h, a unit vector on the
/// far side of h. Meaningless under TIR (callers mask those lanes).
template <class D, class V = hn::Vec<D>>
HWY_INLINE void Refract(D d, V wx, V wy, V wz, V hx, V hy, V hz, V c, const FresnelLanes<D>& fr,
                        V& ox, V& oy, V& oz) {
  const V signedCosT = hn::CopySign(fr.cosT, c);
  const V k = hn::MulSub(fr.relEta, c, signedCosT);
  const V negEta = hn::Neg(fr.relEta);
  ox = hn::MulAdd(negEta, wx, hn::Mul(k, hx));
  oy = hn::MulAdd(negEta, wy, hn::Mul(k, hy));
  oz = hn::MulAdd(negEta, wz, hn::Mul(k, hz));
  (void)d;
}

/// Nori's Beckmann term "D(theta_h) cos(theta_h)": the density of SquareToBeckmann per unit
/// solid angle, exp(-tan^2/alpha^2) / (pi alpha^2 cos^3). Dividing by cos(theta_h) gives the
/// textbook D(h) of Walter et al. 2007. h must be a unit vector; 0 for h.z <= 0.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V BeckmannDCos(D d, V hx, V hy, V hz, V alpha) {
  return SquareToBeckmannPdf(d, hx, hy, hz, alpha);
}

/// Walter's rational approximation of the Beckmann Smith G1, divided by |cos theta_v|:
/// G1(v, h) / |v.z| with G1 = chi+((v.h)/(v.z)) * (b < 1.6 ? (3.535 b + 2.181 b^2) /
/// (1 + 2.276 b + 2.577 b^2) : 1) and b = |v.z| / (alpha sin theta_v). Returned over |v.z| because
/// that is how every BSDF uses it (G / (4 cos_i cos_o)), and the quotient stays finite at grazing
/// angles where G1 and cos both go to 0: (3.535 + 2.181 b) / (alpha sin (1 + 2.276 b + 2.577 b^2)).
/// v need not be unit length (only ratios of its components enter), vDotH is v.h.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V SmithG1OverCos(D d, V vx, V vy, V vz, V vDotH, V alpha) {
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  const auto chiPlus = hn::Gt(hn::Mul(vDotH, vz), zero);  // (v.h)/(v.n) > 0 without dividing
  const V cosV = hn::Abs(vz);
  const V aSin = hn::Mul(hn::Max(alpha, hn::Set(d, kWarpMinBeckmannAlpha)),
                         hn::Sqrt(hn::MulAdd(vx, vx, hn::Mul(vy, vy))));
  // b < 1.6 tested as cos < 1.6 alpha sin: no division, exact at sin = 0 (normal incidence).
  const auto rational = hn::Lt(cosV, hn::Mul(hn::Set(d, 1.6f), aSin));
  const V safeASin = hn::IfThenElse(rational, aSin, one);
  const V b = hn::Div(cosV, safeASin);
  const V num = hn::MulAdd(hn::Set(d, 2.181f), b, hn::Set(d, 3.535f));
  const V den = hn::MulAdd(hn::MulAdd(hn::Set(d, 2.577f), b, hn::Set(d, 2.276f)), b, one);
  const V g1Rational = hn::Div(num, hn::Mul(safeASin, den));
  const auto cosOk = hn::Gt(cosV, zero);
  const V g1Smooth = DivOrZero(d, cosOk, one, cosV);  // G1 = 1
  return hn::IfThenElseZero(hn::And(chiPlus, cosOk),
                            hn::IfThenElse(rational, g1Rational, g1Smooth));
}

/// Zeroes lanes that are not `valid` or that hold any non-finite value, so no NaN or Inf can
/// leave a sample: weight 0, pdf 0, eta 1, wo finite ((0, 0, 1) if it was not).
template <class D, class M = hn::Mask<D>>
HWY_INLINE void SanitizeSample(D d, M valid, BsdfSampleLanes<D>& s) {
  const auto finiteWo =
      hn::And(hn::IsFinite(s.wox), hn::And(hn::IsFinite(s.woy), hn::IsFinite(s.woz)));
  const auto finite =
      hn::And(finiteWo, hn::And(hn::And(hn::IsFinite(s.weightR), hn::IsFinite(s.weightG)),
                                hn::And(hn::IsFinite(s.weightB), hn::IsFinite(s.pdf))));
  const auto ok = hn::And(valid, hn::And(finite, hn::IsFinite(s.eta)));
  s.wox = hn::IfThenElseZero(finiteWo, s.wox);
  s.woy = hn::IfThenElseZero(finiteWo, s.woy);
  s.woz = hn::IfThenElse(finiteWo, s.woz, hn::Set(d, 1.0f));
  s.weightR = hn::IfThenElseZero(ok, s.weightR);
  s.weightG = hn::IfThenElseZero(ok, s.weightG);
  s.weightB = hn::IfThenElseZero(ok, s.weightB);
  s.pdf = hn::IfThenElseZero(ok, s.pdf);
  s.eta = hn::IfThenElse(ok, s.eta, hn::Set(d, 1.0f));
}

/// The same for an evaluation: f and pdf become 0 outside `valid` and wherever not finite.
template <class D, class M = hn::Mask<D>>
HWY_INLINE void SanitizeEval(D d, M valid, BsdfEvalLanes<D>& e) {
  const auto finite = hn::And(hn::And(hn::IsFinite(e.fR), hn::IsFinite(e.fG)),
                              hn::And(hn::IsFinite(e.fB), hn::IsFinite(e.pdf)));
  const auto ok = hn::And(valid, finite);
  e.fR = hn::IfThenElseZero(ok, e.fR);
  e.fG = hn::IfThenElseZero(ok, e.fG);
  e.fB = hn::IfThenElseZero(ok, e.fB);
  e.pdf = hn::IfThenElseZero(ok, e.pdf);
  (void)d;
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_CORE_BSDF_COMMON_INL_H_ per-target guard
