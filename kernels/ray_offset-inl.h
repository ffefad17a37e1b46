// Error-bounded ray origins (kernels/ray_offset.h) on SIMD lanes: the same operations in the
// same order, so every lane equals the scalar OffsetRayOrigin bit for bit.
// Per-target include guard, as Highway's *-inl.h headers do.
#if defined(WF_KERNELS_RAY_OFFSET_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_KERNELS_RAY_OFFSET_INL_H_
#undef WF_KERNELS_RAY_OFFSET_INL_H_
#else
#define WF_KERNELS_RAY_OFFSET_INL_H_
#endif

#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// NextFloatUp / NextFloatDown of kernels/ray_offset.h, per lane: v moved one float towards
/// +inf where `up`, towards -inf where `down`, unchanged elsewhere.
template <class D, class V = hn::Vec<D>, class M = hn::Mask<D>>
HWY_INLINE V StepFloat(D d, V v, M up, M down) {
  const hn::RebindToUnsigned<D> du;
  const V zero = hn::Zero(d);
  const auto one = hn::Set(du, 1u);
  // Up: -0 counts as +0; bits grow for v >= 0 and shrink for negatives; +inf stays.
  const V vu = hn::IfThenElse(hn::Eq(v, zero), zero, v);
  const auto bu = hn::BitCast(du, vu);
  V upV = hn::BitCast(d, hn::IfThenElse(hn::RebindMask(du, hn::Ge(vu, zero)), hn::Add(bu, one), hn::Sub(bu, one)));
  upV = hn::IfThenElse(hn::Eq(v, hn::Set(d, HUGE_VALF)), v, upV);
  // Down: +0 counts as -0; bits grow for v <= 0 and shrink for positives; -inf stays.
  const V vd = hn::IfThenElse(hn::Eq(v, zero), hn::Set(d, -0.0f), v);
  const auto bd = hn::BitCast(du, vd);
  V downV = hn::BitCast(d, hn::IfThenElse(hn::RebindMask(du, hn::Le(vd, zero)), hn::Add(bd, one), hn::Sub(bd, one)));
  downV = hn::IfThenElse(hn::Eq(v, hn::Set(d, -HUGE_VALF)), v, downV);
  return hn::IfThenElse(up, upV, hn::IfThenElse(down, downV, v));
}

/// OffsetRayOrigin(p, ng, err, dir) per lane.
template <class D, class V = hn::Vec<D>>
HWY_INLINE void OffsetRayOriginLanes(D d, V px, V py, V pz, V nx, V ny, V nz, V err, V dx, V dy, V dz, V& ox, V& oy,
                                     V& oz) {
  const V zero = hn::Zero(d);
  const V dot = hn::Add(hn::Add(hn::Mul(nx, dx), hn::Mul(ny, dy)), hn::Mul(nz, dz));
  const V off = hn::IfThenElse(hn::Ge(dot, zero), err, hn::Neg(err));
  const V ex = hn::Mul(nx, off), ey = hn::Mul(ny, off), ez = hn::Mul(nz, off);
  ox = StepFloat(d, hn::Add(px, ex), hn::Gt(ex, zero), hn::Lt(ex, zero));
  oy = StepFloat(d, hn::Add(py, ey), hn::Gt(ey, zero), hn::Lt(ey, zero));
  oz = StepFloat(d, hn::Add(pz, ez), hn::Gt(ez, zero), hn::Lt(ez, zero));
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_KERNELS_RAY_OFFSET_INL_H_
