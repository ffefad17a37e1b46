#pragma once
// Stage: light sampling for next-event estimation. At every hit whose BSDF is not a delta, pick
// one emitter uniformly (Nori), then a point on it uniformly by area (triangle by area with
// sample reuse, then uniform barycentrics), or the point light's position. The result is an
// unfinished shadow ray per entry: direction, length, Le / pdf and the solid-angle pdf, which
// the BSDF kernel completes (or deactivates).

#include <cstdint>

#include "core/sampler.h"
#include "kernels/path_mode.h"
#include "kernels/queues.h"
#include "kernels/scene_tables.h"

namespace wf {

/// For each entry of q: a shadow ray at the same index of `shadows` (shadows->size = q.size);
/// entries with no valid light sample (miss, delta BSDF, no bounces left, light facing away) are inactive
/// (tfar < tnear) with zero contribution. Random numbers: LightGroup(depth).
void SampleLights(const SceneTables& tables, const RayQueue& q, const PathMode& mode, const Sampler& sampler,
                  ShadowQueue* shadows);

/// Marks shadow ray j inactive: Embree skips it, TraceShadowRays adds nothing.
inline void DeactivateShadowRay(ShadowQueue& s, size_t j) {
  s.tnear[j] = 0.0f;
  s.tfar[j] = -1.0f;
  s.contribR[j] = s.contribG[j] = s.contribB[j] = 0.0f;
  s.lightPdf[j] = 0.0f;
}

}  // namespace wf
