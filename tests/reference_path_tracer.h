#pragma once
// A plain scalar path tracer, one path at a time, for checking the wavefront engine: the same
// integrators (PathMode), the same random numbers (dimension groups of kernels/sample_dims.h),
// the same geometry and BSDF maths (the one-lane versions), but none of the queues, plans,
// compaction or lane buffers. Slow; for small images in tests.

#include <cstdint>

#include "core/sampler.h"
#include "core/vec.h"
#include "kernels/intersect.h"
#include "kernels/path_mode.h"
#include "kernels/scene_tables.h"
#include "scene/camera.h"

namespace wf::test {

/// Radiance of sample `sample` of pixel (px, py) of the camera's image, drawn from `sampler`.
Color3 ReferenceSample(const SceneTables& tables, const RayTracer& tracer, const CameraModel& camera,
                       const PathMode& mode, const Sampler& sampler, int px, int py, uint32_t sample);

}  // namespace wf::test
