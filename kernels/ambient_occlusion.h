#pragma once
// Stage of the `ao` integrator (Nori pa3): at the first hit, one cosine-weighted direction
// around the shading normal; the sample's radiance is its visibility to infinity. The cosine
// and 1/pi of the AO integral cancel against the sampling pdf, so each unoccluded shadow ray
// carries a contribution of exactly 1.

#include <cstdint>

#include "core/sampler.h"
#include "kernels/queues.h"

namespace wf {

/// One shadow ray per hit entry of q (in entry order). Random numbers: BsdfGroup(0) of each
/// sample.
void SampleAmbientOcclusion(const RayQueue& q, const Sampler& sampler, ShadowQueue* shadows);

}  // namespace wf
