#pragma once
// Running Highway-generic maths on one lane of the static target: how the scalar APIs (warps,
// BSDFs, single camera rays) call the same code the SIMD kernels run.

#include "hwy/highway.h"

namespace wf::one_lane {

namespace hn = hwy::HWY_NAMESPACE;
/// The one-lane descriptor and vector type.
using D1 = hn::CappedTag<float, 1>;
using V1 = hn::Vec<D1>;

/// A scalar as a one-lane vector, and back.
inline V1 Lane(float v) { return hn::Set(D1(), v); }
inline float Get(V1 v) { return hn::GetLane(v); }

}  // namespace wf::one_lane
