#pragma once
// The analytic sphere as an Embree user geometry (part of the Embree wrapper, kernels/intersect*).
// A user geometry rather than RTC_GEOMETRY_TYPE_SPHERE_POINT: faster for the one or two
// spheres of the scenes that have them, and its hits come from our own quadratic
// (kernels/sphere_quadratic.h) whose error the ray offsets account for (docs/design.md).

#include <embree3/rtcore.h>

#include "core/vec.h"

namespace wf {

/// A sphere's parameters, owned by the RayTracer for as long as its Embree scene lives.
struct SphereGeometryData {
  Vec3 center;
  float radius = 0;
};

/// Attaches one sphere (primitive 0 of geometry `geomId`) to `scene`. A hit sets tfar, the
/// unnormalised outward normal as Ng, u = v = 0, primID 0 and geomID; `data` must outlive
/// the scene.
void AttachSphereGeometry(RTCDevice device, RTCScene scene, unsigned geomId, const SphereGeometryData* data);

}  // namespace wf
