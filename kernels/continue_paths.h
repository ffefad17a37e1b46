#pragma once
// Stage: russian roulette and queue compaction. Entries whose BSDF kernel produced a
// continuation (tfar > 0) survive roulette (after kRouletteDepth bounces, with probability
// min(max(throughput) * eta^2, 0.99), throughput divided by it) and the bounce cap; survivors
// are copied, in order, to the next bounce's queue with depth + 1.

#include <cstdint>

#include "kernels/path_mode.h"
#include "kernels/queues.h"

namespace wf {

/// Compacts the surviving paths of q to its front, in entry order (q->size set): their rays
/// and path state, ready for the next bounce's intersection. Runs on the calling thread (the
/// scheduler runs one stream per thread), which makes the in-place compaction stable and
/// saves the second queue a parallel compaction would need. Random numbers: the roulette
/// dimension of BsdfGroup(depth).
void ContinuePaths(RayQueue* q, const PathMode& mode, uint64_t seed);

}  // namespace wf
