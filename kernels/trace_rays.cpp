#include "kernels/trace_rays.h"

#include <atomic>
#include <bit>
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
      // Embree marks a blocked segment with tfar = -inf. Whether a ray is blocked is a coin
      // toss to the branch predictor, so blocked (and inactive) rays add +0 instead of
      // skipping: the sums are non-negative, and s + 0 == s bit for bit.
      // (A mask, not ?:, which GCC turns back into a branch.)
      const uint32_t keep = 0u - uint32_t(s->tfar[i] >= 0.0f);
      auto masked = [keep](float c) { return std::bit_cast<float>(std::bit_cast<uint32_t>(c) & keep); };
      const uint32_t k = s->slot[i];
      slots->radianceR[k] += masked(s->contribR[i]);
      slots->radianceG[k] += masked(s->contribG[i]);
      slots->radianceB[k] += masked(s->contribB[i]);
    }
  });
  return active.load();
}

}  // namespace wf
