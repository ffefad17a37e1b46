#pragma once
// Ray-sphere intersection with the quadratic arranged against cancellation (Haines et al.,
// "Precision Improvements for Ray/Sphere Intersection", Ray Tracing Gems ch. 7): the
// discriminant from the ray's perpendicular offset from the centre, and the two roots as
// c / q and q / a, so neither root is the difference of two nearly equal numbers. Used by the
// Embree user geometry (kernels/intersect_sphere.cpp) and by tests.

#include <cmath>
#include <utility>

#include "core/vec.h"

namespace wf {

/// The nearest t in [tnear, tfar] where o + t d meets the sphere (centre c, radius r), or
/// false. d need not be unit.
inline bool SphereNearestHit(Vec3 o, Vec3 d, Vec3 c, float r, float tnear, float tfar, float* t) {
  const Vec3 f = o - c;
  const float a = Dot(d, d);
  const float b = -Dot(f, d);  // half the quadratic's b, negated
  const Vec3 l = f + d * (b / a);  // f's part perpendicular to d
  const float disc = a * (r * r - Dot(l, l));
  if (!(disc >= 0.0f)) return false;
  const float cc = Dot(f, f) - r * r;
  const float q = b + std::copysign(std::sqrt(disc), b);
  if (q == 0.0f) return false;  // a ray from the surface along its tangent
  float t0 = cc / q, t1 = q / a;
  if (t0 > t1) std::swap(t0, t1);
  if (t0 >= tnear && t0 <= tfar) {
    *t = t0;
    return true;
  }
  if (t1 >= tnear && t1 <= tfar) {
    *t = t1;
    return true;
  }
  return false;
}

}  // namespace wf
