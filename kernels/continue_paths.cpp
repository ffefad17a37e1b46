#include "kernels/continue_paths.h"

#include <algorithm>

#include "core/rng_simd.h"
#include "kernels/continue_lanes.h"

namespace wf {

void ContinuePaths(RayQueue* q, const PathMode& mode, uint64_t seed) {
  RayQueue& r = *q;
  size_t j = 0;
  for (size_t b = 0; b < r.size; b += kContinueChunk) {
    const size_t e = std::min(r.size, b + kContinueChunk);
    // Each entry's fate: 0 ends it (miss, no continuation, bounce cap, roulette), else the
    // factor its throughput is scaled by (1 / survival probability, 1 without roulette).
    alignas(64) float factor[kContinueChunk];
    alignas(64) RoulettePlayers players;
    const size_t count = ContinueFates(r, b, e - b, mode, factor, &players);
    if (count > 0) {
      // Roulette's random numbers for the chunk's players in one SIMD call (whole vectors).
      alignas(64) float u[kContinueChunk + 16];
      const size_t padded = RoundUpToLanes(count);
      Uniform4Batch(seed, players.pixel, players.sample, players.group, padded, nullptr, nullptr, nullptr, u);
      RouletteFactors(players, u, padded, factor);
    }
    j = ContinueLanes(factor, e - b, b, j, q);
  }
  r.size = j;
}

}  // namespace wf
