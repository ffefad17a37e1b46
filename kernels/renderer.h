#pragma once
// Rendering a scene: builds the ray tracer, tables and plan once, then runs wavefronts over the
// render's samples in canonical order and develops the film.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/image.h"
#include "kernels/render_settings.h"
#include "scene/scene_desc.h"

namespace wf {

/// The developed image (the crop window's pixels) and what it cost.
struct RenderResult {
  Image image;
  std::vector<float> weights;  ///< per pixel of `image`: the sum of filter weights (for merging)
  int cropX0 = 0, cropY0 = 0;  ///< where `image` sits in the full width x height image
  uint32_t sampleBegin = 0, sampleEnd = 0;
  int width = 0, height = 0, spp = 0;
  SamplerType sampler = SamplerType::kIndependent;  ///< the path sampler that ran
  uint64_t samples = 0, closestRays = 0, shadowRays = 0, rejectedSamples = 0;  ///< of this run
  uint64_t plannedSamples = 0;  ///< samples asked for; more than `samples` when stopped early
  uint64_t firstSample = 0;     ///< RenderSettings::firstSample: samples left to an earlier run
  bool stoppedEarly = false;
  double buildSeconds = 0, renderSeconds = 0;
  size_t queueBytes = 0;  ///< memory of the stream queues in flight and the wavefront's results
  std::string plan;       ///< DescribePlan of the stages that ran
  /// With RenderSettings::stageTimes: each plan step's wall time summed over the threads, in
  /// plan order (StageTimes::Seconds).
  std::vector<std::pair<std::string, double>> stageSeconds;
};

/// Renders `scene` (throws wf::Error for an integrator or feature not supported).
RenderResult RenderScene(const SceneDesc& scene, const RenderSettings& settings);

/// The stage plan `RenderScene` would run, as text (for `render --plan`).
std::string DescribeScenePlan(const SceneDesc& scene);

}  // namespace wf
