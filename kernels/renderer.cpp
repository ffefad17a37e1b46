#include "kernels/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "core/film.h"
#include "core/filter.h"
#include "kernels/render_context.h"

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
  RenderContext ctx(scene, settings);
  StageTimes times;
  if (settings.stageTimes) ctx.inputs.times = &times;
  const Plan& plan = ctx.plan;
  const StageInputs& in = ctx.inputs;
  RenderResult r;
  r.buildSeconds = ctx.buildSeconds;
  r.width = in.camera.width;
  r.height = in.camera.height;
  r.spp = ctx.spp;
  r.sampler = ctx.inputs.sampler.type;
  r.sampleBegin = ctx.sampleBegin;
  r.sampleEnd = ctx.sampleEnd;
  r.cropX0 = ctx.crop.x0;
  r.cropY0 = ctx.crop.y0;
  const CropWindow crop = ctx.crop;
  RayTracer& tracer = *ctx.tracer;

  const uint64_t total = in.work.SampleCount();
  if (settings.firstSample >= total)
    throw Error(fmt::format("resuming at sample {} of a render of {} samples leaves nothing to render",
                            settings.firstSample, total));
  const uint64_t start = settings.firstSample;
  const size_t capacity = size_t(std::max<uint64_t>(1, std::min<uint64_t>(settings.wavefrontSize, total - start)));
  const size_t streamSize = std::max<size_t>(1, std::min(settings.streamSize, capacity));
  StreamQueuePool pool(streamSize);
  SampleSlots slots;
  slots.Reserve(capacity);
  tracer.ReserveConstants(RoundUpToLanes(streamSize));

  Film film(r.width, r.height, crop, scene.camera.filter, settings.filmPrecision);
  TraceCounters counters;
  const auto t1 = std::chrono::steady_clock::now();
  uint64_t done = start;
  for (uint64_t first = start; first < total; first += capacity) {
    // At least one wavefront always runs, so a stopped render never leaves an empty image.
    if (first > start && settings.shouldStop && settings.shouldStop()) {
      r.stoppedEarly = true;
      break;
    }
    const size_t count = size_t(std::min<uint64_t>(capacity, total - first));
    RunWavefront(plan, in, first, count, &pool, &slots, &film, &counters);
    done = first + count;
    if (settings.afterWavefront) settings.afterWavefront(film, done - start);
    if (settings.progress) settings.progress(done - start, total - start);
  }
  r.renderSeconds = SecondsSince(t1);
  r.queueBytes = pool.Sets() * streamSize * WavefrontQueues::BytesPerPath() + capacity * SampleSlots::BytesPerEntry();
  if (plan.mode.textures) r.queueBytes += pool.Sets() * streamSize * 3 * sizeof(float);  // RayQueue::colourR..B
  r.image = film.Develop();
  r.weights = film.WeightSum();
  r.samples = done - start;
  r.plannedSamples = total - start;
  r.firstSample = start;
  r.closestRays = counters.closestRays;
  r.shadowRays = counters.shadowRays;
  r.rejectedSamples = film.RejectedSamples();
  r.plan = DescribePlan(plan);
  if (settings.stageTimes) r.stageSeconds = times.Seconds(plan);
  return r;
}

}  // namespace wf
