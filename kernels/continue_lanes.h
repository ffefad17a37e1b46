#pragma once
// The SIMD passes of continue-paths, a chunk of entries at a time:
//  - ContinueFates: which entries go on, and their survival probabilities where roulette
//    applies;
//  - RouletteFactors: the players' factors from their random numbers (drawn for every entry of
//    the chunk, straight from the queue's keys: no list of players to build and scatter back);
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

/// Roulette's part of a chunk: each entry's survival probability (1 where it does not play)
/// and its random numbers' group, for kContinueChunk entries plus a vector.
struct RouletteLanes {
  alignas(64) float survive[kContinueChunk + 16];
  alignas(64) uint32_t group[kContinueChunk + 16];
};

/// Entries [base, base + n) of q (n <= kContinueChunk): factor[k] = 1 for entry base + k when
/// it goes on (a hit, a continuation, and bounces left to gain from), else 0, for k up to n
/// rounded up to whole vectors (0 past n). With roulette, fills *roulette for those lanes;
/// returns whether any entry that goes on plays (survival probability below 1).
bool ContinueFates(const RayQueue& q, size_t base, size_t n, const PathMode& mode, float* factor,
                   RouletteLanes* roulette);

/// For the n entries: where one plays, factor = u < survive ? 1 / survive : 0 (u: each entry's
/// roulette number, whole vectors of it).
void RouletteFactors(const RouletteLanes& roulette, const float* u, size_t n, float* factor);

/// Compacts entries [base, base + n) of q (n <= kContinueChunk; factor[0, n)) to positions
/// j, j + 1, ... (j <= base); returns the next free position.
size_t ContinueLanes(const float* factor, size_t n, size_t base, size_t j, RayQueue* q);

}  // namespace wf
