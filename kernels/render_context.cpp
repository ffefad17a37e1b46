#include "kernels/render_context.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "core/filter.h"
#include "kernels/render_memory.h"
#include "kernels/sample_dims.h"

namespace wf {

RenderContext::RenderContext(const SceneDesc& scene, const RenderSettings& settings)
    : features(ComputeSceneFeatures(scene)), plan(MakePlan(scene.integrator, features)) {
  // Everything that can fail on bad input fails before any work.
  CheckRenderFits(scene, settings);
  const CameraModel camera = MakeCameraModel(scene.camera, settings.width, settings.height);
  const RenderExtent extent = ComputeRenderExtent(scene, settings);
  spp = extent.spp;
  crop = extent.crop;
  sampleBegin = extent.sampleBegin;
  sampleEnd = extent.sampleEnd;

  const auto t0 = std::chrono::steady_clock::now();
  tables = MakeSceneTables(scene);
  if (!(settings.fixedRayOffset >= 0) || !std::isfinite(settings.fixedRayOffset))
    throw Error(fmt::format("fixed ray offset must be a finite number >= 0 (got {})", settings.fixedRayOffset));
  tables.fixedRayOffset = settings.fixedRayOffset;
  tracer = std::make_unique<RayTracer>(scene, settings.accel);
  buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  inputs.tables = &tables;
  inputs.tracer = tracer.get();
  inputs.integrator = &scene.integrator;
  inputs.features = &features;
  inputs.camera = camera;
  inputs.sampler = PathSampler(settings.sampler.value_or(scene.sampler.type), settings.seed);
  inputs.onSamples = &settings.onSamples;
  const CropWindow& w = extent.sampled;
  inputs.work = {extent.width, extent.height, w.x0, w.y0, w.x1, w.y1, sampleBegin, sampleEnd};
}

}  // namespace wf
