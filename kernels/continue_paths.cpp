#include "kernels/continue_paths.h"

#include <algorithm>
#include <limits>

#include "core/rng.h"
#include "core/rng_simd.h"
#include "kernels/continue_lanes.h"
#include "kernels/intersect.h"
#include "kernels/sample_dims.h"

namespace wf {
namespace {

// Survival probability of entry i (1 where roulette does not apply yet).
float SurvivalProbability(const RayQueue& q, size_t i, const PathMode& mode) {
  if (!mode.russianRoulette || q.depth[i] < kRouletteDepth) return 1.0f;
  const float maxBeta = std::max(q.betaR[i], std::max(q.betaG[i], q.betaB[i]));
  return std::min(maxBeta * q.eta[i] * q.eta[i], kRouletteMaxProbability);
}

}  // namespace

void ContinuePaths(RayQueue* q, const PathMode& mode, uint64_t seed) {
  RayQueue& r = *q;
  size_t j = 0;
  for (size_t b = 0; b < r.size; b += kContinueChunk) {
    const size_t e = std::min(r.size, b + kContinueChunk);
    // Each entry's fate: 0 ends it (miss, no continuation, bounce cap, roulette), else the
    // factor its throughput is scaled by (1 / survival probability, 1 without roulette).
    alignas(64) float factor[kContinueChunk];
    // Roulette's random numbers for the chunk in one SIMD call, for the entries that play it.
    alignas(64) uint32_t pixel[kContinueChunk], sample[kContinueChunk], group[kContinueChunk];
    alignas(64) float survive[kContinueChunk], u[kContinueChunk];
    uint32_t player[kContinueChunk];
    size_t players = 0;
    // Which entries go on, in a pass of its own without branches (roulette's bookkeeping
    // below would keep the compiler from vectorising it).
    uint32_t deepest = 0;
    for (size_t i = b; i < e; ++i) {
      const uint32_t depth = r.depth[i];
      deepest = std::max(deepest, depth);
      const bool alive = (r.geomId[i] != RayTracer::kInvalidId) & (r.tfar[i] > 0) & BouncesLeft(mode, depth) &
                         NextHitCounts(mode, depth, r.prevFlags[i]);
      factor[i - b] = alive ? 1.0f : 0.0f;
    }
    // The players listed without a branch per entry (whether one plays is a coin toss to the
    // predictor once paths have different throughputs): every entry writes the next slot,
    // which only the players keep.
    if (mode.russianRoulette && deepest >= kRouletteDepth)
      for (size_t i = b; i < e; ++i) {
        const float p = SurvivalProbability(r, i, mode);
        pixel[players] = r.pixel[i];
        sample[players] = r.sample[i];
        group[players] = BsdfGroup(r.depth[i]);
        survive[players] = p;
        player[players] = uint32_t(i - b);
        players += (factor[i - b] != 0.0f) & (p < 1.0f);
      }
    if (players > 0) {
      // Whole vectors (padding repeats the last player): no scalar Philox for the tail.
      const size_t padded = RoundUpToLanes(players);
      for (size_t k = players; k < padded; ++k) {
        pixel[k] = pixel[players - 1];
        sample[k] = sample[players - 1];
        group[k] = group[players - 1];
      }
      Uniform4Batch(seed, pixel, sample, group, padded, nullptr, nullptr, nullptr, u);
      for (size_t k = 0; k < players; ++k) factor[player[k]] = u[k] < survive[k] ? 1.0f / survive[k] : 0.0f;
    }
    for (size_t k = e - b; k < RoundUpToLanes(e - b); ++k) factor[k] = 0.0f;
    j = ContinueLanes(factor, e - b, b, j, q);
  }
  r.size = j;
}

}  // namespace wf
