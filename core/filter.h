#pragma once
// Nori's image reconstruction filters, evaluated exactly (Nori tabulates them; we do not, so
// a weight never depends on a table resolution). The 2D weight of an offset (dx, dy) is the
// separable product EvalFilter(dx) * EvalFilter(dy). Filters are not normalised: the film
// divides by the sum of weights, so only their shape matters.

#include <cmath>
#include <cstddef>

#include "core/filter_desc.h"

namespace wf {

/// 1D filter weight at offset `x` (pixels, from the pixel centre to the sample). Support is the
/// closed interval [-r, r] with r = FilterRadius(filter); 0 outside. Per type:
///  - gaussian: max(0, exp(-x^2 / (2 stddev^2)) - exp(-r^2 / (2 stddev^2))) (zero at r), exp
///    on SIMD lanes (core/filter_simd.h, within 1 ulp);
///  - mitchell: the Mitchell-Netravali cubic (B, C) on t = |2x / r| in [0, 2), divided by 6;
///  - tent:     max(0, 1 - |x| / r);
///  - box:      1 for |x| <= r.
float EvalFilter(const FilterDesc& filter, float x);

/// The box filter's weight (EvalFilter's box case, inline for the film's direct box sums).
inline float BoxFilterWeight(float x, float radius) { return std::fabs(x) <= radius ? 1.0f : 0.0f; }

/// A filter with its per-filter constants computed once, for evaluating many offsets (the film
/// evaluates one per pixel row and column of every splat; for the gaussian it reads the
/// constants and evaluates the same formula on lanes). (*this)(x) == EvalFilter(filter, x)
/// bitwise, since EvalFilter is implemented with it.
class FilterEvaluator {
 public:
  explicit FilterEvaluator(const FilterDesc& filter);
  float operator()(float x) const;
  /// The gaussian's constants: weight = max(0, exp(alpha x^2) - offset) for |x| <= radius.
  float GaussAlpha() const { return gaussAlpha_; }
  float GaussOffset() const { return gaussOffset_; }

 private:
  FilterDesc filter_;
  float gaussAlpha_ = 0;   // -1 / (2 stddev^2)
  float gaussOffset_ = 0;  // exp(alpha r^2): the unshifted gaussian at the radius
};

/// Radius of the filter's support in pixels (the film splats onto pixel centres within it).
float FilterRadius(const FilterDesc& filter);

/// Throws wf::Error unless the parameters make a usable filter (finite radius > 0, finite
/// stddev > 0 for the gaussian, finite B and C for Mitchell).
void ValidateFilter(const FilterDesc& filter);

}  // namespace wf
