// Per-target bodies of GaussianWeights (Highway's skeleton pattern, as core/warp_simd.cpp).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/filter_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/contrib/math/math-inl.h>
#include <hwy/highway.h>

#include <algorithm>

#include "core/filter_gaussian-inl.h"
#include "core/filter_simd.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void GaussianWeightsImpl(float alpha, float offset, float radius, const float* x, size_t n, float* out) {
  const hn::ScalableTag<float> d;
  const size_t N = hn::Lanes(d);
  HWY_ALIGN float in[HWY_MAX_BYTES / sizeof(float)];
  HWY_ALIGN float res[HWY_MAX_BYTES / sizeof(float)];
  // The formula the film's fused splat evaluates too (core/filter_gaussian-inl.h).
  WithGaussianLanes(d, alpha, offset, radius, [&](const auto& weights) {
    size_t i = 0;
    for (; i + N <= n; i += N) hn::StoreU(weights(hn::LoadU(d, x + i)), d, out + i);
    if (i < n) {
      // The tail through a whole vector too, padded with zeros: same lanes, same result.
      const size_t m = n - i;
      std::fill(in, in + N, 0.0f);
      std::copy(x + i, x + n, in);
      hn::Store(weights(hn::Load(d, in)), d, res);
      std::copy(res, res + m, out + i);
    }
  });
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(GaussianWeightsImpl);
void GaussianWeights(float alpha, float offset, float radius, const float* x, size_t n, float* out) {
  HWY_DYNAMIC_DISPATCH(GaussianWeightsImpl)(alpha, offset, radius, x, n, out);
}
}  // namespace wf
#endif  // HWY_ONCE
