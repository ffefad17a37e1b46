#pragma once
// Stage: one BSDF kernel per BSDF type, run over the entries of that type only.
//
// Per entry (a path at a surface): with next-event estimation, finish the light sample that
// SampleLights left in the shadow queue: contribution = throughput * f * |cos| * Le/pdf * w,
// w the balance heuristic against the BSDF's pdf (or 1); then sample the BSDF for the
// continuation: new direction, origin offset, throughput * weight, and where the plan reads
// them (PathColumns) the sampled pdf and delta flag (for the next emitter hit's weight) and
// eta. A path that ends (absorbed, invalid sample, or the integrator does not continue here)
// gets tfar = -1, by which continue-paths ends it (compact-hits then drops it).
//
// Maths: core/bsdf_*-inl.h on full SIMD vectors (Highway dynamic dispatch), one pass per
// vector of entries: the BSDF parameters, the directions and the write-back all on lanes;
// the random numbers in one batched call of the sampler per chunk.

#include <cstdint>

#include "core/sampler.h"
#include "kernels/path_mode.h"
#include "kernels/queues.h"
#include "kernels/scene_tables.h"

namespace wf {

/// Runs the `type` kernel over q's entries listed in entries[0, n). `shadows` holds the light
/// samples to finish, or is null when the plan's step does not finish any
/// (PlanStep::finishesLightSamples). Random numbers: BsdfGroup(depth) (u1, u2 for the BSDF,
/// the third for whitted's continuation at delta vertices).
void RunBsdfKernel(BsdfType type, const SceneTables& tables, const PathMode& mode, const Sampler& sampler,
                   const uint32_t* entries, size_t n, RayQueue* q, ShadowQueue* shadows);

}  // namespace wf
