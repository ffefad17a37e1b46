#pragma once
// Stage: emission seen along the paths' rays. A ray that hits an area emitter on its emitting
// side (the side its interpolated normal faces) adds throughput * Le * w to its sample, with
// the weight w of the integrator's strategy:
//   kAlways        w = 1                      (BSDF sampling only: path_mats, direct_mats)
//   kAfterDelta    w = 1 for camera rays and after delta bounces, else 0 (emitter sampling
//                  does the rest: path_ems, direct_ems, whitted)
//   kBalance       w = 1 for camera rays and after delta bounces, else the balance heuristic
//                  pdf_bsdf / (pdf_bsdf + pdf_light), both in solid angle (path_mis, direct_mis)

#include "kernels/queues.h"
#include "kernels/scene_tables.h"

namespace wf {

enum class EmissionWeight : uint8_t { kAlways, kAfterDelta, kBalance };

/// Adds emission for the hit entries of q (after ResolveHits; the hit distance is q.tfar).
void AddEmitterHits(const SceneTables& tables, const RayQueue& q, EmissionWeight weight,
                    SampleSlots* slots);

}  // namespace wf
