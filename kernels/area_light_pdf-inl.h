// Per-target helper (Highway -inl.h, per-target include guard): the solid-angle pdf with which
// light sampling picks a point of an area emitter, one formula for light sampling
// (kernels/sample_lights.cpp) and the emitter hits' MIS weights (kernels/emitter_hits.cpp), so
// both weights use the same number.
#if defined(WF_KERNELS_AREA_LIGHT_PDF_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_KERNELS_AREA_LIGHT_PDF_INL_H_
#undef WF_KERNELS_AREA_LIGHT_PDF_INL_H_
#else
#define WF_KERNELS_AREA_LIGHT_PDF_INL_H_
#endif

#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// pick * (1 / area) * dist^2 / cosLight per lane, as ((pick dist) dist) / (area cosLight),
/// for a point at distance `dist` seen under `cosLight` on an emitter of total area `area`
/// (`pick`: the emitter's choice probability); 0 where the light faces away (cosLight <= 0:
/// emitters are one-sided).
template <class D, class V = hn::Vec<D>>
HWY_INLINE V AreaLightPdfLanes(D d, V pick, V dist, V area, V cosLight) {
  return hn::IfThenElseZero(hn::Gt(cosLight, hn::Zero(d)),
                            hn::Div(hn::Mul(hn::Mul(pick, dist), dist), hn::Mul(area, cosLight)));
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_KERNELS_AREA_LIGHT_PDF_INL_H_
