#pragma once
// The gaussian filter's weights on SIMD lanes (Highway dynamic dispatch): the film evaluates a
// sample's row and column of weights in one call, and FilterEvaluator evaluates single offsets
// through the same call, so the two agree bit for bit.

#include <cstddef>

namespace wf {

/// out[i] = |x[i]| <= radius ? max(0, exp(alpha x[i]^2) - offset) : 0 for i in [0, n), with
/// Highway's exp (within 1 ulp of the exact value). Inputs are processed in whole vectors from
/// a padded copy, so a value never depends on n or on its position.
void GaussianWeights(float alpha, float offset, float radius, const float* x, size_t n, float* out);

}  // namespace wf
