#include "kernels/renderer.h"

#include <algorithm>
#include <chrono>

#include "core/film.h"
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
  in.work = {r.width, r.height, 0, 0, r.width, r.height, 0, uint32_t(r.spp)};

  const uint64_t total = in.work.SampleCount();
  const size_t capacity = size_t(std::max<uint64_t>(1, std::min<uint64_t>(settings.wavefrontSize, total)));
  WavefrontQueues queues;
  queues.Reserve(capacity);
  tracer.ReserveConstants(RoundUpToLanes(capacity));
  r.queueBytes = capacity * WavefrontQueues::BytesPerPath();

  Film film(r.width, r.height, scene.camera.filter);
  TraceCounters counters;
  const auto t1 = std::chrono::steady_clock::now();
  for (uint64_t first = 0; first < total; first += capacity) {
    const size_t count = size_t(std::min<uint64_t>(capacity, total - first));
    RunWavefront(plan, in, first, count, &queues, &film, &counters);
    if (settings.progress) settings.progress(first + count, total);
  }
  r.renderSeconds = SecondsSince(t1);
  r.image = film.Develop();
  r.samples = total;
  r.closestRays = counters.closestRays;
  r.shadowRays = counters.shadowRays;
  r.rejectedSamples = film.RejectedSamples();
  r.plan = DescribePlan(plan);
  return r;
}

}  // namespace wf
