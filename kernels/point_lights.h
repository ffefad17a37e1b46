#pragma once
// Stage of the `direct` integrator (the ETH Zurich edition of Nori): at the first hit, the
// light of one point emitter, f(wi, wo) * cos theta_o * power / (4 pi d^2), behind a shadow
// ray. The plan runs it once per point light of the scene, each followed by its shadow rays,
// so every light contributes to every sample (no light is picked at random).

#include <cstdint>

#include "kernels/queues.h"
#include "kernels/scene_tables.h"

namespace wf {

/// One shadow ray per hit entry of q that the point emitter `emitter` (an index into
/// tables.emitters) lights through a non-zero BSDF value, carrying that contribution. With
/// `textures` (PathMode::textures) the BSDF's colour is texture-lookup's (q.colourR..B).
void SamplePointLight(const SceneTables& tables, const RayQueue& q, uint32_t emitter, ShadowQueue* shadows,
                      bool textures = false);

}  // namespace wf
