#pragma once
// Stage: russian roulette and queue compaction. Entries whose BSDF kernel produced a
// continuation (tfar > 0) survive roulette (after kRouletteDepth bounces, with probability
// min(max(throughput) * eta^2, 0.99), throughput divided by it) and the bounce cap; survivors
// are copied, in order, to the next bounce's queue with depth + 1.

#include <cstdint>

#include "kernels/path_mode.h"
#include "kernels/queues.h"

namespace wf {

/// Moves the surviving paths of `cur` to `next` (next->size set); `cur` keeps the decisions
/// (tfar = -1 for ended paths, throughput divided by the survival probability). Random
/// numbers: the roulette dimension of BsdfGroup(depth).
void ContinuePaths(RayQueue* cur, const SampleSlots& slots, const PathMode& mode, uint64_t seed,
                   RayQueue* next);

}  // namespace wf
