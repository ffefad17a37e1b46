#pragma once
// Stage: drops the rays that missed everything (and the paths that ended in the previous
// bounce, which Embree reports as misses) right after intersection, so the stages of the
// bounce see only hits, and the entries of a scene's dominant BSDF run consecutively (the BSDF
// kernels then load and store whole vectors instead of gathering and scattering).

#include "kernels/path_mode.h"
#include "kernels/queues.h"

namespace wf {

/// Moves the entries of q with a hit to its front, in order (q->size set): the columns the
/// rest of the bounce reads (direction, tfar, the hit's u, v, primId and geomId, the path
/// state the integrator reads: `columns`). The ray origin (unless columns.origin: scenes with
/// spheres), tnear and Embree's normal are left stale in the moved entries: resolve-hits
/// overwrites the origin and normal of every hit,
/// continue-paths sets tnear. SIMD compress-stores, in place, on the calling thread (like
/// continue-paths).
void CompactHits(RayQueue* q, const PathColumns& columns = PathColumns());

}  // namespace wf
