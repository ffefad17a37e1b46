#include "tools/bench_stages.h"

#include "scene/dialect.h"
#include "scene/scene_loader.h"
#include "tools/bench_queues.h"

namespace wf {

size_t StageSnapshot::Items() const {
  switch (step.stage) {
    case Stage::kCameraRays:
      return streamCount;
    case Stage::kBsdf:
      return queues.byBsdf.size[size_t(step.bsdf)];
    case Stage::kTraceShadowRays:
      return queues.shadows.size;
    case Stage::kSplat:
      return queues.slots.size;
    case Stage::kTraceClosest:
      return queues.rays.live;  // the ended paths in the queue are skipped
    default:
      return queues.rays.size;
  }
}

std::string StageLabel(const PlanStep& step) {
  if (step.stage == Stage::kBsdf) return std::string("bsdf-") + BsdfTypeName(step.bsdf);
  return StageName(step.stage);
}

std::unique_ptr<StageCapture> CaptureStages(const std::string& path, const std::string& integrator, int width,
                                            int height, int bounce, size_t streamSize) {
  auto c = std::make_unique<StageCapture>();
  c->scene = LoadBenchScene(path);
  if (!integrator.empty()) c->scene.integrator.type = integrator;
  RenderSettings settings;
  settings.spp = 1;
  settings.width = width;
  settings.height = height;
  c->context = std::make_unique<RenderContext>(c->scene, settings);
  RenderContext& ctx = *c->context;
  c->paths = ctx.SampleCount();
  const size_t n = size_t(c->paths);
  ctx.tracer->ReserveConstants(RoundUpToLanes(n));

  // The scheduler calls this before every stage; copies are taken once per stage of `bounce`
  // (and of the camera stage), and of every trace.
  std::function<void(const PlanStep&, int, WavefrontQueues&, SampleSlots&)> hook =
      [&](const PlanStep& step, int b, WavefrontQueues& w, SampleSlots& slots) {
    if (step.stage == Stage::kTraceClosest || step.stage == Stage::kTraceShadowRays) {
      RayBatch batch;
      batch.closest = step.stage == Stage::kTraceClosest;
      batch.coherence = b == 0 ? step.coherence : Coherence::kIncoherent;
      if (batch.closest) CopyQueue(w.rays, &batch.rays);
      else CopyQueue(w.shadows, &batch.shadows);
      c->batches.push_back(std::move(batch));
    }
    const bool camera = step.stage == Stage::kCameraRays;
    if (streamSize != 0 || (!camera && b != bounce)) return;
    for (const StageSnapshot& s : c->stages)
      if (s.bounce == b && s.step.stage == step.stage && s.step.bsdf == step.bsdf) return;
    StageSnapshot s;
    s.step = step;
    s.bounce = camera ? 0 : b;
    s.streamCount = n;
    s.queues.Reserve(n);
    w.CopyTo(&s.queues);
    CopyQueue(slots, &s.queues.slots);  // the one stream's results are the wavefront's
    c->stages.push_back(std::move(s));
  };
  ctx.inputs.beforeStage = &hook;
  StreamQueuePool pool(streamSize == 0 ? n : std::min(n, streamSize));
  c->samples.Reserve(n);
  c->samples.size = n;  // the snapshots copy the results so far (RunWavefront sets it too)
  Film film(ctx.inputs.camera.width, ctx.inputs.camera.height, ctx.crop, c->scene.camera.filter);
  TraceCounters counters;
  RunWavefront(ctx.plan, ctx.inputs, 0, n, &pool, &c->samples, &film, &counters);
  ctx.inputs.beforeStage = nullptr;
  // Splatting runs on the whole wavefront's samples.
  StageSnapshot splat;
  splat.step = {Stage::kSplat};
  splat.queues.Reserve(n);
  CopyQueue(c->samples, &splat.queues.slots);
  c->stages.push_back(std::move(splat));
  return c;
}

}  // namespace wf
