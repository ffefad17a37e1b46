#include "kernels/scheduler.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstring>
#include <utility>

#include "core/film.h"
#include "core/parallel.h"
#include "kernels/ambient_occlusion.h"
#include "kernels/average_visibility.h"
#include "kernels/bsdf_kernels.h"
#include "kernels/camera_rays.h"
#include "kernels/compact_hits.h"
#include "kernels/continue_paths.h"
#include "kernels/emitter_hits.h"
#include "kernels/point_lights.h"
#include "kernels/sample_lights.h"
#include "kernels/resolve_hits.h"
#include "kernels/shade_normals.h"
#include "kernels/simple_light.h"
#include "kernels/sphere_lanes.h"
#include "kernels/texture_lookup.h"
#include "kernels/trace_rays.h"

namespace wf {

void WavefrontQueues::Reserve(size_t capacity, bool withSlots) {
  rays.Reserve(capacity);
  byBsdf.Reserve(capacity);
  shadows.Reserve(capacity);
  if (withSlots) slots.Reserve(capacity);
}

void RunStage(const PlanStep& step, const Plan& plan, int bounce, const StageInputs& in, uint64_t first,
              size_t count, WavefrontQueues& w, SampleSlots& slots, size_t slotBase, TraceCounters& counters) {
  if (in.beforeStage) (*in.beforeStage)(step, bounce, w, slots);
  const StageTimes::Scope timed(in.times, step);
  const Coherence coherence = bounce == 0 ? step.coherence : Coherence::kIncoherent;
  switch (step.stage) {
    case Stage::kCameraRays:
      GenerateCameraRays(in.camera, in.work, in.sampler, first, count, &w.rays, &slots, slotBase);
      break;
    case Stage::kTraceClosest:
      TraceClosestHits(*in.tracer, coherence, &w.rays);
      counters.closestRays += w.rays.live;  // not the ended paths, which Embree skips
      break;
    case Stage::kCompactHits:
      CompactHits(&w.rays, ReadColumns(plan.mode));
      break;
    case Stage::kResolveHits:
      ResolveHits(*in.tables, &w.rays);
      break;
    case Stage::kResolveSphereHits:
      ResolveSphereHits(in.tables->spheres, &w.rays);
      break;
    case Stage::kTextureLookup:
      LookupTextures(in.tables->textures, &w.rays);
      break;
    case Stage::kShadeNormals:
      ShadeNormals(w.rays, &slots);
      break;
    case Stage::kSampleAmbientOcclusion:
      SampleAmbientOcclusion(w.rays, in.sampler, &w.shadows);
      break;
    case Stage::kSampleSimpleLight:
      SampleSimplePointLight(w.rays, in.integrator->position, in.integrator->energy, &w.shadows);
      break;
    case Stage::kSampleAverageVisibility:
      SampleAverageVisibility(w.rays, in.integrator->length, in.sampler, &w.shadows, &slots);
      break;
    case Stage::kSamplePointLight:
      SamplePointLight(*in.tables, w.rays, step.light, &w.shadows, plan.mode.textures);
      break;
    case Stage::kTraceShadowRays:
      counters.shadowRays += TraceShadowRays(*in.tracer, coherence, &w.shadows, &slots);
      break;
    case Stage::kEmitterHits:
      AddEmitterHits(*in.tables, w.rays, plan.mode.emission, &slots);
      break;
    case Stage::kClassifyHits:
      ClassifyHits(*in.tables, w.rays, in.features->hasBsdf, plan.mode, &w.byBsdf);
      break;
    case Stage::kSampleLights:
      SampleLights(*in.tables, w.rays, plan.mode, in.sampler, &w.shadows);
      break;
    case Stage::kBsdf: {
      const size_t t = size_t(step.bsdf);
      RunBsdfKernel(step.bsdf, *in.tables, plan.mode, in.sampler, w.byBsdf.entries[t].data(), w.byBsdf.size[t], &w.rays,
                    step.finishesLightSamples ? &w.shadows : nullptr);
      break;
    }
    case Stage::kContinuePaths:
      ContinuePaths(&w.rays, plan.mode, in.sampler);
      break;
    case Stage::kSplat:  // RunWavefront splats the whole wavefront in canonical order
      break;
  }
}

void WavefrontQueues::CopyTo(WavefrontQueues* dst) const {
  CopyQueue(rays, &dst->rays);
  CopyQueue(shadows, &dst->shadows);
  CopyQueue(slots, &dst->slots);
  dst->byBsdf.Reserve(rays.Capacity());
  for (size_t t = 0; t < byBsdf.entries.size(); ++t) {
    dst->byBsdf.size[t] = byBsdf.size[t];
    if (byBsdf.size[t] > 0)
      std::memcpy(dst->byBsdf.entries[t].data(), byBsdf.entries[t].data(), byBsdf.size[t] * sizeof(uint32_t));
  }
}

namespace {

// Camera rays, bounces and the finishing stages for one stream of samples, on this thread; its
// results go to slots [slotBase, slotBase + count).
void RunStream(const Plan& plan, const StageInputs& in, uint64_t first, size_t count, WavefrontQueues& w,
               SampleSlots& slots, size_t slotBase, TraceCounters& counters) {
  for (const PlanStep& s : plan.camera) RunStage(s, plan, 0, in, first, count, w, slots, slotBase, counters);
  // Each bounce's last stage (continue-paths) compacts the survivors for the next bounce;
  // plans without it end every path after one bounce.
  const bool continues = std::any_of(plan.bounce.begin(), plan.bounce.end(),
                                     [](const PlanStep& s) { return s.stage == Stage::kContinuePaths; });
  for (int bounce = 0; bounce < plan.maxBounces && w.rays.size > 0; ++bounce) {
    for (const PlanStep& s : plan.bounce) RunStage(s, plan, bounce, in, first, count, w, slots, slotBase, counters);
    if (!continues) w.rays.size = 0;
  }
  for (const PlanStep& s : plan.finish)
    if (s.stage != Stage::kSplat) RunStage(s, plan, 0, in, first, count, w, slots, slotBase, counters);
}

}  // namespace

WavefrontQueues* StreamQueuePool::Acquire() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (free_.empty()) {
    all_.push_back(std::make_unique<WavefrontQueues>());
    all_.back()->Reserve(capacity_, false);
    return all_.back().get();
  }
  WavefrontQueues* q = free_.back();
  free_.pop_back();
  return q;
}

