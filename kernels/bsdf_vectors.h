#pragma once
// The SIMD passes of a BSDF kernel over a chunk of one type's entries:
//  - BsdfKeyLanes: the random-number keys of the entries' BSDF samples, for one batched
//    Philox call over the chunk (kernels/bsdf_kernels.cpp);
//  - BsdfVectors: per vector of entries, everything else in registers: the entries' shading
//    frame, wi and the light sample's direction in it, the BSDF's parameters, its evaluation
//    towards the light sample and its sample (core/bsdf_*-inl.h), then the results back to
//    the queues (the finished light sample; the continuation, or the end of the path).
//    Before, the maths ran over lane buffers between a gather and a scatter pass: 20 arrays
//    stored and loaded again per chunk, and the shading frame computed twice.
// Lanes index queue entries through `entries`, padded to whole vectors by repeating the last
// entry within its own vector: the copies read the same inputs and write the same values.
// Both passes walk the vectors that hold one of the first n entries, only: where a target's
// vector is narrower than the 16-lane padding, a vector of copies alone would apply the
// entry's update a second time (and may consist of lanes that are not live, kernels/queues.h).

#include <cstddef>
#include <cstdint>

#include "kernels/path_mode.h"
#include "kernels/queues.h"
#include "kernels/scene_tables.h"

namespace wf {

/// Entries per BSDF-kernel chunk (their keys and random numbers stay in L1).
inline constexpr size_t kBsdfChunk = 128;

/// The random-number keys of the entries' BSDF samples (pixel, sample, dimension group).
struct BsdfRngKeys {
  alignas(64) uint32_t pixel[kBsdfChunk], sample[kBsdfChunk], group[kBsdfChunk];
};

/// The entries' random numbers: u1, u2 for the BSDF sample, u3 for Whitted's continuation at
/// delta vertices (drawn only when the plan's mode asks for it).
struct BsdfRandom {
  alignas(64) float u1[kBsdfChunk], u2[kBsdfChunk], u3[kBsdfChunk];
};

/// The keys of the entries at lanes [0, n) (whole vectors).
void BsdfKeyLanes(const uint32_t* entries, size_t n, const RayQueue& q, BsdfRngKeys* keys);

/// The `type` kernel over the entries at lanes [0, n): when shadows is not null (next-event
/// estimation at a BSDF that is not delta), completes the entry's light sample (throughput x
/// f x |cos| x Le/pdf x MIS weight, or deactivates it); then writes the entry's continuation
/// (offset origin, world direction, throughput, and of eta, pdf and delta flag the ones the
/// mode reads: PathColumns) or ends the path (tfar = -1).
void BsdfVectors(BsdfType type, const uint32_t* entries, size_t n, const SceneTables& t, const PathMode& mode,
                 const BsdfRandom& u, RayQueue* q, ShadowQueue* shadows);

}  // namespace wf
