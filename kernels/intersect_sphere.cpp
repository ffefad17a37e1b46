// Embree user-geometry callbacks of the analytic sphere: bounds, closest hit, occlusion, each
// over the N rays Embree hands over (one for rtcIntersect1, up to a packet for the stream and
// packet calls).
#include "kernels/intersect_sphere.h"

#include <cmath>

#include "kernels/sphere_quadratic.h"

namespace wf {

namespace {

void SphereBounds(const RTCBoundsFunctionArguments* args) {
  const auto* s = static_cast<const SphereGeometryData*>(args->geometryUserPtr);
  RTCBounds* b = args->bounds_o;
  // One float step of slack each way: the box must hold every point the quadratic can return.
  b->lower_x = std::nextafter(s->center.x - s->radius, -HUGE_VALF);
  b->lower_y = std::nextafter(s->center.y - s->radius, -HUGE_VALF);
  b->lower_z = std::nextafter(s->center.z - s->radius, -HUGE_VALF);
  b->upper_x = std::nextafter(s->center.x + s->radius, HUGE_VALF);
  b->upper_y = std::nextafter(s->center.y + s->radius, HUGE_VALF);
  b->upper_z = std::nextafter(s->center.z + s->radius, HUGE_VALF);
}

void SphereIntersect(const RTCIntersectFunctionNArguments* args) {
  const auto* s = static_cast<const SphereGeometryData*>(args->geometryUserPtr);
  const unsigned N = args->N;
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, N);
  for (unsigned i = 0; i < N; ++i) {
    if (args->valid[i] != -1) continue;
    const Vec3 o{RTCRayN_org_x(ray, N, i), RTCRayN_org_y(ray, N, i), RTCRayN_org_z(ray, N, i)};
    const Vec3 d{RTCRayN_dir_x(ray, N, i), RTCRayN_dir_y(ray, N, i), RTCRayN_dir_z(ray, N, i)};
    float t;
    if (!SphereNearestHit(o, d, s->center, s->radius, RTCRayN_tnear(ray, N, i), RTCRayN_tfar(ray, N, i), &t))
      continue;
    RTCRayN_tfar(ray, N, i) = t;
    const Vec3 n = o + d * t - s->center;
    RTCHitN_Ng_x(hit, N, i) = n.x;
    RTCHitN_Ng_y(hit, N, i) = n.y;
    RTCHitN_Ng_z(hit, N, i) = n.z;
    RTCHitN_u(hit, N, i) = 0.0f;
    RTCHitN_v(hit, N, i) = 0.0f;
    RTCHitN_primID(hit, N, i) = args->primID;
    RTCHitN_geomID(hit, N, i) = args->geomID;
    RTCHitN_instID(hit, N, i, 0) = args->context->instID[0];
  }
}

void SphereOccluded(const RTCOccludedFunctionNArguments* args) {
  const auto* s = static_cast<const SphereGeometryData*>(args->geometryUserPtr);
  const unsigned N = args->N;
  RTCRayN* ray = args->ray;
  for (unsigned i = 0; i < N; ++i) {
    if (args->valid[i] != -1) continue;
    const Vec3 o{RTCRayN_org_x(ray, N, i), RTCRayN_org_y(ray, N, i), RTCRayN_org_z(ray, N, i)};
    const Vec3 d{RTCRayN_dir_x(ray, N, i), RTCRayN_dir_y(ray, N, i), RTCRayN_dir_z(ray, N, i)};
    float t;
    if (SphereNearestHit(o, d, s->center, s->radius, RTCRayN_tnear(ray, N, i), RTCRayN_tfar(ray, N, i), &t))
      RTCRayN_tfar(ray, N, i) = -HUGE_VALF;
  }
}

}  // namespace

void AttachSphereGeometry(RTCDevice device, RTCScene scene, unsigned geomId, const SphereGeometryData* data) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(g, 1);
  rtcSetGeometryUserData(g, const_cast<SphereGeometryData*>(data));
  rtcSetGeometryBoundsFunction(g, SphereBounds, nullptr);
  rtcSetGeometryIntersectFunction(g, SphereIntersect);
  rtcSetGeometryOccludedFunction(g, SphereOccluded);
  rtcCommitGeometry(g);
  rtcAttachGeometryByID(scene, g, geomId);
  rtcReleaseGeometry(g);
}

}  // namespace wf
