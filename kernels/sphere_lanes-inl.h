// Per-target helper (Highway -inl.h, per-target include guard): the analytic sphere's surface
// maths on lanes, one formula for the SIMD kernels and their one-lane versions (tests and the
// scalar reference), so both give the same bits.
#if defined(WF_KERNELS_SPHERE_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_KERNELS_SPHERE_LANES_INL_H_
#undef WF_KERNELS_SPHERE_LANES_INL_H_
#else
#define WF_KERNELS_SPHERE_LANES_INL_H_
#endif

#include <hwy/contrib/math/math-inl.h>

#include "core/warp-inl.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// atan2(y, x) in [-pi, pi] from Highway's Atan on [0, 1] (min / max of |x|, |y|), with the
/// octant folded back; 0 where x = y = 0.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V Atan2Lanes(D d, V y, V x) {
  const V ax = hn::Abs(x), ay = hn::Abs(y), zero = hn::Zero(d);
  const V hi = hn::Max(ax, ay), lo = hn::Min(ax, ay);
  V a = hn::Atan(d, hn::IfThenElseZero(hn::Gt(hi, zero), hn::Div(lo, hi)));
  a = hn::IfThenElse(hn::Gt(ay, ax), hn::Sub(hn::Set(d, 1.57079632679489661923f), a), a);
  a = hn::IfThenElse(hn::Lt(x, zero), hn::Sub(hn::Set(d, 3.14159265358979323846f), a), a);
  return hn::CopySign(a, y);
}

/// The surface at h, a point the ray found on the sphere (centre c, radius r): the unit
/// outward normal n = normalize(h - c) (shading and geometric), the point reprojected onto the
/// sphere c + r n, its uv (u = 0.5 + atan2(n.y, n.x) / 2pi, v = 0.5 + asin(n.z) / pi), and the
/// error bound of the point for ray offsets: 2 gamma7 (|c|_1 + r), which covers the
/// reprojection and the quadratic's sign of |o - c|^2 - r^2 for rays leaving it
/// (docs/design.md).
template <class D, class V = hn::Vec<D>>
HWY_INLINE void SphereSurfaceLanes(D d, V cx, V cy, V cz, V r, V hx, V hy, V hz, V& px, V& py, V& pz, V& nx, V& ny,
                                   V& nz, V& u, V& v, V& err) {
  const V one = hn::Set(d, 1.0f), half = hn::Set(d, 0.5f);
  const V fx = hn::Sub(hx, cx), fy = hn::Sub(hy, cy), fz = hn::Sub(hz, cz);
  const V len = hn::Sqrt(hn::Add(hn::Add(hn::Mul(fx, fx), hn::Mul(fy, fy)), hn::Mul(fz, fz)));
  // A degenerate hit at the centre (never from a ray on a sphere of positive radius) gets +z.
  const auto ok = hn::Gt(len, hn::Zero(d));
  const V inv = hn::Div(one, len);
  nx = hn::IfThenElseZero(ok, hn::Mul(fx, inv));
  ny = hn::IfThenElseZero(ok, hn::Mul(fy, inv));
  nz = hn::IfThenElse(ok, hn::Mul(fz, inv), one);
  px = hn::Add(cx, hn::Mul(r, nx));
  py = hn::Add(cy, hn::Mul(r, ny));
  pz = hn::Add(cz, hn::Mul(r, nz));
  u = hn::Add(half, hn::Mul(Atan2Lanes(d, ny, nx), hn::Set(d, 0.15915494309189533577f)));
  v = hn::Add(half, hn::Mul(hn::Asin(d, hn::Min(hn::Max(nz, hn::Neg(one)), one)), hn::Set(d, 0.31830988618379067154f)));
  constexpr float kU = 0x1p-24f;
  constexpr float kGamma7 = 7 * kU / (1 - 7 * kU);
  const V extent = hn::Add(hn::Add(hn::Add(hn::Abs(cx), hn::Abs(cy)), hn::Abs(cz)), r);
  err = hn::Mul(hn::Set(d, 2 * kGamma7), extent);
}

/// A point y uniform by area on the sphere (centre c, radius r) from (u1, u2), and its unit
/// outward normal n: n = SquareToUniformSphere(u1, u2), y = c + r n (pdf 1 / (4 pi r^2)).
template <class D, class V = hn::Vec<D>>
HWY_INLINE void SphereLightPointLanes(D d, V cx, V cy, V cz, V r, V u1, V u2, V& yx, V& yy, V& yz, V& nx, V& ny,
                                      V& nz) {
  SquareToUniformSphere(d, u1, u2, nx, ny, nz);
  yx = hn::Add(cx, hn::Mul(r, nx));
  yy = hn::Add(cy, hn::Mul(r, ny));
  yz = hn::Add(cz, hn::Mul(r, nz));
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_KERNELS_SPHERE_LANES_INL_H_
