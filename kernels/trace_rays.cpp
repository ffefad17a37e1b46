#include "kernels/trace_rays.h"

#include <atomic>

#include "core/parallel.h"
#include "kernels/shadow_results.h"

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
    AddUnoccluded(*s, b, e, slots);
  });
  return active.load();
}

}  // namespace wf
