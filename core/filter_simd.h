#pragma once
// The gaussian filter's weights on SIMD lanes (Highway dynamic dispatch), for FilterEvaluator:
// the formula is core/filter_gaussian-inl.h's, which the film's fused splat evaluates too, so a
// single weight and the film's agree bit for bit.

#include <cstddef>

namespace wf {

/// out[i] = |x[i]| <= radius ? max(0, exp(alpha x[i]^2) - offset) : 0 for i in [0, n), with
/// Highway's exp (within 1 ulp of the exact value). Inputs are processed in whole vectors from
/// a padded copy, so a value never depends on n or on its position.
void GaussianWeights(float alpha, float offset, float radius, const float* x, size_t n, float* out);

}  // namespace wf
