#pragma once
// Stages: closest-hit tracing of a RayQueue and occlusion tracing of a ShadowQueue, in
// parallel chunks over Embree's batched calls. A shadow ray that reaches its end adds its
// carried contribution to its sample (each sample has at most one shadow ray per bounce).

#include <cstdint>

#include "kernels/intersect.h"
#include "kernels/queues.h"

namespace wf {

/// Entries per Embree call: large enough for the stream API to form packets, small enough to
/// spread over the cores.
inline constexpr size_t kTraceChunk = 1024;

/// Closest hits for q[0, q.size).
void TraceClosestHits(const RayTracer& tracer, Coherence coherence, RayQueue* q);

/// Occlusion for shadows[0, size); unoccluded rays add their contribution to slots' radiance.
/// Inactive entries (tnear > tfar) are skipped. Returns the number of active rays traced.
uint64_t TraceShadowRays(const RayTracer& tracer, Coherence coherence, ShadowQueue* shadows,
                         SampleSlots* slots);

}  // namespace wf
