#pragma once
// The queue side of a BSDF kernel on SIMD lanes: gathering each entry's directions into its
// shading frame, and scattering the results back (finished light samples, continuations).
// Lanes index queue entries through `entries`, padded to whole vectors by repeating the last
// entry within its own vector: the copies read the same inputs and write the same values.
// Both walk the vectors that hold one of the first n entries, only: where a target's vector
// is narrower than the 16-lane padding, a vector of copies alone would apply the entry's
// update a second time (and may consist of lanes that are not live, kernels/queues.h).

#include <cstddef>
#include <cstdint>

#include "kernels/bsdf_lanes.h"
#include "kernels/path_mode.h"
#include "kernels/queues.h"
#include "kernels/scene_tables.h"

namespace wf {

/// The random-number keys of the entries' BSDF samples (pixel, sample, dimension group).
struct BsdfRngKeys {
  alignas(64) uint32_t pixel[kBsdfChunk], sample[kBsdfChunk], group[kBsdfChunk];
};

/// For the vectors of lanes [0, n): wi = -ray direction and (when shadows is not null) wl = shadow-ray
/// direction, in the frame of the entry's shading normal, into b's wi / wl buffers; the
/// parameters of the entry's BSDF into b's colour / alpha / IOR buffers; its random-number keys
/// into keys.
/// Only the parameters `type` reads are gathered (the others' buffers keep what they held).
void BsdfGatherLanes(BsdfType type, const uint32_t* entries, size_t n, const SceneTables& t, const RayQueue& q,
                     const ShadowQueue* shadows, BsdfLaneBuffers* b, BsdfRngKeys* keys);

/// For the vectors of lanes [0, n): when shadows is not null, completes the entry's light sample
/// (throughput x f x |cos| x Le/pdf x MIS weight, or deactivates it); then writes the entry's
/// continuation (offset origin, world direction, throughput, eta, pdf, delta flag) or ends the
/// path (tfar = -1). `u3` decides Whitted's continuation at delta vertices.
void BsdfScatterLanes(const uint32_t* entries, size_t n, const PathMode& mode, const float* u3,
                      const BsdfLaneBuffers& b, RayQueue* q, ShadowQueue* shadows);

}  // namespace wf
