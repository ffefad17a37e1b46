#pragma once
// Estimators over whole scenes for statistical tests: run the wavefront engine and collect the
// raw per-sample radiance (before any reconstruction filter), as Nori's scene t-tests do
// (camera weight times Li over uniform film positions; Nori's camera weight is 1).

#include <cstdint>

#include "tools/analysis/t_test.h"
#include "scene/scene_desc.h"

namespace wf {

/// Luminance statistics of at least `samples` camera samples of `scene` (rounded up to whole
/// samples per pixel), rendered with `seed` and the scene's sampler.
RunningStats SceneLuminanceStats(const SceneDesc& scene, uint64_t samples, uint64_t seed);

/// Statistics of independent values whose mean estimates the scene's mean luminance from at
/// least `samples` camera samples under `sampler`, for a t-test: independent: every sample
/// (SceneLuminanceStats); sobol: the means of kSobolReplicates (core/sampler.h) renders of samples / replicates
/// each, with seeds seed * kSobolReplicates + r (independent randomisations of the sequence).
RunningStats SceneLuminanceEstimates(const SceneDesc& scene, uint64_t samples, uint64_t seed, SamplerType sampler);

}  // namespace wf
