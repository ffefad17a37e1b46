#pragma once
// Stage: russian roulette and the paths' fates. Entries whose BSDF kernel produced a
// continuation (tfar > 0) survive roulette (after kRouletteDepth bounces, with probability
// min(max(throughput) * eta^2, 0.99), throughput divided by it) and the bounce cap; survivors
// get depth + 1 and their ray's extent for the next bounce, in place. The others are marked
// ended (an empty extent): the next trace skips them and compact-hits drops them with the
// misses, so a plan with continue-paths must have compact-hits after its trace (every path
// plan does).

#include <cstdint>

#include "core/sampler.h"
#include "kernels/path_mode.h"
#include "kernels/queues.h"

namespace wf {

/// Readies the surviving paths of q for the next bounce's intersection and marks the others
/// ended (q->live set to the survivors; q->size to 0 when there are none). Runs on the calling
/// thread (the scheduler runs one stream per thread). Random numbers: the roulette dimension
/// of BsdfGroup(depth).
void ContinuePaths(RayQueue* q, const PathMode& mode, const Sampler& sampler);

}  // namespace wf
