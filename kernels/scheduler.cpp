#include "kernels/scheduler.h"

#include "core/film.h"
#include "kernels/ambient_occlusion.h"
#include "kernels/camera_rays.h"
#include "kernels/resolve_hits.h"
#include "kernels/shade_normals.h"
#include "kernels/simple_light.h"
#include "kernels/trace_rays.h"

namespace wf {

void WavefrontQueues::Reserve(size_t capacity) {
  rays.Reserve(capacity);
  shadows.Reserve(capacity);
  slots.Reserve(capacity);
}

namespace {

void RunStage(const PlanStep& step, const StageInputs& in, uint64_t first, size_t count,
              WavefrontQueues& w, Film& film, TraceCounters& counters) {
  switch (step.stage) {
    case Stage::kCameraRays:
      GenerateCameraRays(in.camera, in.work, in.seed, first, count, &w.rays, &w.slots);
      break;
    case Stage::kTraceClosest:
      TraceClosestHits(*in.tracer, step.coherence, &w.rays);
      counters.closestRays += w.rays.size;
      break;
    case Stage::kResolveHits:
      ResolveHits(*in.tables, &w.rays);
      break;
    case Stage::kShadeNormals:
      ShadeNormals(w.rays, &w.slots);
      break;
    case Stage::kSampleAmbientOcclusion:
      SampleAmbientOcclusion(w.rays, w.slots, in.seed, &w.shadows);
      break;
    case Stage::kSampleSimpleLight:
      SampleSimplePointLight(w.rays, in.integrator->position, in.integrator->energy, &w.shadows);
      break;
    case Stage::kTraceShadowRays:
      TraceShadowRays(*in.tracer, step.coherence, &w.shadows, &w.slots);
      counters.shadowRays += w.shadows.size;
      break;
    case Stage::kSplat:
      film.SplatBatch(w.slots.filmX.data(), w.slots.filmY.data(), w.slots.radianceR.data(),
                      w.slots.radianceG.data(), w.slots.radianceB.data(), w.slots.size);
      break;
  }
}

}  // namespace

void RunWavefront(const Plan& plan, const StageInputs& in, uint64_t first, size_t count,
                  WavefrontQueues* w, Film* film, TraceCounters* counters) {
  for (const PlanStep& s : plan.camera) RunStage(s, in, first, count, *w, *film, *counters);
  // The bounce stages of these integrators end every path; later integrators refill
  // w->rays with the survivors and loop until it is empty.
  for (int bounce = 0; bounce < plan.maxBounces && w->rays.size > 0; ++bounce) {
    for (const PlanStep& s : plan.bounce) RunStage(s, in, first, count, *w, *film, *counters);
    w->rays.size = 0;
  }
  for (const PlanStep& s : plan.finish) RunStage(s, in, first, count, *w, *film, *counters);
}

}  // namespace wf
