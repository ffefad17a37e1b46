#pragma once
// Stage of the `av` integrator (the ETH Zurich edition of Nori): at the first hit, one direction
// uniform on the hemisphere around the shading normal; the sample is 1 when nothing lies within
// `length` along it, else 0. A camera ray that hits nothing is 1.

#include <cstdint>

#include "core/sampler.h"
#include "kernels/queues.h"

namespace wf {

/// Misses of q write radiance 1 to their slots; each hit gets one shadow ray of length `length`
/// carrying 1 (in entry order). Random numbers: BsdfGroup(0) of each sample.
void SampleAverageVisibility(const RayQueue& q, float length, const Sampler& sampler, ShadowQueue* shadows,
                             SampleSlots* slots);

}  // namespace wf
