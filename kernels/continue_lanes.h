#pragma once
// The SIMD passes of continue-paths, a chunk of entries at a time:
//  - ContinueFates: which entries go on, and their survival probabilities where roulette
//    applies;
//  - RouletteFactors: the players' factors from their random numbers (drawn for every entry of
//    the chunk, straight from the queue's keys: no list of players to build and scatter back);
//  - ContinueLanes: given each entry's survival factor (0: the path ends; else 1 / survival
//    probability, 1 where roulette does not apply), readies the survivors for the next bounce
//    and marks the others ended, in place: the queue is compacted once per bounce, by
//    compact-hits after the next trace, which drops the ended paths with the misses (moving
//    every column of every survivor here as well cost a second compaction per bounce).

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

/// Entries [base, base + n) of q (n <= kContinueChunk; factor[0, n)), in place: a survivor
/// (factor > 0) gets depth + 1, reset ray extents [0, inf) and its throughput times the
/// factor; an entry that ends gets the empty extent [0, -1], which Embree skips and
/// compact-hits then drops with the misses. Returns the survivors.
size_t ContinueLanes(const float* factor, size_t n, size_t base, RayQueue* q);

}  // namespace wf
