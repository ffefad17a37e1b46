// exp, log, sin and cos for the SIMD kernels, in the process-wide mode of core/simd_math.h:
// kHighway is Highway's contrib/math (what the kernels called before this knob, bit for bit),
// kExact is libm lane by lane, kApprox the short polynomials below. Every kernel and the one-lane
// scalar APIs call these wrappers, so a mode changes SIMD and one-lane results alike. The mode is
// read once per call: the branch goes the same way for a whole render, so it predicts perfectly.
//
// kApprox, as measured by tests/simd_math_test.cpp against double-precision libm on dense sweeps
// of the call sites' domains (alike on every compiled target, AVX3 to SCALAR; the test's bounds
// are these maxima rounded up):
//   ApproxExp  relative error 2.9e-6 on [-87.3, 88] (bound 3.0e-6); below ln(FLT_MIN) = -87.34 an
//              absolute error under FLT_MIN (0 or a subnormal; exp(-inf) = 0); +inf above 88
//              (libm: above 88.72). exp(0) = 1 exactly.
//   ApproxLog  relative error 2.8e-7 on [2^-24, FLT_MAX] (bound 3.0e-7), worst near sqrt(1/2);
//              exactly 0 at 1; inputs below FLT_MIN (0, subnormals) give log(FLT_MIN) = -87.34.
//   ApproxSin, ApproxCos  absolute error 1.01e-6 and 0.99e-6 on [0, 2 pi) (bound 1.1e-6); the
//              reduction holds for |x| < 6400. sin(0) = +0 and cos(0) = 1 exactly.
// Highway's own, on the same sweeps: exp 1 ulp, log 1, sin 2, cos 2 (documented: 1, 4, 3, 3).
// NaN inputs give an unspecified value (0 or NaN by target): the call sites mask such lanes.
//
// Per-target include guard, as Highway's own *-inl.h headers.

#if defined(WF_CORE_SIMD_MATH_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_CORE_SIMD_MATH_INL_H_
#undef WF_CORE_SIMD_MATH_INL_H_
#else
#define WF_CORE_SIMD_MATH_INL_H_
#endif

#include <hwy/highway.h>
#include <hwy/contrib/math/math-inl.h>

#include <cmath>
#include <cstddef>

#include "core/simd_math.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// ---------------------------------------------------------------------------------------------
// kExact: libm on every lane, through an aligned buffer.

/// f(lane) for every lane of v, with f a scalar float function (std::exp, ...).
template <class D, class V, class F>
HWY_INLINE V PerLaneLibm(D d, V v, F f) {
  HWY_ALIGN float lanes[HWY_MAX_BYTES / sizeof(float)];
  hn::Store(v, d, lanes);
  for (size_t i = 0; i < hn::Lanes(d); ++i) lanes[i] = f(lanes[i]);
  return hn::Load(d, lanes);
}

// ---------------------------------------------------------------------------------------------
// kApprox: range reduction as Highway's (fewer constants), then shorter minimax polynomials
// (Lawson's algorithm on the reduced range; coefficients rounded to float).

/// e^x = 2^n e^r, n = round(x / ln 2), |r| <= ln2 / 2 (two-part ln 2, so r is exact to ~1 ulp),
/// e^r by a degree-4 polynomial (relative error 2.8e-6 before rounding), 2^n put in the exponent.
template <class D, class V>
HWY_INLINE V ApproxExp(D d, V x) {
  const hn::RebindToSigned<D> di;
  // Clamped so 2^n stays a float exponent: n = -127 gives the bit pattern of 0.
  const V xc = hn::Min(hn::Max(x, hn::Set(d, -88.0f)), hn::Set(d, 88.0f));
  const V n = hn::Round(hn::Mul(xc, hn::Set(d, 1.44269502162933349609f)));
  V r = hn::MulAdd(n, hn::Set(d, -0.693145751953125f), xc);
  r = hn::MulAdd(n, hn::Set(d, -1.428606765330187045e-6f), r);
  V p = hn::MulAdd(hn::Set(d, 0.041513942182064056f), r, hn::Set(d, 0.16787490248680115f));
  p = hn::MulAdd(p, r, hn::Set(d, 0.5000301599502563f));
  p = hn::MulAdd(p, r, hn::Set(d, 0.9999668002128601f));
  p = hn::MulAdd(p, r, hn::Set(d, 1.0f));
  const auto biased = hn::Add(hn::ConvertTo(di, n), hn::Set(di, 127));
  const V y = hn::Mul(p, hn::BitCast(d, hn::ShiftLeft<23>(biased)));
  return hn::IfThenElse(hn::Gt(x, hn::Set(d, 88.0f)), hn::Set(d, HUGE_VALF), y);
}

