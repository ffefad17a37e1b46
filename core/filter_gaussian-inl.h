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
/// offset = exp(alpha radius^2)); |x| <= radius also maps NaN offsets to 0. The exp is MathExp,
/// or with kNonPositive (for Highway's exp where every exponent of the support is at least
/// kExpNonPositiveMin: the float products alpha x x fall with |x|) HighwayExpNonPositive, the
/// same bits for fewer operations. The filter's constants and the exp are fixed at
/// construction, so a loop over many lanes neither reloads them nor re-tests the mode.
template <class D, bool kNonPositive>
class GaussianLanes {
 public:
  using V = hn::Vec<D>;
  GaussianLanes(D d, float alpha, float offset, float radius)
      : a_(hn::Set(d, alpha)), offset_(hn::Set(d, offset)), radius_(hn::Set(d, radius)) {}
  HWY_INLINE V operator()(V x) const {
    const D d;
    const V exponent = hn::Mul(hn::Mul(a_, x), x);
    const V e = kNonPositive ? HighwayExpNonPositive(d, exponent) : MathExp(d, exponent);
    const V w = hn::Max(hn::Zero(d), hn::Sub(e, offset_));
    return hn::IfThenElseZero(hn::Le(hn::Abs(x), radius_), w);
  }

 private:
  V a_, offset_, radius_;
};

/// Whether GaussianLanes<D, true> gives the current mode's weights for these constants.
inline bool GaussianNonPositiveExp(float alpha, float radius) {
  return GetSimdMath() == SimdMath::kHighway && alpha * radius * radius >= kExpNonPositiveMin;
}

/// Calls body(weight) with the GaussianLanes for the constants and the current mode.
template <class D, class Body>
HWY_INLINE void WithGaussianLanes(D d, float alpha, float offset, float radius, const Body& body) {
  if (GaussianNonPositiveExp(alpha, radius)) body(GaussianLanes<D, true>(d, alpha, offset, radius));
  else body(GaussianLanes<D, false>(d, alpha, offset, radius));
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_CORE_FILTER_GAUSSIAN_INL_H_
