#pragma once
// The scheduler: streams one wavefront of samples through the stages of a Plan. It only
// sequences kernels; all maths lives in them.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "core/sampler.h"
#include "kernels/classify_hits.h"
#include "kernels/intersect.h"
#include "kernels/plan.h"
#include "kernels/queues.h"
#include "kernels/scene_tables.h"
#include "kernels/stage_times.h"
#include "kernels/work_range.h"
#include "scene/camera.h"

namespace wf {

class Film;
struct WavefrontQueues;

/// What the stages read: scene tables, the ray tracer, camera, sample order and sampler.
struct StageInputs {
  const SceneTables* tables = nullptr;
  const RayTracer* tracer = nullptr;
  const IntegratorDesc* integrator = nullptr;
  const SceneFeatures* features = nullptr;
  CameraModel camera;
  /// Optional: sees each wavefront's samples before they are splatted.
  const std::function<void(const SampleSlots&)>* onSamples = nullptr;
  /// Optional: called on the stream's thread before every stage with the queues and results
  /// it will read (the bench captures realistic queues here).
  const std::function<void(const PlanStep& step, int bounce, WavefrontQueues& queues, SampleSlots& slots)>*
      beforeStage = nullptr;
  /// Optional: every stage call's wall time is added here (render --stage-times).
  StageTimes* times = nullptr;
  WorkRange work;
  Sampler sampler;  ///< the path sampler: type, seed and sequence depth
};

/// The queues of one stream: the paths one thread carries through all their bounces while
/// the queues stay in its cache. `rays` holds this bounce's paths (compacted in place after
/// each bounce). The per-sample results go straight to the wavefront's slots (RunStage's
/// `slots`); `slots` here is storage for a stream run on its own (bench snapshots, tests).
struct WavefrontQueues {
  RayQueue rays;
  ShadowQueue shadows;
  BsdfQueues byBsdf;
  SampleSlots slots;
  /// Reserves the queues, and the slots when withSlots (the scheduler's streams have none).
  void Reserve(size_t capacity, bool withSlots = true);
  /// Copies every queue's live entries (a snapshot for the bench).
  void CopyTo(WavefrontQueues* dst) const;
  /// Bytes per in-flight path of a stream, all queues together (the wavefront's results are
  /// SampleSlots::BytesPerEntry() per sample on top).
  static constexpr size_t BytesPerPath() {
    return RayQueue::BytesPerEntry() + ShadowQueue::BytesPerEntry() + kBsdfTypeCount * sizeof(uint32_t);
  }
};

/// Stream queues for the threads of a render, made on first use and reused: at most one set
/// per thread that ever ran a stream at once.
class StreamQueuePool {
 public:
  explicit StreamQueuePool(size_t streamCapacity) : capacity_(streamCapacity) {}
  WavefrontQueues* Acquire();
  void Release(WavefrontQueues* q);
  size_t Capacity() const { return capacity_; }
  /// Sets made so far (the memory is Sets() * Capacity() * BytesPerPath()).
  size_t Sets() const;

 private:
  size_t capacity_;
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<WavefrontQueues>> all_;
  std::vector<WavefrontQueues*> free_;
};

/// Counts of work done, summed over wavefronts.
struct TraceCounters {
  std::atomic<uint64_t> closestRays{0}, shadowRays{0};
};

/// Runs one stage of `plan` on a stream's queues, as the scheduler does (bounce 0 is the
/// camera rays' bounce; samples [first, first + count) are the stream's, their results slots
/// [slotBase, slotBase + count) of `slots`). Splatting is done by RunWavefront for the whole
/// wavefront, so kSplat does nothing here.
void RunStage(const PlanStep& step, const Plan& plan, int bounce, const StageInputs& inputs, uint64_t first,
              size_t count, WavefrontQueues& queues, SampleSlots& slots, size_t slotBase, TraceCounters& counters);

/// Runs samples [first, first + count) of inputs.work through `plan`: streams of at most
/// pool->Capacity() paths, in parallel, each on one thread through all its bounces; then the
/// wavefront's samples (gathered into `slots`, in canonical order) are splatted into `film`.
void RunWavefront(const Plan& plan, const StageInputs& inputs, uint64_t first, size_t count,
                  StreamQueuePool* pool, SampleSlots* slots, Film* film, TraceCounters* counters);

}  // namespace wf
