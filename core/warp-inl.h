// Sample warps (Nori's definitions) written once as Highway code over a descriptor D, so the
// wavefront BSDF kernels run them on full SIMD vectors and core/warp.cpp runs the very same
// maths on one lane (CappedTag<float, 1>) for the statistical tests.
//
// Conventions: inputs u1, u2 are uniform samples in [0, 1); they are clamped to
// [0, 1 - 2^-24] first, so u = 1 from a careless caller behaves like the largest float below 1.
// Directions are unit vectors in the local frame (z up). Densities are per unit area for the
// planar warps and per unit solid angle for the directional ones, and are 0 (never NaN) outside
// the support. No input in [0, 1] produces NaN or Inf.
//
// Per-target include guard, as Highway's own *-inl.h headers: this file is re-included once per
// target by foreach_target.h.

#if defined(WF_CORE_WARP_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_CORE_WARP_INL_H_
#undef WF_CORE_WARP_INL_H_
#else
#define WF_CORE_WARP_INL_H_
#endif

#include <hwy/highway.h>
#include <hwy/contrib/math/math-inl.h>

#include "core/simd_math-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Largest float below 1: the top of the sample range.
inline constexpr float kWarpOneMinusEpsilon = 0x1.fffffep-1f;
// Sampled points may land a rounding error outside a closed support (r = 1 on the disk,
// b0 + b1 = 1 on the triangle); the pdf accepts them so pdf(sample) is never 0.
inline constexpr float kWarpSupportSlack = 1e-6f;
// Beckmann roughness is clamped below: alpha = 0 would divide 0 by 0 in the pdf.
inline constexpr float kWarpMinBeckmannAlpha = 1e-6f;
// exp(-87) is about the smallest normal float; Beckmann densities below it are returned as 0
// so that exp underflow and cos^3 underflow can never meet as 0/0.
inline constexpr float kWarpBeckmannMaxExponent = 87.0f;

/// Clamps a sample to [0, 1 - 2^-24].
template <class D, class V = hn::Vec<D>>
HWY_INLINE V ClampSample(D d, V u) {
  return hn::Min(hn::Max(u, hn::Zero(d)), hn::Set(d, kWarpOneMinusEpsilon));
}

/// log(1 - u) for u in [0, 1 - 2^-24], accurate for small u (the log1p trick: log(y) scaled by
/// the rounding of y = 1 - u). Written out because Highway documents Log1p only for x >= 0.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V LogOneMinus(D d, V u) {
  const V one = hn::Set(d, 1.0f);
  const V y = hn::Sub(one, u);
  const auto rounded = hn::Eq(y, one);  // u below half an ulp of 1: log(1 - u) = -u
  const V denom = hn::IfThenElse(rounded, one, hn::Sub(one, y));
  const V scaled = hn::Mul(MathLog(d, y), hn::Div(u, denom));
  return hn::IfThenElse(rounded, hn::Neg(u), scaled);
}

/// cos and sin of phi = 2 pi u, u in [0, 1).
template <class D, class V = hn::Vec<D>>
HWY_INLINE void CosSinTwoPi(D d, V u, V& c, V& s) {
  const V phi = hn::Mul(u, hn::Set(d, 6.28318530717958647692f));
  MathSinCos(d, phi, s, c);
}

// ---------------------------------------------------------------------------------------------
// Planar warps (density per unit area)

/// Identity on [0,1)^2.
template <class D, class V = hn::Vec<D>>
HWY_INLINE void SquareToUniformSquare(D d, V u1, V u2, V& x, V& y) {
  x = ClampSample(d, u1);
  y = ClampSample(d, u2);
}
/// 1 on [0,1]^2, else 0.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V SquareToUniformSquarePdf(D d, V x, V y) {
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  const auto inside =
      hn::And(hn::And(hn::Ge(x, zero), hn::Le(x, one)), hn::And(hn::Ge(y, zero), hn::Le(y, one)));
  return hn::IfThenElseZero(inside, one);
}

