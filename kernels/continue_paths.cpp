#include "kernels/continue_paths.h"

#include <algorithm>
#include <limits>

#include "core/rng.h"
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

void ContinuePaths(RayQueue* q, const SampleSlots& slots, const PathMode& mode, uint64_t seed) {
  RayQueue& r = *q;
  size_t j = 0;
  for (size_t b = 0; b < r.size; b += kContinueChunk) {
    const size_t e = std::min(r.size, b + kContinueChunk);
    // Each entry's fate: 0 ends it (miss, no continuation, bounce cap, roulette), else the
    // factor its throughput is scaled by (1 / survival probability, 1 without roulette).
    alignas(64) float factor[kContinueChunk];
    for (size_t i = b; i < e; ++i) {
      float f = 0.0f;
      if (r.geomId[i] != RayTracer::kInvalidId && r.tfar[i] > 0 && BouncesLeft(mode, r.depth[i])) {
        const float p = SurvivalProbability(r, i, mode);
        f = 1.0f;
        if (p < 1.0f) {
          const uint32_t k = r.slot[i];
          f = Uniform4(seed, slots.pixel[k], slots.sample[k], BsdfGroup(r.depth[i]))[3] < p ? 1.0f / p : 0.0f;
        }
      }
      factor[i - b] = f;
    }
    for (size_t k = e - b; k < RoundUpToLanes(e - b); ++k) factor[k] = 0.0f;
    j = ContinueLanes(factor, e - b, b, j, q);
  }
  r.size = j;
}

}  // namespace wf
