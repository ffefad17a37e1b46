#pragma once
// Stage: camera-ray generation. Fills a RayQueue with the primary rays of a range of the
// render's canonical sample order and records each sample's pixel and film position.

#include <cstdint>

#include "core/sampler.h"
#include "kernels/queues.h"
#include "kernels/work_range.h"
#include "scene/camera.h"

namespace wf {

/// Generates the rays of samples [first, first + count) of `work` into q[0, count) (q->size
/// set) and their results' slots [slotBase, slotBase + count) (slots->size is the caller's:
/// streams of one wavefront fill its slots side by side): path state starts at depth 0,
/// throughput 1, eta 1, previous pdf 0.
void GenerateCameraRays(const CameraModel& cam, const WorkRange& work, const Sampler& sampler, uint64_t first,
                        size_t count, RayQueue* q, SampleSlots* slots, size_t slotBase = 0);

/// One camera ray, through the same code as the kernel (one SIMD lane): for tests and the
/// scalar reference path tracer.
struct CameraRay {
  Vec3 origin, direction;
  float tnear = 0, tfar = 0;
};
CameraRay GenerateCameraRay(const CameraModel& cam, Vec2 film, Vec2 lens);

}  // namespace wf