/// 1D tent on [-1,1] by inverting its cdf: sqrt(2u) - 1 below u = 1/2, 1 - sqrt(2 - 2u) above
/// (2 - 2u is exact there, so the top end keeps full precision).
template <class D, class V = hn::Vec<D>>
HWY_INLINE V UnitToTent(D d, V u) {
  const V one = hn::Set(d, 1.0f), two = hn::Set(d, 2.0f);
  const V twoU = hn::Mul(two, u);
  const V low = hn::Sub(hn::Sqrt(twoU), one);
  const V high = hn::Sub(one, hn::Sqrt(hn::Sub(two, twoU)));
  return hn::IfThenElse(hn::Lt(u, hn::Set(d, 0.5f)), low, high);
}
/// Separable 2D tent on [-1,1]^2 (Nori's squareToTent).
template <class D, class V = hn::Vec<D>>
HWY_INLINE void SquareToTent(D d, V u1, V u2, V& x, V& y) {
  x = UnitToTent(d, ClampSample(d, u1));
  y = UnitToTent(d, ClampSample(d, u2));
}
/// (1 - |x|)(1 - |y|) on [-1,1]^2, else 0.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V SquareToTentPdf(D d, V x, V y) {
  const V one = hn::Set(d, 1.0f), zero = hn::Zero(d);
  const V wx = hn::Max(hn::Sub(one, hn::Abs(x)), zero);
  const V wy = hn::Max(hn::Sub(one, hn::Abs(y)), zero);
  return hn::Mul(wx, wy);
}

/// Uniform unit disk, polar map: r = sqrt(u1), phi = 2 pi u2.
template <class D, class V = hn::Vec<D>>
HWY_INLINE void SquareToUniformDisk(D d, V u1, V u2, V& x, V& y) {
  const V r = hn::Sqrt(ClampSample(d, u1));
  V c, s;
  CosSinTwoPi(d, ClampSample(d, u2), c, s);
  x = hn::Mul(r, c);
  y = hn::Mul(r, s);
}
/// 1/pi inside the unit disk (closed, with kWarpSupportSlack), else 0.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V SquareToUniformDiskPdf(D d, V x, V y) {
  const V r2 = hn::MulAdd(x, x, hn::Mul(y, y));
  const auto inside = hn::Le(r2, hn::Set(d, 1.0f + kWarpSupportSlack));
  return hn::IfThenElseZero(inside, hn::Set(d, 0.31830988618379067154f));
}

/// Uniform barycentrics (b0, b1) on a triangle: b0 = 1 - sqrt(u1), b1 = u2 sqrt(u1)
/// (Shirley's map; b2 = 1 - b0 - b1 = sqrt(u1)(1 - u2) >= 0).
template <class D, class V = hn::Vec<D>>
HWY_INLINE void SquareToUniformTriangle(D d, V u1, V u2, V& b0, V& b1) {
  const V su1 = hn::Sqrt(ClampSample(d, u1));
  b0 = hn::Sub(hn::Set(d, 1.0f), su1);
  b1 = hn::Mul(ClampSample(d, u2), su1);
}
/// Density over the (b0, b1) plane: 2 on the reference triangle b0, b1 >= 0, b0 + b1 <= 1
/// (area 1/2), else 0. A triangle of area A has density 1/A; that scaling is the caller's.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V SquareToUniformTrianglePdf(D d, V b0, V b1) {
  const V zero = hn::Zero(d);
  const auto inside = hn::And(hn::And(hn::Ge(b0, zero), hn::Ge(b1, zero)),
                              hn::Le(hn::Add(b0, b1), hn::Set(d, 1.0f + kWarpSupportSlack)));
  return hn::IfThenElseZero(inside, hn::Set(d, 2.0f));
}

// ---------------------------------------------------------------------------------------------
// Directional warps (density per unit solid angle, local frame, z up)

/// Uniform unit sphere: z = 1 - 2 u1, sin(theta) = 2 sqrt(u1 (1 - u1)) (no 1 - z^2
/// cancellation at the poles), phi = 2 pi u2.
template <class D, class V = hn::Vec<D>>
HWY_INLINE void SquareToUniformSphere(D d, V u1, V u2, V& x, V& y, V& z) {
  const V one = hn::Set(d, 1.0f), two = hn::Set(d, 2.0f);
  const V a = ClampSample(d, u1);
  z = hn::NegMulAdd(two, a, one);
  const V r = hn::Mul(two, hn::Sqrt(hn::Mul(a, hn::Sub(one, a))));
  V c, s;
  CosSinTwoPi(d, ClampSample(d, u2), c, s);
  x = hn::Mul(r, c);
  y = hn::Mul(r, s);
}
/// 1/(4 pi) everywhere (the direction is assumed to be a unit vector).
template <class D, class V = hn::Vec<D>>
HWY_INLINE V SquareToUniformSpherePdf(D d, V, V, V) {
  return hn::Set(d, 0.07957747154594766788f);
}

