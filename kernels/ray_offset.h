#pragma once
// Where a ray leaving a surface starts: the hit point pushed along the geometric normal, to the
// side the ray leaves on, by the bound of the point's rounding error (pbrt's error-bounded
// offset), so the ray cannot re-hit its own triangle and no fixed epsilon has to suit every
// scene scale.

#include <bit>
#include <cmath>
#include <cstdint>

#include "core/vec.h"

namespace wf {

/// Bound on |error| of p = b0 p0 + b1 p1 + b2 p2 evaluated in float, projected on the unit
/// normal n: gamma(7) * sum |b_i p_i| (Higham's gamma_n = n u / (1 - n u)), per component; plus
/// gamma(7) times the triangle's extent, for the error of Embree's own ray-plane test. Without
/// that term a point on a plane through the origin (the floor y = 0 of Embree's Cornell box)
/// has a zero bound, and robust (watertight) traversal finds the surface again at t = 0.
inline float HitPointError(Vec3 p0, Vec3 p1, Vec3 p2, float b0, float b1, float b2, Vec3 n) {
  constexpr float kU = 0x1p-24f;
  constexpr float kGamma7 = 7 * kU / (1 - 7 * kU);
  const Vec3 e = (Abs(p0 * b0) + Abs(p1 * b1) + Abs(p2 * b2)) * kGamma7;
  const Vec3 e1 = Abs(p1 - p0), e2 = Abs(p2 - p0);
  const float extent = std::fmax(std::fmax(std::fmax(e1.x, e1.y), std::fmax(e1.z, e2.x)), std::fmax(e2.y, e2.z));
  // A small safety factor covers the error of the offset computation itself.
  return 2.0f * Dot(Abs(n), e) + kGamma7 * extent;
}

/// The next float above v (std::nextafter(v, +inf) without the library call, which showed in
/// profiles: same results for every finite v, +inf stays).
inline float NextFloatUp(float v) {
  if (v == INFINITY) return v;
  if (v == 0.0f) v = 0.0f;  // -0 -> +0, so both step to the smallest positive float
  uint32_t bits = std::bit_cast<uint32_t>(v);
  bits = v >= 0 ? bits + 1 : bits - 1;
  return std::bit_cast<float>(bits);
}

/// The next float below v (std::nextafter(v, -inf)).
inline float NextFloatDown(float v) {
  if (v == -INFINITY) return v;
  if (v == 0.0f) v = -0.0f;
  uint32_t bits = std::bit_cast<uint32_t>(v);
  bits = v <= 0 ? bits + 1 : bits - 1;
  return std::bit_cast<float>(bits);
}

/// The origin of a ray leaving point p (error bound `err` along unit geometric normal ng) in
/// direction dir.
inline Vec3 OffsetRayOrigin(Vec3 p, Vec3 ng, float err, Vec3 dir) {
  const float d = Dot(ng, dir) >= 0 ? err : -err;
  Vec3 o = p + ng * d;
  // Round away from p so the offset survives the float addition.
  for (int i = 0; i < 3; ++i) {
    const float delta = ng[i] * d;
    if (delta > 0) o[i] = NextFloatUp(o[i]);
    else if (delta < 0) o[i] = NextFloatDown(o[i]);
  }
  return o;
}

}  // namespace wf
