// Nori's gaussian filter weight on SIMD lanes, the one formula both the filter
// (core/filter_simd.cpp) and the film's fused splat (core/film_splat_simd.cpp) evaluate, so a
// pixel's weight is bitwise the same whichever path computed it.
// Per-target include guard (Highway's -inl.h convention).
#if defined(WF_CORE_FILTER_GAUSSIAN_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_CORE_FILTER_GAUSSIAN_INL_H_
#undef WF_CORE_FILTER_GAUSSIAN_INL_H_
#else
#define WF_CORE_FILTER_GAUSSIAN_INL_H_
#endif

#include <hwy/contrib/math/math-inl.h>
#include <hwy/highway.h>

#include "core/simd_math-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// |x| <= radius ? max(0, exp(alpha x^2) - offset) : 0 per lane (alpha = -1 / (2 stddev^2),
/// offset = exp(alpha radius^2)); |x| <= radius also maps NaN offsets to 0. Where every exponent
/// of the support is at least kExpNonPositiveMin (the float products alpha x x fall with |x|),
/// the exp is MathExpNonPositive: the same bits for fewer operations.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V GaussianWeightLanes(D d, float alpha, float offset, float radius, V x) {
  const V a = hn::Set(d, alpha);
  const V exponent = hn::Mul(hn::Mul(a, x), x);
  const V e = alpha * radius * radius >= kExpNonPositiveMin ? MathExpNonPositive(d, exponent) : MathExp(d, exponent);
  const V w = hn::Max(hn::Zero(d), hn::Sub(e, hn::Set(d, offset)));
  return hn::IfThenElseZero(hn::Le(hn::Abs(x), hn::Set(d, radius)), w);
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_CORE_FILTER_GAUSSIAN_INL_H_
