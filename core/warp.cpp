// The scalar warp API: the generic Highway code of warp-inl.h instantiated once, for the static
// target and one lane. No foreach_target here: one lane needs no dynamic dispatch, and the
// SIMD entry points live in warp_simd.cpp.

#include "core/warp.h"

#include <algorithm>

#include <hwy/highway.h>

#include "core/warp-inl.h"

#include "core/one_lane.h"

namespace wf {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
namespace wn = wf::HWY_NAMESPACE;
using namespace one_lane;  // D1, V1, Lane, Get

}  // namespace

Vec2 SquareToUniformSquare(Vec2 s) {
  V1 x, y;
  wn::SquareToUniformSquare(D1(), Lane(s.x), Lane(s.y), x, y);
  return {Get(x), Get(y)};
}
float SquareToUniformSquarePdf(Vec2 p) {
  return Get(wn::SquareToUniformSquarePdf(D1(), Lane(p.x), Lane(p.y)));
}

Vec2 SquareToTent(Vec2 s) {
  V1 x, y;
  wn::SquareToTent(D1(), Lane(s.x), Lane(s.y), x, y);
  return {Get(x), Get(y)};
}
float SquareToTentPdf(Vec2 p) { return Get(wn::SquareToTentPdf(D1(), Lane(p.x), Lane(p.y))); }

Vec2 SquareToUniformDisk(Vec2 s) {
  V1 x, y;
  wn::SquareToUniformDisk(D1(), Lane(s.x), Lane(s.y), x, y);
  return {Get(x), Get(y)};
}
float SquareToUniformDiskPdf(Vec2 p) {
  return Get(wn::SquareToUniformDiskPdf(D1(), Lane(p.x), Lane(p.y)));
}

Vec2 SquareToUniformTriangle(Vec2 s) {
  V1 b0, b1;
  wn::SquareToUniformTriangle(D1(), Lane(s.x), Lane(s.y), b0, b1);
  return {Get(b0), Get(b1)};
}
float SquareToUniformTrianglePdf(Vec2 b) {
  return Get(wn::SquareToUniformTrianglePdf(D1(), Lane(b.x), Lane(b.y)));
}

Vec3 SquareToUniformSphere(Vec2 s) {
  V1 x, y, z;
  wn::SquareToUniformSphere(D1(), Lane(s.x), Lane(s.y), x, y, z);
  return {Get(x), Get(y), Get(z)};
}
float SquareToUniformSpherePdf(Vec3 v) {
  return Get(wn::SquareToUniformSpherePdf(D1(), Lane(v.x), Lane(v.y), Lane(v.z)));
}

Vec3 SquareToUniformHemisphere(Vec2 s) {
  V1 x, y, z;
  wn::SquareToUniformHemisphere(D1(), Lane(s.x), Lane(s.y), x, y, z);
  return {Get(x), Get(y), Get(z)};
}
float SquareToUniformHemispherePdf(Vec3 v) {
  return Get(wn::SquareToUniformHemispherePdf(D1(), Lane(v.x), Lane(v.y), Lane(v.z)));
}

Vec3 SquareToCosineHemisphere(Vec2 s) {
  V1 x, y, z;
  wn::SquareToCosineHemisphere(D1(), Lane(s.x), Lane(s.y), x, y, z);
  return {Get(x), Get(y), Get(z)};
}
float SquareToCosineHemispherePdf(Vec3 v) {
  return Get(wn::SquareToCosineHemispherePdf(D1(), Lane(v.x), Lane(v.y), Lane(v.z)));
}

Vec3 SquareToBeckmann(Vec2 s, float alpha) {
  V1 x, y, z;
  wn::SquareToBeckmann(D1(), Lane(s.x), Lane(s.y), Lane(alpha), x, y, z);
  return {Get(x), Get(y), Get(z)};
}
float SquareToBeckmannPdf(Vec3 m, float alpha) {
  return Get(wn::SquareToBeckmannPdf(D1(), Lane(m.x), Lane(m.y), Lane(m.z), Lane(alpha)));
}

// DiscretePdf is a scalar table search, so this warp has no SIMD form.
Vec2 SquareToDiscreteStrips(const DiscretePdf& strips, Vec2 s) {
  float u = std::clamp(s.x, 0.0f, wn::kWarpOneMinusEpsilon);
  const size_t i = strips.SampleReuse(u);
  const float n = float(strips.Size());
  // (i + u) / n can round up to 1 for the last strip; keep x inside [0, 1).
  const float x = std::min((float(i) + u) / n, wn::kWarpOneMinusEpsilon);
  return {x, std::clamp(s.y, 0.0f, wn::kWarpOneMinusEpsilon)};
}
float SquareToDiscreteStripsPdf(const DiscretePdf& strips, Vec2 p) {
  if (!(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y <= 1) || strips.Size() == 0) return 0;
  const size_t n = strips.Size();
  const size_t i = std::min(size_t(p.x * float(n)), n - 1);
  return float(n) * strips.Pmf(i);
}

}  // namespace wf
