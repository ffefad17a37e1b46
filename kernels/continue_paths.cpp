#include "kernels/continue_paths.h"

#include <algorithm>
#include <limits>

#include "core/compaction.h"
#include "core/rng.h"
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

void ContinuePaths(const RayQueue& cur, const SampleSlots& slots, const PathMode& mode, uint64_t seed,
                   RayQueue* next) {
  auto survives = [&](size_t i) {
    if (cur.geomId[i] == RayTracer::kInvalidId || !(cur.tfar[i] > 0)) return false;
    if (!BouncesLeft(mode, cur.depth[i])) return false;
    const float p = SurvivalProbability(cur, i, mode);
    if (p >= 1.0f) return true;
    const uint32_t k = cur.slot[i];
    return Uniform4(seed, slots.pixel[k], slots.sample[k], BsdfGroup(cur.depth[i]))[3] < p;
  };
  next->size = CompactStable(cur.size, survives, [&](size_t i, size_t j) {
    const float inv = 1.0f / SurvivalProbability(cur, i, mode);
    next->orgX[j] = cur.orgX[i];
    next->orgY[j] = cur.orgY[i];
    next->orgZ[j] = cur.orgZ[i];
    next->dirX[j] = cur.dirX[i];
    next->dirY[j] = cur.dirY[i];
    next->dirZ[j] = cur.dirZ[i];
    next->tnear[j] = 0.0f;
    next->tfar[j] = std::numeric_limits<float>::infinity();
    next->slot[j] = cur.slot[i];
    next->depth[j] = cur.depth[i] + 1;
    next->betaR[j] = cur.betaR[i] * inv;
    next->betaG[j] = cur.betaG[i] * inv;
    next->betaB[j] = cur.betaB[i] * inv;
    next->eta[j] = cur.eta[i];
    next->prevPdf[j] = cur.prevPdf[i];
    next->prevFlags[j] = cur.prevFlags[i];
  });
}

}  // namespace wf
