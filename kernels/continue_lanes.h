#pragma once
// The SIMD passes of continue-paths, a chunk of entries at a time:
//  - ContinueFates: which entries go on, and the ones that play roulette (listed with their
//    random-number keys and survival probabilities);
//  - RouletteFactors: the players' factors from their random numbers;
//  - ContinueLanes: given each entry's survival factor (0: the path ends; else 1 / survival
//    probability, 1 where roulette does not apply), moves the survivors down to position j
//    onwards with depth + 1, reset ray extents and scaled throughput, by compress-stores in
//    place.

#include <cstddef>
#include <cstdint>

#include "kernels/path_mode.h"
#include "kernels/queues.h"

namespace wf {

/// Entries per pass.
inline constexpr size_t kContinueChunk = 256;

/// The roulette players of a chunk: entry (player[k], relative to the chunk) with its random
/// numbers' keys and survival probability survive[k] < 1. Each array holds kContinueChunk
/// plus a vector of entries.
struct RoulettePlayers {
  uint32_t pixel[kContinueChunk + 16], sample[kContinueChunk + 16], group[kContinueChunk + 16];
  uint32_t player[kContinueChunk + 16];
  float survive[kContinueChunk + 16];
};

/// Entries [base, base + n) of q (n <= kContinueChunk): factor[k] = 1 for entry base + k when
/// it goes on (a hit, a continuation, and bounces left to gain from), else 0, for k up to n
/// rounded up to whole vectors (0 past n). Lists the entries that go on and play roulette in
/// *players, padded to RoundUpToLanes(count) by copies of the last; returns their count.
size_t ContinueFates(const RayQueue& q, size_t base, size_t n, const PathMode& mode, float* factor,
                     RoulettePlayers* players);

/// factor[player[k]] = u[k] < survive[k] ? 1 / survive[k] : 0 for the padded players
/// (padded: RoundUpToLanes of their count).
void RouletteFactors(const RoulettePlayers& players, const float* u, size_t padded, float* factor);

/// Compacts entries [base, base + n) of q (n <= kContinueChunk; factor[0, n)) to positions
/// j, j + 1, ... (j <= base); returns the next free position.
size_t ContinueLanes(const float* factor, size_t n, size_t base, size_t j, RayQueue* q);

}  // namespace wf
