#pragma once
// The scheduler: streams one wavefront of samples through the stages of a Plan. It only
// sequences kernels; all maths lives in them.

#include <atomic>
#include <cstdint>
#include <functional>

#include "kernels/classify_hits.h"
#include "kernels/intersect.h"
#include "kernels/plan.h"
#include "kernels/queues.h"
#include "kernels/scene_tables.h"
#include "kernels/work_range.h"
#include "scene/camera.h"

namespace wf {

class Film;

/// What the stages read: scene tables, the ray tracer, camera, sample order and seed.
struct StageInputs {
  const SceneTables* tables = nullptr;
  const RayTracer* tracer = nullptr;
  const IntegratorDesc* integrator = nullptr;
  const SceneFeatures* features = nullptr;
  CameraModel camera;
  /// Optional: sees each wavefront's samples before they are splatted.
  const std::function<void(const SampleSlots&)>* onSamples = nullptr;
  WorkRange work;
  uint64_t seed = 0;
};

/// The queues of one wavefront, allocated once for the wavefront size. `rays` holds this
/// bounce's paths, `next` the survivors for the next bounce (swapped after each bounce).
struct WavefrontQueues {
  RayQueue rays, next;
  ShadowQueue shadows;
  BsdfQueues byBsdf;
  SampleSlots slots;
  void Reserve(size_t capacity);
  /// Bytes per in-flight path, all queues together.
  static constexpr size_t BytesPerPath() {
    return 2 * RayQueue::BytesPerEntry() + ShadowQueue::BytesPerEntry() + SampleSlots::BytesPerEntry() +
           kBsdfTypeCount * sizeof(uint32_t);
  }
};

/// Counts of work done, summed over wavefronts.
struct TraceCounters {
  std::atomic<uint64_t> closestRays{0}, shadowRays{0};
};

/// Runs samples [first, first + count) of inputs.work through `plan`, splatting into `film`.
void RunWavefront(const Plan& plan, const StageInputs& inputs, uint64_t first, size_t count,
                  WavefrontQueues* queues, Film* film, TraceCounters* counters);

}  // namespace wf
