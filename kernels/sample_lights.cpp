#include "kernels/sample_lights.h"

#include <algorithm>
#include <memory>

#include "core/parallel.h"
#include "core/rng_simd.h"
#include "kernels/intersect.h"
#include "kernels/light_lanes.h"
#include "kernels/sample_dims.h"

namespace wf {

void SampleLights(const SceneTables& t, const RayQueue& q, const SampleSlots& slots, const PathMode& mode,
                  uint64_t seed, ShadowQueue* s) {
  const size_t nEmitters = t.emitters.size();
  ParallelChunks(q.size, kLightChunk, [&](size_t b, size_t e) {
    thread_local std::unique_ptr<LightLaneBuffers> buffers(new LightLaneBuffers);
    LightLaneBuffers& lb = *buffers;
    // The chunk's random numbers in one SIMD call (entries that need none draw them too).
    uint32_t pixel[kLightChunk], sample[kLightChunk], group[kLightChunk];
    float u0[kLightChunk];
    for (size_t i = b; i < e; ++i) {
      const uint32_t k = q.slot[i];
      pixel[i - b] = slots.pixel[k];
      sample[i - b] = slots.sample[k];
      group[i - b] = LightGroup(q.depth[i]);
    }
    Uniform4Batch(seed, pixel, sample, group, e - b, u0, lb.u1, lb.u2, nullptr);
    // Per entry, which light (or none). Three passes rather than one: each is a short loop of
    // independent table lookups whose cache misses overlap, where one long loop body let only
    // a couple of entries' misses be in flight.
    uint32_t emitter[kLightChunk], triangle[kLightChunk];
    for (size_t i = b; i < e; ++i) {
      const size_t j = i - b;
      const uint32_t g = q.geomId[i];
      lb.flags[j] = 0;
      if (g == RayTracer::kInvalidId || nEmitters == 0 || !BouncesLeft(mode, q.depth[i]) ||
          IsDeltaBsdf(t.bsdfs[size_t(t.meshes[g].bsdf)].type))
        continue;
      emitter[j] = uint32_t(std::min(size_t(u0[j] * float(nEmitters)), nEmitters - 1));
      lb.flags[j] = kLightActive | (t.emitters[emitter[j]].type == EmitterType::kPoint ? kLightPoint : 0u);
    }
    // Which triangle of an area light (u1 is reused for the point on it).
    for (size_t j = 0; j < e - b; ++j)
      if ((lb.flags[j] & (kLightActive | kLightPoint)) == kLightActive)
        triangle[j] = uint32_t(t.emitters[emitter[j]].triangles->SampleReuse(lb.u1[j]));
    // The light's position or triangle vertices and its emission, for the SIMD pass.
    for (size_t j = 0; j < e - b; ++j) {
      if (!(lb.flags[j] & kLightActive)) continue;
      const EmitterView& em = t.emitters[emitter[j]];
      if (lb.flags[j] & kLightPoint) {
        for (int c = 0; c < 3; ++c) {
          lb.p[c][j] = em.position[c];
          lb.le[c][j] = em.intensity[c];
        }
        continue;
      }
      const MeshView& m = t.meshes[size_t(em.mesh)];
      const uint32_t* idx = m.indices + 3 * triangle[j];
      if (m.normals) lb.flags[j] |= kLightNormals;
      for (int v = 0; v < 3; ++v)
        for (int c = 0; c < 3; ++c) {
          lb.p[3 * v + c][j] = m.positions[idx[v]][c];
          lb.n[3 * v + c][j] = m.normals ? m.normals[idx[v]][c] : 0.0f;
        }
      for (int c = 0; c < 3; ++c) lb.le[c][j] = em.radiance[c];
      lb.area[j] = em.area;
    }
    // Whole vectors: padding lanes sample nothing.
    for (size_t j = e - b; j < RoundUpToLanes(e - b); ++j) lb.flags[j] = 0;
    LightLanes(lb, e - b, t.emitterPickPdf, q, b, s);
  });
  s->size = q.size;
}

}  // namespace wf
