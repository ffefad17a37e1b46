#include "kernels/sample_lights.h"

#include <algorithm>

#include "core/parallel.h"
#include "core/rng_simd.h"
#include "kernels/intersect.h"
#include "kernels/light_lanes.h"
#include "kernels/sample_dims.h"

namespace wf {

void SampleLights(const SceneTables& t, const RayQueue& q, const SampleSlots& slots, const PathMode& mode,
                  uint64_t seed, ShadowQueue* s) {
  const size_t nEmitters = t.emitters.size();
  // One point light (the common benchmark case) needs no random numbers: the choice of light
  // and the point on it are fixed. The numbers are keyed by pixel, sample and dimension, so
  // not drawing them changes no other value.
  const bool random = nEmitters > 1 || std::any_of(t.lights.flags.begin(), t.lights.flags.end(),
                                                   [](uint32_t f) { return !(f & kLightPoint); });
  ParallelChunks(q.size, kLightChunk, [&](size_t b, size_t e) {
    LightLaneBuffers lb;  // 5 KB: the choices per entry, not the vertices
    float u0[kLightChunk];
    if (random) {
      // The chunk's random numbers in one SIMD call (entries that need none draw them too).
      uint32_t pixel[kLightChunk], sample[kLightChunk], group[kLightChunk];
      for (size_t i = b; i < e; ++i) {
        const uint32_t k = q.slot[i];
        pixel[i - b] = slots.pixel[k];
        sample[i - b] = slots.sample[k];
        group[i - b] = LightGroup(q.depth[i]);
      }
      Uniform4Batch(seed, pixel, sample, group, e - b, u0, lb.u1, lb.u2, nullptr);
    } else {
      std::fill_n(u0, e - b, 0.0f);
      std::fill_n(lb.u1, e - b, 0.0f);
      std::fill_n(lb.u2, e - b, 0.0f);
    }
    // Per entry, which light (or none), then which of its records (an area light's triangle,
    // u1 reused for the point on it): two short loops of independent lookups whose cache
    // misses overlap. The lanes gather the records.
    const LightTable& lights = t.lights;
    for (size_t i = b; i < e; ++i) {
      const size_t j = i - b;
      const uint32_t g = q.geomId[i];
      lb.flags[j] = 0;
      lb.emitter[j] = 0;
      if (g == RayTracer::kInvalidId || nEmitters == 0 || !BouncesLeft(mode, q.depth[i]) ||
          IsDeltaBsdf(BsdfType(t.meshBsdfType[g])))
        continue;
      const uint32_t em = uint32_t(std::min(size_t(u0[j] * float(nEmitters)), nEmitters - 1));
      lb.emitter[j] = em;
      lb.flags[j] = kLightActive | lights.flags[em];
    }
    for (size_t j = 0; j < e - b; ++j) {
      const uint32_t em = lb.emitter[j];
      lb.record[j] = lights.first[em];
      if ((lb.flags[j] & (kLightActive | kLightPoint)) == kLightActive)
        lb.record[j] += uint32_t(t.emitters[em].triangles->SampleReuse(lb.u1[j]));
    }
    // Whole vectors: padding lanes sample nothing.
    for (size_t j = e - b; j < RoundUpToLanes(e - b); ++j) {
      lb.flags[j] = 0;
      lb.emitter[j] = 0;
      lb.record[j] = 0;
      lb.u1[j] = lb.u2[j] = 0.0f;
    }
    LightLanes(lb, e - b, lights, t.emitterPickPdf, q, b, s);
  });
  s->size = q.size;
}

}  // namespace wf
