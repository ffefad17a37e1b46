#include "kernels/emitter_hits.h"

#include "core/parallel.h"
#include "kernels/intersect.h"
#include "kernels/queue_access.h"
#include "kernels/sample_lights.h"

namespace wf {

void AddEmitterHits(const SceneTables& t, const RayQueue& q, EmissionWeight weight, SampleSlots* slots) {
  if (t.meshes.empty()) return;  // nothing to hit
  ParallelChunks(q.size, kChunkSize, [&](size_t b, size_t e) {
    // The hits on emitters first, listed without a branch per hit (after a bounce, which hits
    // land on a light is a coin toss to the predictor), then their emission.
    uint32_t onEmitter[kChunkSize];
    size_t count = 0;
    for (size_t i = b; i < e; ++i) {
      const uint32_t g = q.geomId[i];
      const bool hit = g != RayTracer::kInvalidId;
      onEmitter[count] = uint32_t(i);
      count += hit & (t.meshes[hit ? g : 0].emitter >= 0);
    }
    for (size_t h = 0; h < count; ++h) {
      const size_t i = onEmitter[h];
      const EmitterView& em = t.emitters[size_t(t.meshes[q.geomId[i]].emitter)];
      const float cosLight = -Dot(ShadingNormal(q, i), RayDirection(q, i));
      if (!(cosLight > 0)) continue;  // the back of a one-sided emitter
      const bool direct = q.depth[i] == 0 || (q.prevFlags[i] & kPrevDelta);
      float w = 1.0f;
      if (!direct) {
        if (weight == EmissionWeight::kAfterDelta) continue;
        if (weight == EmissionWeight::kBalance) {
          const float pdfLight = AreaLightPdf(t, em, q.tfar[i], cosLight);
          const float pdfBsdf = q.prevPdf[i];
          w = pdfBsdf + pdfLight > 0 ? pdfBsdf / (pdfBsdf + pdfLight) : 0.0f;
        }
      }
      const uint32_t k = q.slot[i];
      const Color3 c = Color3(q.betaR[i], q.betaG[i], q.betaB[i]) * em.radiance * w;
      slots->radianceR[k] += c.r;
      slots->radianceG[k] += c.g;
      slots->radianceB[k] += c.b;
    }
  });
}

}  // namespace wf
