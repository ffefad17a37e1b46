#include "core/filter.h"

#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "core/filter_simd.h"

namespace wf {

FilterEvaluator::FilterEvaluator(const FilterDesc& filter) : filter_(filter) {
  if (filter.type == FilterType::kGaussian) {
    gaussAlpha_ = -1.0f / (2.0f * filter.stddev * filter.stddev);
    gaussOffset_ = std::exp(gaussAlpha_ * filter.radius * filter.radius);
  }
}

float FilterEvaluator::operator()(float x) const {
  const float r = filter_.radius;
  const float ax = std::fabs(x);
  if (!(ax <= r)) return 0.0f;  // also rejects NaN offsets
  switch (filter_.type) {
    case FilterType::kGaussian: {
      // Shifted down by the value at the radius so the weight falls continuously to 0 there;
      // through the film's SIMD path, so single values equal the film's weights.
      float w;
      GaussianWeights(gaussAlpha_, gaussOffset_, r, &x, 1, &w);
      return w;
    }
    case FilterType::kMitchell: {
      // Nori maps the radius onto the cubic's native support [0, 2].
      const float t = std::fabs(2.0f * x / r);
      const float t2 = t * t, t3 = t2 * t;
      const float B = filter_.B, C = filter_.C;
      if (t < 1.0f)
        return (1.0f / 6.0f) * ((12 - 9 * B - 6 * C) * t3 + (-18 + 12 * B + 6 * C) * t2 + (6 - 2 * B));
      if (t < 2.0f)
        return (1.0f / 6.0f) *
               ((-B - 6 * C) * t3 + (6 * B + 30 * C) * t2 + (-12 * B - 48 * C) * t + (8 * B + 24 * C));
      return 0.0f;
    }
    case FilterType::kTent:
      return std::fmax(0.0f, 1.0f - ax / r);
    case FilterType::kBox:
      return BoxFilterWeight(x, r);
  }
  return 0.0f;
}

float EvalFilter(const FilterDesc& filter, float x) { return FilterEvaluator(filter)(x); }

float FilterRadius(const FilterDesc& filter) { return filter.radius; }

void ValidateFilter(const FilterDesc& filter) {
  if (!std::isfinite(filter.radius) || !(filter.radius > 0))
    throw Error(fmt::format("filter radius must be a finite positive number (got {})", filter.radius));
  if (filter.type == FilterType::kGaussian && (!std::isfinite(filter.stddev) || !(filter.stddev > 0)))
    throw Error(fmt::format("gaussian filter stddev must be a finite positive number (got {})", filter.stddev));
  if (filter.type == FilterType::kMitchell && (!std::isfinite(filter.B) || !std::isfinite(filter.C)))
    throw Error(fmt::format("mitchell filter B and C must be finite (got B={}, C={})", filter.B, filter.C));
}

}  // namespace wf
