#include "kernels/trace_rays.h"

#include <atomic>
#include <cmath>

#include "core/parallel.h"

namespace wf {

void TraceClosestHits(const RayTracer& tracer, Coherence coherence, RayQueue* q) {
  ParallelChunks(q->size, kTraceChunk,
                 [&](size_t b, size_t e) { tracer.Intersect(*q, b, e, coherence); });
}

uint64_t TraceShadowRays(const RayTracer& tracer, Coherence coherence, ShadowQueue* s,
                         SampleSlots* slots) {
  std::atomic<uint64_t> active{0};
  ParallelChunks(s->size, kTraceChunk, [&](size_t b, size_t e) {
    uint64_t n = 0;
    for (size_t i = b; i < e; ++i) n += s->tnear[i] <= s->tfar[i];
    active.fetch_add(n, std::memory_order_relaxed);
    tracer.Occluded(*s, b, e, coherence);
    for (size_t i = b; i < e; ++i) {
      // Embree marks a blocked segment with tfar = -inf.
      if (!(s->tfar[i] >= 0.0f)) continue;
      const uint32_t k = s->slot[i];
      slots->radianceR[k] += s->contribR[i];
      slots->radianceG[k] += s->contribG[i];
      slots->radianceB[k] += s->contribB[i];
    }
  });
  return active.load();
}

}  // namespace wf
