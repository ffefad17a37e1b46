#include "kernels/scheduler.h"

#include <utility>

#include "core/film.h"
#include "kernels/ambient_occlusion.h"
#include "kernels/bsdf_kernels.h"
#include "kernels/camera_rays.h"
#include "kernels/continue_paths.h"
#include "kernels/emitter_hits.h"
#include "kernels/sample_lights.h"
#include "kernels/resolve_hits.h"
#include "kernels/shade_normals.h"
#include "kernels/simple_light.h"
#include "kernels/trace_rays.h"

namespace wf {

void WavefrontQueues::Reserve(size_t capacity) {
  rays.Reserve(capacity);
  next.Reserve(capacity);
  byBsdf.Reserve(capacity);
  shadows.Reserve(capacity);
  slots.Reserve(capacity);
}

namespace {

void RunStage(const PlanStep& step, const Plan& plan, int bounce, const StageInputs& in, uint64_t first,
              size_t count, WavefrontQueues& w, Film& film, TraceCounters& counters) {
  const Coherence coherence = bounce == 0 ? step.coherence : Coherence::kIncoherent;
  switch (step.stage) {
    case Stage::kCameraRays:
      GenerateCameraRays(in.camera, in.work, in.seed, first, count, &w.rays, &w.slots);
      break;
    case Stage::kTraceClosest:
      TraceClosestHits(*in.tracer, coherence, &w.rays);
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
      counters.shadowRays += TraceShadowRays(*in.tracer, coherence, &w.shadows, &w.slots);
      break;
    case Stage::kEmitterHits:
      AddEmitterHits(*in.tables, w.rays, plan.mode.emission, &w.slots);
      break;
    case Stage::kClassifyHits:
      ClassifyHits(*in.tables, w.rays, in.features->hasBsdf, plan.mode, &w.byBsdf);
      break;
    case Stage::kSampleLights:
      SampleLights(*in.tables, w.rays, w.slots, plan.mode, in.seed, &w.shadows);
      break;
    case Stage::kBsdf: {
      const size_t t = size_t(step.bsdf);
      RunBsdfKernel(step.bsdf, *in.tables, plan.mode, in.seed, w.byBsdf.entries[t].data(), w.byBsdf.size[t],
                    w.slots, &w.rays, plan.mode.nextEvent && in.features->HasEmitters() ? &w.shadows : nullptr);
      break;
    }
    case Stage::kContinuePaths:
      ContinuePaths(&w.rays, w.slots, plan.mode, in.seed, &w.next);
      break;
    case Stage::kSplat:
      if (in.onSamples && *in.onSamples) (*in.onSamples)(w.slots);
      film.SplatBatch(w.slots.filmX.data(), w.slots.filmY.data(), w.slots.radianceR.data(),
                      w.slots.radianceG.data(), w.slots.radianceB.data(), w.slots.size);
      break;
  }
}

}  // namespace

void RunWavefront(const Plan& plan, const StageInputs& in, uint64_t first, size_t count,
                  WavefrontQueues* w, Film* film, TraceCounters* counters) {
  for (const PlanStep& s : plan.camera) RunStage(s, plan, 0, in, first, count, *w, *film, *counters);
  // Each bounce's last stage (continue-paths) moves the survivors to w->next; plans without it
  // end every path after one bounce.
  for (int bounce = 0; bounce < plan.maxBounces && w->rays.size > 0; ++bounce) {
    w->next.size = 0;
    for (const PlanStep& s : plan.bounce) RunStage(s, plan, bounce, in, first, count, *w, *film, *counters);
    std::swap(w->rays, w->next);
  }
  for (const PlanStep& s : plan.finish) RunStage(s, plan, 0, in, first, count, *w, *film, *counters);
}

}  // namespace wf
