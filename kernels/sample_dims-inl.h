// Per-target helpers (Highway -inl.h, per-target include guard): the random-number groups of
// kernels/sample_dims.h on lanes of vertex depths, for the kernels that key a chunk's numbers
// (the BSDF keys, light sampling, roulette).
#if defined(WF_KERNELS_SAMPLE_DIMS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_KERNELS_SAMPLE_DIMS_INL_H_
#undef WF_KERNELS_SAMPLE_DIMS_INL_H_
#else
#define WF_KERNELS_SAMPLE_DIMS_INL_H_
#endif

#include <cstdint>

#include "hwy/highway.h"
#include "kernels/sample_dims.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

static_assert(BsdfGroup(5) == BsdfGroup(0) + 2 * 5 && LightGroup(5) == LightGroup(0) + 2 * 5,
              "the lanes below write the groups as first + 2 depth");

/// BsdfGroup(depth) per lane.
template <class DU>
HWY_INLINE hn::Vec<DU> BsdfGroupLanes(DU du, hn::Vec<DU> depth) {
  return hn::Add(hn::Set(du, BsdfGroup(0)), hn::Add(depth, depth));
}

/// LightGroup(depth) per lane.
template <class DU>
HWY_INLINE hn::Vec<DU> LightGroupLanes(DU du, hn::Vec<DU> depth) {
  return hn::Add(hn::Set(du, LightGroup(0)), hn::Add(depth, depth));
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_KERNELS_SAMPLE_DIMS_INL_H_
