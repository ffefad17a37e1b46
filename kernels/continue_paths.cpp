#include "kernels/continue_paths.h"

#include <algorithm>
#include <limits>

#include "core/compaction.h"
#include "core/parallel.h"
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

void ContinuePaths(RayQueue* q, const SampleSlots& slots, const PathMode& mode, uint64_t seed, RayQueue* next) {
  RayQueue& cur = *q;
  // Decide each path once (compaction asks twice): the bounce cap and russian roulette end a
  // path by tfar = -1; survivors of roulette carry throughput / p.
  ParallelChunks(cur.size, kChunkSize, [&](size_t b, size_t e) {
    for (size_t i = b; i < e; ++i) {
      if (cur.geomId[i] == RayTracer::kInvalidId || !(cur.tfar[i] > 0)) continue;
      if (!BouncesLeft(mode, cur.depth[i])) {
        cur.tfar[i] = -1.0f;
        continue;
      }
      const float p = SurvivalProbability(cur, i, mode);
      if (p >= 1.0f) continue;
      const uint32_t k = cur.slot[i];
      if (!(Uniform4(seed, slots.pixel[k], slots.sample[k], BsdfGroup(cur.depth[i]))[3] < p)) {
        cur.tfar[i] = -1.0f;
        continue;
      }
      const float inv = 1.0f / p;
      cur.betaR[i] *= inv;
      cur.betaG[i] *= inv;
      cur.betaB[i] *= inv;
    }
  });
  auto survives = [&](size_t i) { return cur.geomId[i] != RayTracer::kInvalidId && cur.tfar[i] > 0; };
  next->size = CompactStable(cur.size, survives, [&](size_t i, size_t j) {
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
    next->betaR[j] = cur.betaR[i];
    next->betaG[j] = cur.betaG[i];
    next->betaB[j] = cur.betaB[i];
    next->eta[j] = cur.eta[i];
    next->prevPdf[j] = cur.prevPdf[i];
    next->prevFlags[j] = cur.prevFlags[i];
  });
}

}  // namespace wf
