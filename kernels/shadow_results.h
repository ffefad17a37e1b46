#pragma once
// The SIMD pass after occlusion tracing: each unoccluded shadow ray adds its carried
// contribution to its sample's radiance. A shadow queue's slots strictly increase (at most one
// shadow ray per path, in the ray queue's order, which compaction keeps), so they reach the
// slot columns as BSDF entries reach the queue (kernels/entry_access-inl.h): runs, windows, or
// gathers and scalar stores.

#include <cstddef>
#include <cstdint>

#include "kernels/queues.h"

namespace wf {

/// For entries [begin, end) of s after Embree's occlusion call (tfar = -inf where blocked):
/// adds the contribution of every unoccluded one to slots' radiance. Blocked and inactive
/// entries add +0 (a sum s + 0 is s bit for bit: the sums are non-negative).
void AddUnoccluded(const ShadowQueue& s, size_t begin, size_t end, SampleSlots* slots);

}  // namespace wf