void StreamQueuePool::Release(WavefrontQueues* q) {
  std::lock_guard<std::mutex> lock(mutex_);
  free_.push_back(q);
}

size_t StreamQueuePool::Sets() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return all_.size();
}

void RunWavefront(const Plan& plan, const StageInputs& in, uint64_t first, size_t count, StreamQueuePool* pool,
                  SampleSlots* slots, Film* film, TraceCounters* counters) {
  const size_t streamSize = pool->Capacity();
  const size_t streams = (count + streamSize - 1) / streamSize;
  // Streams are independent (every random number is keyed by pixel and sample), so which
  // thread runs which does not change any value. Each writes its own range of the slots.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, streams, 1), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t k = r.begin(); k != r.end(); ++k) {
      const size_t offset = k * streamSize, n = std::min(streamSize, count - offset);
      WavefrontQueues* w = pool->Acquire();
      {
        SerialRegion serial;
        RunStream(plan, in, first + offset, n, *w, *slots, offset, *counters);
      }
      pool->Release(w);
    }
  }, tbb::simple_partitioner());
  slots->size = count;
  // Splatting follows the canonical order of the whole wavefront.
  for (const PlanStep& s : plan.finish)
    if (s.stage == Stage::kSplat) {
      if (in.onSamples && *in.onSamples) (*in.onSamples)(*slots);
      const StageTimes::Scope timed(in.times, s);
      film->SplatGrid(CropWindow{in.work.x0, in.work.y0, in.work.x1, in.work.y1}, first, slots->filmX.data(),
                      slots->filmY.data(), slots->radianceR.data(), slots->radianceG.data(), slots->radianceB.data(),
                      slots->size);
    }
}

}  // namespace wf
