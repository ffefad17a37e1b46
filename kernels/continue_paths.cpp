#include "kernels/continue_paths.h"

#include <algorithm>
#include <limits>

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

void ContinuePaths(RayQueue* q, const SampleSlots& slots, const PathMode& mode, uint64_t seed) {
  RayQueue& r = *q;
  size_t j = 0;
  for (size_t i = 0; i < r.size; ++i) {
    // The bounce cap and russian roulette end a path; survivors of roulette carry beta / p.
    if (r.geomId[i] == RayTracer::kInvalidId || !(r.tfar[i] > 0) || !BouncesLeft(mode, r.depth[i])) continue;
    const float p = SurvivalProbability(r, i, mode);
    float inv = 1.0f;
    if (p < 1.0f) {
      const uint32_t k = r.slot[i];
      if (!(Uniform4(seed, slots.pixel[k], slots.sample[k], BsdfGroup(r.depth[i]))[3] < p)) continue;
      inv = 1.0f / p;
    }
    // j <= i: moving entries down in order never overwrites one not yet read.
    r.orgX[j] = r.orgX[i];
    r.orgY[j] = r.orgY[i];
    r.orgZ[j] = r.orgZ[i];
    r.dirX[j] = r.dirX[i];
    r.dirY[j] = r.dirY[i];
    r.dirZ[j] = r.dirZ[i];
    r.tnear[j] = 0.0f;
    r.tfar[j] = std::numeric_limits<float>::infinity();
    r.slot[j] = r.slot[i];
    r.depth[j] = r.depth[i] + 1;
    r.betaR[j] = r.betaR[i] * inv;
    r.betaG[j] = r.betaG[i] * inv;
    r.betaB[j] = r.betaB[i] * inv;
    r.eta[j] = r.eta[i];
    r.prevPdf[j] = r.prevPdf[i];
    r.prevFlags[j] = r.prevFlags[i];
    ++j;
  }
  r.size = j;
}

}  // namespace wf
