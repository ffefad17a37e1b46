#pragma once
// Stage of the `normals` integrator (Nori pa1/pa2): the radiance of a camera sample is the
// absolute value of the shading normal's components at the first hit, black on a miss.

#include "kernels/queues.h"

namespace wf {

/// For each hit entry of q: slots' radiance = |ns| per component.
void ShadeNormals(const RayQueue& q, SampleSlots* slots);

}  // namespace wf
