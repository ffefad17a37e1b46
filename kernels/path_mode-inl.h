// Per-target helpers (Highway -inl.h, per-target include guard): the path mode's bounce rules
// (kernels/path_mode.h) on lanes of vertex depths, for the kernels that decide which paths
// still scatter (classify-hits, light sampling) or go on (continue-paths).
#if defined(WF_KERNELS_PATH_MODE_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_KERNELS_PATH_MODE_INL_H_
#undef WF_KERNELS_PATH_MODE_INL_H_
#else
#define WF_KERNELS_PATH_MODE_INL_H_
#endif

#include <cstdint>

#include "hwy/highway.h"
#include "kernels/path_mode.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// BouncesLeft per lane (PathMode::maxDepth, -1 for no cap): the vertex at `depth` may still
/// scatter (sample lights, continue).
template <class DU>
HWY_INLINE hn::Mask<DU> BouncesLeftLanes(DU du, int maxDepth, hn::Vec<DU> depth) {
  if (maxDepth < 0) return hn::FirstN(du, hn::Lanes(du));
  return hn::Lt(depth, hn::Set(du, uint32_t(maxDepth)));
}

/// Per lane, whether a path leaving the vertex at `depth` has anything to gain from its next
/// hit: scattering there, or emission that the integrator counts (for kAfterDelta only after
/// a delta vertex, read from `flags`, the lanes' kPrevDelta flags, only then).
template <class DU>
HWY_INLINE hn::Mask<DU> NextHitCountsLanes(DU du, const PathMode& mode, hn::Vec<DU> depth, const uint32_t* flags) {
  const auto all = hn::FirstN(du, hn::Lanes(du));
  if (mode.maxDepth < 0) return all;
  if (mode.emittersToHit && mode.emission != EmissionWeight::kAfterDelta) return all;
  const auto scatters = hn::Lt(hn::Add(depth, hn::Set(du, 1u)), hn::Set(du, uint32_t(mode.maxDepth)));
  if (!mode.emittersToHit) return scatters;
  const auto delta = hn::Ne(hn::And(hn::LoadU(du, flags), hn::Set(du, kPrevDelta)), hn::Zero(du));
  return hn::Or(scatters, delta);
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_KERNELS_PATH_MODE_INL_H_