/// log y = e ln 2 + log m with m in [sqrt(1/2), sqrt(2)) from the bits of y; log m = 2 atanh(s),
/// s = (m - 1) / (m + 1), as 2s + s^3 (a0 + a1 s^2) (relative error 1.5e-7 before rounding).
template <class D, class V>
HWY_INLINE V ApproxLog(D d, V y) {
  const hn::RebindToSigned<D> di;
  const auto sqrtHalf = hn::Set(di, 0x3f3504f3);  // bits of sqrt(1/2)
  // Below FLT_MIN the exponent field no longer gives the exponent: clamp instead of rescaling.
  const auto bits = hn::Sub(hn::BitCast(di, hn::Max(y, hn::Set(d, 1.17549435e-38f))), sqrtHalf);
  const V e = hn::ConvertTo(d, hn::ShiftRight<23>(bits));  // arithmetic shift: e may be < 0
  const V m = hn::BitCast(d, hn::Add(hn::And(bits, hn::Set(di, 0x7fffff)), sqrtHalf));
  const V f = hn::Sub(m, hn::Set(d, 1.0f));  // exact (Sterbenz)
  const V s = hn::Div(f, hn::Add(f, hn::Set(d, 2.0f)));
  const V s2 = hn::Mul(s, s);
  const V p = hn::MulAdd(s2, hn::Set(d, 0.41201290488243103f), hn::Set(d, 0.6665563583374023f));
  const V logM = hn::MulAdd(hn::Mul(s, s2), p, hn::Add(s, s));
  return hn::MulAdd(e, hn::Set(d, 0.693147182464599609f), logM);
}

/// sin x and cos x from one reduction: q = round(x / (pi/2)), r = x - q pi/2 with a three-part
/// pi/2 whose first two parts have 8 and 12 bits (q * part exact for |q| < 4096, also without
/// FMA), then sin r (degree 5, error 9.4e-7) and cos r (degree 6, 3.2e-8) on |r| <= pi/4, and
/// the quadrant's swap and signs.
template <class D, class V>
HWY_INLINE void ApproxSinCos(D d, V x, V& sinX, V& cosX) {
  const hn::RebindToSigned<D> di;
  const V qf = hn::Round(hn::Mul(x, hn::Set(d, 0.636619746685028076f)));
  V r = hn::MulAdd(qf, hn::Set(d, -1.5703125f), x);
  r = hn::MulAdd(qf, hn::Set(d, -4.838705062866211e-4f), r);
  r = hn::MulAdd(qf, hn::Set(d, 4.371138828673793e-8f), r);
  const V r2 = hn::Mul(r, r);
  const V sinPoly = hn::MulAdd(r2, hn::Set(d, 0.008153097704052925f), hn::Set(d, -0.1666283756494522f));
  const V sinR = hn::MulAdd(hn::Mul(r, r2), sinPoly, r);
  V cosPoly = hn::MulAdd(r2, hn::Set(d, -0.001359799993224442f), hn::Set(d, 0.04165630787611008f));
  cosPoly = hn::MulAdd(cosPoly, r2, hn::Set(d, -0.49999895691871643f));
  const V cosR = hn::MulAdd(cosPoly, r2, hn::Set(d, 1.0f));
  // Quadrant q: sin = (sin r, cos r, -sin r, -cos r), cos = (cos r, -sin r, -cos r, sin r).
  const auto q = hn::ConvertTo(di, qf);
  const auto swap = hn::RebindMask(d, hn::Ne(hn::And(q, hn::Set(di, 1)), hn::Zero(di)));
  const V sinSign = hn::BitCast(d, hn::ShiftLeft<30>(hn::And(q, hn::Set(di, 2))));
  const V cosSign = hn::BitCast(d, hn::ShiftLeft<30>(hn::And(hn::Add(q, hn::Set(di, 1)), hn::Set(di, 2))));
  sinX = hn::Xor(hn::IfThenElse(swap, cosR, sinR), sinSign);
  cosX = hn::Xor(hn::IfThenElse(swap, sinR, cosR), cosSign);
}