/// Uniform upper hemisphere: z = 1 - u1 in (0, 1], sin(theta) = sqrt(u1 (2 - u1)).
template <class D, class V = hn::Vec<D>>
HWY_INLINE void SquareToUniformHemisphere(D d, V u1, V u2, V& x, V& y, V& z) {
  const V one = hn::Set(d, 1.0f);
  const V a = ClampSample(d, u1);
  z = hn::Sub(one, a);
  const V r = hn::Sqrt(hn::Mul(a, hn::Add(one, z)));
  V c, s;
  CosSinTwoPi(d, ClampSample(d, u2), c, s);
  x = hn::Mul(r, c);
  y = hn::Mul(r, s);
}
/// 1/(2 pi) for z >= 0, else 0.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V SquareToUniformHemispherePdf(D d, V, V, V z) {
  return hn::IfThenElseZero(hn::Ge(z, hn::Zero(d)), hn::Set(d, 0.15915494309189533577f));
}

/// Cosine-weighted upper hemisphere (Malley): a uniform disk point lifted to the hemisphere,
/// with z = sqrt(1 - u1) taken directly from the sample so that z > 0 even at u1 -> 1.
template <class D, class V = hn::Vec<D>>
HWY_INLINE void SquareToCosineHemisphere(D d, V u1, V u2, V& x, V& y, V& z) {
  const V a = ClampSample(d, u1);
  SquareToUniformDisk(d, a, u2, x, y);
  z = hn::Sqrt(hn::Sub(hn::Set(d, 1.0f), a));
}
/// cos(theta)/pi = z/pi for z >= 0, else 0.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V SquareToCosineHemispherePdf(D d, V, V, V z) {
  return hn::Mul(hn::Max(z, hn::Zero(d)), hn::Set(d, 0.31830988618379067154f));
}

/// Beckmann microfacet normal (Nori): phi = 2 pi u1, tan^2(theta) = -alpha^2 log(1 - u2).
template <class D, class V = hn::Vec<D>>
HWY_INLINE void SquareToBeckmann(D d, V u1, V u2, V alpha, V& x, V& y, V& z) {
  const V one = hn::Set(d, 1.0f);
  const V a = hn::Max(alpha, hn::Set(d, kWarpMinBeckmannAlpha));
  const V tan2 = hn::Neg(hn::Mul(hn::Mul(a, a), LogOneMinus(d, ClampSample(d, u2))));
  const V cosTheta = hn::Div(one, hn::Sqrt(hn::Add(one, tan2)));
  const V sinTheta = hn::Mul(hn::Sqrt(tan2), cosTheta);
  V c, s;
  CosSinTwoPi(d, ClampSample(d, u1), c, s);
  x = hn::Mul(sinTheta, c);
  y = hn::Mul(sinTheta, s);
  z = cosTheta;
}
/// D(m) cos(theta_m) with D = exp(-tan^2/alpha^2) / (pi alpha^2 cos^4): integrates to 1 over
/// the hemisphere. m must be a unit vector. tan^2 is (x^2 + y^2) / z^2, not (1 - z^2) / z^2,
/// which would round to 0 for alpha ~ 1e-4 where z == 1.0f. Returns 0 for z <= 0 and wherever
/// exp(-tan^2/alpha^2) < exp(-87), so grazing angles give 0 instead of 0/0.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V SquareToBeckmannPdf(D d, V x, V y, V z, V alpha) {
  const V one = hn::Set(d, 1.0f);
  const V a = hn::Max(alpha, hn::Set(d, kWarpMinBeckmannAlpha));
  const V a2 = hn::Mul(a, a);
  const V sin2 = hn::MulAdd(x, x, hn::Mul(y, y));
  const V z2a2 = hn::Mul(hn::Mul(z, z), a2);  // tan^2/alpha^2 = sin2 / z2a2
  // Compare before dividing: every product here is finite, so the mask is exact.
  const auto valid = hn::And(hn::Gt(z, hn::Zero(d)),
                             hn::Lt(sin2, hn::Mul(z2a2, hn::Set(d, kWarpBeckmannMaxExponent))));
  // Dead lanes get harmless stand-ins so no lane ever divides by 0.
  const V safeZ = hn::IfThenElse(valid, z, one);
  const V exponent = hn::Neg(hn::Div(sin2, hn::IfThenElse(valid, z2a2, one)));
  const V denom = hn::Mul(hn::Mul(hn::Set(d, 3.14159265358979323846f), a2),
                          hn::Mul(safeZ, hn::Mul(safeZ, safeZ)));
  return hn::IfThenElseZero(valid, hn::Div(MathExp(d, exponent), denom));
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_CORE_WARP_INL_H_ per-target guard
