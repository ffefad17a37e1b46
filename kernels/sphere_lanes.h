#pragma once
// The analytic sphere's stages on SIMD lanes: resolve-sphere-hits (the hit point, normal, uv
// and error bound of rays that hit a sphere) and the sphere lights' part of sample-lights
// (a point uniform by area on the chosen sphere). Each has a one-lane version of the same
// maths for the tests and the scalar reference path tracer.

#include <cstddef>

#include "core/vec.h"
#include "kernels/sample_lights.h"
#include "kernels/queues.h"
#include "kernels/sphere_table.h"

namespace wf {

/// resolve-sphere-hits: for the entries of q that hit a sphere, from the ray's origin, direction
/// and hit distance, the reprojected hit point (into orgX..Z), the outward unit normal (as both
/// ng and ns), the sphere's uv (into u, v) and the point's error bound. Runs before
/// resolve-hits, which leaves those entries alone; other entries are untouched.
void ResolveSphereHits(const SphereTable& spheres, RayQueue* q);

/// ResolveSphereHits on entries [b, e) of q, on this thread.
void ResolveSphereLanes(const SphereTable& spheres, size_t b, size_t e, RayQueue* q);

/// The sphere lights' shadow rays of one light-sampling chunk (as sample-lights' area-light pass, whose results it
/// replaces for the lanes that chose a sphere, kLightSphere): the point y = c + r n with
/// n = SquareToUniformSphere(u1, u2), the solid-angle pdf pick d^2 / (4 pi r^2 cos) (0 where y
/// faces away from the shading point: one-sided emitters), Le / pdf, the offset origin, and
/// the direction from that origin to y (not from the shading point: see the kernel).
void SphereLightLanes(const LightLaneBuffers& b, size_t n, const LightTable& lights, float emitterPickPdf,
                      const RayQueue& q, size_t base, ShadowQueue* s);

/// One lane of SphereSurfaceLanes (kernels/sphere_lanes-inl.h): the surface where a ray met
/// the sphere at h.
struct SphereSurface {
  Vec3 p, n;
  float u = 0, v = 0, err = 0;
};
SphereSurface SphereSurfaceOne(Vec3 center, float radius, Vec3 h);

/// One lane of SphereLightPointLanes: the point on the sphere for samples (u1, u2) and its
/// outward unit normal.
void SphereLightPointOne(Vec3 center, float radius, float u1, float u2, Vec3* y, Vec3* n);

}  // namespace wf
