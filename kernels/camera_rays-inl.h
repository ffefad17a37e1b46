// Camera ray maths, written once over a Highway descriptor D: the wavefront kernel runs it on
// full vectors, the scalar reference (tests, single rays) on a one-lane tag.
// Per-target include guard, as Highway's *-inl.h headers do.
#if defined(WF_KERNELS_CAMERA_RAYS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_KERNELS_CAMERA_RAYS_INL_H_
#undef WF_KERNELS_CAMERA_RAYS_INL_H_
#else
#define WF_KERNELS_CAMERA_RAYS_INL_H_
#endif

#include "hwy/contrib/math/math-inl.h"
#include "hwy/highway.h"
#include "core/simd_math-inl.h"
#include "scene/camera.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// World-space camera rays for lanes of film positions (pixels, full image) and lens samples
/// in [0,1)^2. Outputs unit directions and the [tnear, tfar] range of Nori's clip planes.
template <class D, class V = hn::Vec<D>>
HWY_INLINE void CameraRayLanes(D d, const CameraModel& cam, V filmX, V filmY, V lensU, V lensV,
                               V& ox, V& oy, V& oz, V& dx, V& dy, V& dz, V& tnear, V& tfar) {
  const V one = hn::Set(d, 1.0f), two = hn::Set(d, 2.0f), zero = hn::Zero(d);
  // Direction through the film point in camera space (Nori's inverse cameraToSample).
  const V sx = hn::Mul(filmX, hn::Set(d, 1.0f / float(cam.width)));
  const V sy = hn::Mul(filmY, hn::Set(d, 1.0f / float(cam.height)));
  V cx = hn::Mul(hn::NegMulAdd(two, sx, one), hn::Set(d, cam.tanHalfFov));
  V cy = hn::Mul(hn::NegMulAdd(two, sy, one), hn::Set(d, cam.tanHalfFov / cam.aspect));
  const V invLen = hn::Div(one, hn::Sqrt(hn::MulAdd(cx, cx, hn::MulAdd(cy, cy, one))));
  cx = hn::Mul(cx, invLen);
  cy = hn::Mul(cy, invLen);
  V cz = invLen;
  V lx = zero, ly = zero;
  if (cam.apertureRadius > 0) {
    // Thin lens: a uniform point on the aperture disk, aimed at the point of the focal plane
    // that the pinhole ray reaches.
    const V r = hn::Mul(hn::Set(d, cam.apertureRadius), hn::Sqrt(lensU));
    const V phi = hn::Mul(lensV, hn::Set(d, 2.0f * 3.14159265358979323846f));
    V sinPhi, cosPhi;
    MathSinCos(d, phi, sinPhi, cosPhi);
    lx = hn::Mul(r, cosPhi);
    ly = hn::Mul(r, sinPhi);
    const V ft = hn::Div(hn::Set(d, cam.focalDistance), cz);
    const V fx = hn::Sub(hn::Mul(cx, ft), lx), fy = hn::Sub(hn::Mul(cy, ft), ly);
    const V fz = hn::Set(d, cam.focalDistance);
    const V il = hn::Div(one, hn::Sqrt(hn::MulAdd(fx, fx, hn::MulAdd(fy, fy, hn::Mul(fz, fz)))));
    cx = hn::Mul(fx, il);
    cy = hn::Mul(fy, il);
    cz = hn::Mul(fz, il);
  }
  const V invZ = hn::Div(one, cz);
  const auto& m = cam.toWorld;
  auto row = [&](int r, V a, V b, V c) {
    return hn::MulAdd(hn::Set(d, m[r][0]), a, hn::MulAdd(hn::Set(d, m[r][1]), b, hn::Mul(hn::Set(d, m[r][2]), c)));
  };
  ox = hn::Add(row(0, lx, ly, zero), hn::Set(d, m[0][3]));
  oy = hn::Add(row(1, lx, ly, zero), hn::Set(d, m[1][3]));
  oz = hn::Add(row(2, lx, ly, zero), hn::Set(d, m[2][3]));
  dx = row(0, cx, cy, cz);
  dy = row(1, cx, cy, cz);
  dz = row(2, cx, cy, cz);
  // A scaled toWorld stretches the direction: renormalise and stretch the clip range with it.
  const V len = hn::Sqrt(hn::MulAdd(dx, dx, hn::MulAdd(dy, dy, hn::Mul(dz, dz))));
  const V il = hn::Div(one, len);
  dx = hn::Mul(dx, il);
  dy = hn::Mul(dy, il);
  dz = hn::Mul(dz, il);
  tnear = hn::Mul(hn::Mul(hn::Set(d, cam.nearClip), invZ), len);
  tfar = hn::Mul(hn::Mul(hn::Set(d, cam.farClip), invZ), len);
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_KERNELS_CAMERA_RAYS_INL_H_
