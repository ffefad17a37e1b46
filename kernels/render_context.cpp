#include "kernels/render_context.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "core/filter.h"

namespace wf {

RenderContext::RenderContext(const SceneDesc& scene, const RenderSettings& settings)
    : features(ComputeSceneFeatures(scene)), plan(MakePlan(scene.integrator, features)) {
  // Everything that can fail on bad input fails before any work.
  const CameraModel camera = MakeCameraModel(scene.camera, settings.width, settings.height);
  const int width = camera.width, height = camera.height;
  spp = settings.spp > 0 ? settings.spp : scene.sampler.sampleCount;
  crop = {0, 0, width, height};
  if (settings.cropX1 > 0 || settings.cropY1 > 0)
    crop = {settings.cropX0, settings.cropY0, settings.cropX1, settings.cropY1};
  if (crop.x0 < 0 || crop.y0 < 0 || crop.x1 > width || crop.y1 > height || crop.x0 >= crop.x1 || crop.y0 >= crop.y1)
    throw Error(fmt::format("crop {} {} {} {} is not a non-empty window of the {}x{} image", crop.x0, crop.y0, crop.x1,
                            crop.y1, width, height));
  sampleBegin = settings.sampleBegin;
  sampleEnd = settings.sampleEnd > 0 ? settings.sampleEnd : uint32_t(spp);
  if (sampleBegin >= sampleEnd) throw Error(fmt::format("sample range [{}, {}) is empty", sampleBegin, sampleEnd));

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
  inputs.seed = settings.seed;
  inputs.onSamples = &settings.onSamples;
  // The crop window, and the samples it needs: those of its pixels and of the pixels within the
  // filter radius around it, whose filter footprints reach into it. With them a crop's pixels
  // equal the same pixels of a whole render.
  const int margin = int(std::ceil(FilterRadius(scene.camera.filter)));
  inputs.work = {width,
                 height,
                 std::max(0, crop.x0 - margin),
                 std::max(0, crop.y0 - margin),
                 std::min(width, crop.x1 + margin),
                 std::min(height, crop.y1 + margin),
                 sampleBegin,
                 sampleEnd};
}

}  // namespace wf