// ---------------------------------------------------------------------------------------------
// The wrappers the kernels call.

/// e^x per lane in the current SimdMath mode (0 for very negative x, never NaN for finite x).
template <class D, class V>
HWY_INLINE V MathExp(D d, V x) {
  switch (GetSimdMath()) {
    case SimdMath::kExact:
      return PerLaneLibm(d, x, [](float v) { return std::exp(v); });
    case SimdMath::kApprox:
      return ApproxExp(d, x);
    case SimdMath::kHighway:
      break;
  }
  return hn::Exp(d, x);
}

/// Lowest x for HighwayExpNonPositive: q = round(x / ln 2) stays >= -126, so 2^q is a normal
/// float.
inline constexpr float kExpNonPositiveMin = -87.33f;

/// hn::Exp bit for bit on [kExpNonPositiveMin, 0] (the gaussian filter's exponents), with about
/// a third fewer operations. It calls Highway's own reduction, polynomial and 2^q
/// (contrib/math's ExpImpl<float>) and leaves out what this range does not need: x <= 0 fixes
/// the rounding offset's sign (-0.5, as Highway's Or(0.5, sign of x), and +0 and -0.5
/// truncate to the same q); 2^q is normal, so one multiply scales exactly as Highway's two
/// (the first of which is exact); and no lane is below Highway's flush-to-zero bound. Other x
/// give unspecified values.
template <class D, class V>
HWY_INLINE V HighwayExpNonPositive(D d, V x) {
  hn::impl::ExpImpl<float> impl;
  const auto q = impl.ToInt32(d, hn::MulAdd(x, hn::Set(d, 1.442695040888963407359924681f), hn::Set(d, -0.5f)));
  const V y = hn::Add(impl.ExpPoly(d, impl.ExpReduce(d, x, q)), hn::Set(d, 1.0f));
  return hn::Mul(y, impl.Pow2I(d, q));
}

/// e^x for x in [kExpNonPositiveMin, 0] in the current mode: MathExp's value bit for bit.
template <class D, class V>
HWY_INLINE V MathExpNonPositive(D d, V x) {
  if (GetSimdMath() == SimdMath::kHighway) return HighwayExpNonPositive(d, x);
  return MathExp(d, x);
}

/// Natural log per lane in the current mode, for y > 0 (exactly 0 at y = 1 in every mode).
template <class D, class V>
HWY_INLINE V MathLog(D d, V y) {
  switch (GetSimdMath()) {
    case SimdMath::kExact:
      return PerLaneLibm(d, y, [](float v) { return std::log(v); });
    case SimdMath::kApprox:
      return ApproxLog(d, y);
    case SimdMath::kHighway:
      break;
  }
  return hn::Log(d, y);
}

/// sin x and cos x per lane in the current mode (kApprox shares one range reduction).
template <class D, class V>
HWY_INLINE void MathSinCos(D d, V x, V& sinX, V& cosX) {
  switch (GetSimdMath()) {
    case SimdMath::kExact:
      sinX = PerLaneLibm(d, x, [](float v) { return std::sin(v); });
      cosX = PerLaneLibm(d, x, [](float v) { return std::cos(v); });
      return;
    case SimdMath::kApprox:
      ApproxSinCos(d, x, sinX, cosX);
      return;
    case SimdMath::kHighway:
      break;
  }
  sinX = hn::Sin(d, x);
  cosX = hn::Cos(d, x);
}

/// sin x per lane in the current mode.
template <class D, class V>
HWY_INLINE V MathSin(D d, V x) {
  switch (GetSimdMath()) {
    case SimdMath::kExact:
      return PerLaneLibm(d, x, [](float v) { return std::sin(v); });
    case SimdMath::kApprox: {
      V s, c;
      ApproxSinCos(d, x, s, c);
      return s;
    }
    case SimdMath::kHighway:
      break;
  }
  return hn::Sin(d, x);
}

/// cos x per lane in the current mode.
template <class D, class V>
HWY_INLINE V MathCos(D d, V x) {
  switch (GetSimdMath()) {
    case SimdMath::kExact:
      return PerLaneLibm(d, x, [](float v) { return std::cos(v); });
    case SimdMath::kApprox: {
      V s, c;
      ApproxSinCos(d, x, s, c);
      return c;
    }
    case SimdMath::kHighway:
      break;
  }
  return hn::Cos(d, x);
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_CORE_SIMD_MATH_INL_H_ per-target guard
