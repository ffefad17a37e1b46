#pragma once
// Stage of the `simple` integrator (Nori pa3): a point light of its own (position p, energy
// Phi) lighting a diffuse surface: L = Phi / (4 pi^2) * max(0, cos theta) / |x - p|^2 * V(x, p),
// theta between the shading normal and the direction to the light.

#include "core/vec.h"
#include "kernels/queues.h"

namespace wf {

/// One shadow ray per hit entry of q that faces the light, carrying its unshadowed radiance.
void SampleSimplePointLight(const RayQueue& q, Vec3 lightPosition, Color3 energy,
                            ShadowQueue* shadows);

}  // namespace wf
