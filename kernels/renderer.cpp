#include "kernels/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "core/film.h"
#include "core/filter.h"
#include "kernels/plan.h"
#include "kernels/scheduler.h"
#include "scene/scene_features.h"

namespace wf {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::string DescribeScenePlan(const SceneDesc& scene) {
  const SceneFeatures f = ComputeSceneFeatures(scene);
  return "scene " + scene.file + "\n  " + f.ToString() + "\n" + DescribePlan(MakePlan(scene.integrator, f));
}

RenderResult RenderScene(const SceneDesc& scene, const RenderSettings& settings) {
  // Everything that can fail on bad input fails before any work.
  const SceneFeatures features = ComputeSceneFeatures(scene);
  const Plan plan = MakePlan(scene.integrator, features);

  const auto t0 = std::chrono::steady_clock::now();
  RenderResult r;
  const SceneTables tables = MakeSceneTables(scene);
  RayTracer tracer(scene, settings.accel);
  r.buildSeconds = SecondsSince(t0);

  StageInputs in;
  in.tables = &tables;
  in.tracer = &tracer;
  in.integrator = &scene.integrator;
  in.features = &features;
  in.camera = MakeCameraModel(scene.camera, settings.width, settings.height);
  in.seed = settings.seed;
  in.onSamples = &settings.onSamples;
  r.width = in.camera.width;
  r.height = in.camera.height;
  r.spp = settings.spp > 0 ? settings.spp : scene.sampler.sampleCount;
  // The crop window, and the samples it needs: those of its pixels and of the pixels within the
  // filter radius around it, whose filter footprints reach into it. With them a crop's pixels
  // equal the same pixels of a whole render.
  CropWindow crop{0, 0, r.width, r.height};
  if (settings.cropX1 > 0 || settings.cropY1 > 0) crop = {settings.cropX0, settings.cropY0, settings.cropX1, settings.cropY1};
  if (crop.x0 < 0 || crop.y0 < 0 || crop.x1 > r.width || crop.y1 > r.height || crop.x0 >= crop.x1 || crop.y0 >= crop.y1)
    throw Error(fmt::format("crop {} {} {} {} is not a non-empty window of the {}x{} image", crop.x0, crop.y0, crop.x1,
                            crop.y1, r.width, r.height));
  r.sampleBegin = settings.sampleBegin;
  r.sampleEnd = settings.sampleEnd > 0 ? settings.sampleEnd : uint32_t(r.spp);
  if (r.sampleBegin >= r.sampleEnd)
    throw Error(fmt::format("sample range [{}, {}) is empty", r.sampleBegin, r.sampleEnd));
  const int margin = int(std::ceil(FilterRadius(scene.camera.filter)));
  in.work = {r.width,
             r.height,
             std::max(0, crop.x0 - margin),
             std::max(0, crop.y0 - margin),
             std::min(r.width, crop.x1 + margin),
             std::min(r.height, crop.y1 + margin),
             r.sampleBegin,
             r.sampleEnd};
  r.cropX0 = crop.x0;
  r.cropY0 = crop.y0;

  const uint64_t total = in.work.SampleCount();
  const size_t capacity = size_t(std::max<uint64_t>(1, std::min<uint64_t>(settings.wavefrontSize, total)));
  const size_t streamSize = std::max<size_t>(1, std::min(settings.streamSize, capacity));
  StreamQueuePool pool(streamSize);
  SampleSlots slots;
  slots.Reserve(capacity);
  tracer.ReserveConstants(RoundUpToLanes(streamSize));

  Film film(r.width, r.height, crop, scene.camera.filter);
  TraceCounters counters;
  const auto t1 = std::chrono::steady_clock::now();
  uint64_t done = 0;
  for (uint64_t first = 0; first < total; first += capacity) {
    // At least one wavefront always runs, so a stopped render never leaves an empty image.
    if (first > 0 && settings.shouldStop && settings.shouldStop()) {
      r.stoppedEarly = true;
      break;
    }
    const size_t count = size_t(std::min<uint64_t>(capacity, total - first));
    RunWavefront(plan, in, first, count, &pool, &slots, &film, &counters);
    done = first + count;
    if (settings.progress) settings.progress(done, total);
  }
  r.renderSeconds = SecondsSince(t1);
  r.queueBytes = pool.Sets() * streamSize * WavefrontQueues::BytesPerPath() + capacity * SampleSlots::BytesPerEntry();
  r.image = film.Develop();
  const std::vector<double> w = film.WeightSum();
  r.weights.assign(w.begin(), w.end());
  r.samples = done;
  r.plannedSamples = total;
  r.closestRays = counters.closestRays;
  r.shadowRays = counters.shadowRays;
  r.rejectedSamples = film.RejectedSamples();
  r.plan = DescribePlan(plan);
  return r;
}

}  // namespace wf
