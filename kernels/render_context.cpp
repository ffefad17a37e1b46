#include "kernels/render_context.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "core/filter.h"
#include "kernels/sample_dims.h"

namespace wf {

RenderExtent ComputeRenderExtent(const SceneDesc& scene, const RenderSettings& settings) {
  const CameraModel camera = MakeCameraModel(scene.camera, settings.width, settings.height);
  RenderExtent e;
  e.width = camera.width;
  e.height = camera.height;
  e.spp = settings.spp > 0 ? settings.spp : scene.sampler.sampleCount;
  e.crop = {0, 0, e.width, e.height};
  if (settings.cropX1 > 0 || settings.cropY1 > 0)
    e.crop = {settings.cropX0, settings.cropY0, settings.cropX1, settings.cropY1};
  const CropWindow& c = e.crop;
  if (c.x0 < 0 || c.y0 < 0 || c.x1 > e.width || c.y1 > e.height || c.x0 >= c.x1 || c.y0 >= c.y1)
    throw Error(fmt::format("crop {} {} {} {} is not a non-empty window of the {}x{} image", c.x0, c.y0, c.x1, c.y1,
                            e.width, e.height));
  e.sampleBegin = settings.sampleBegin;
  e.sampleEnd = settings.sampleEnd > 0 ? settings.sampleEnd : uint32_t(e.spp);
  if (e.sampleBegin >= e.sampleEnd) throw Error(fmt::format("sample range [{}, {}) is empty", e.sampleBegin, e.sampleEnd));
  // The samples the crop needs: those of its pixels and of the pixels within the filter radius
  // around it, whose filter footprints reach into it. With them a crop's pixels equal the same
  // pixels of a whole render.
  const int margin = int(std::ceil(FilterRadius(scene.camera.filter)));
  e.sampled = {std::max(0, c.x0 - margin), std::max(0, c.y0 - margin), std::min(e.width, c.x1 + margin),
               std::min(e.height, c.y1 + margin)};
  return e;
}

RenderContext::RenderContext(const SceneDesc& scene, const RenderSettings& settings)
    : features(ComputeSceneFeatures(scene)), plan(MakePlan(scene.integrator, features)) {
  // Everything that can fail on bad input fails before any work.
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
