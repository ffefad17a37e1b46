#include "kernels/sample_lights.h"

#include <algorithm>

#include "core/parallel.h"
#include "core/sampler.h"
#include "kernels/sample_dims.h"
#include "kernels/intersect.h"
#include "kernels/light_lanes.h"
#include "kernels/sphere_lanes.h"

namespace wf {

void SampleLights(const SceneTables& t, const RayQueue& q, const PathMode& mode, const Sampler& sampler,
                  ShadowQueue* s) {
  const size_t nEmitters = t.emitters.size();
  // One point light (the common benchmark case) needs no random numbers: the choice of light
  // and the point on it are fixed. The numbers are keyed by pixel, sample and dimension, so
  // not drawing them changes no other value.
  const bool random = nEmitters > 1 || std::any_of(t.lights.flags.begin(), t.lights.flags.end(),
                                                   [](uint32_t f) { return !(f & kLightPoint); });
  ParallelChunks(q.size, kLightChunk, [&](size_t b, size_t e) {
    LightLaneBuffers lb;  // 5 KB: the choices per entry, not the vertices
    alignas(64) float u0[kLightChunk];
    // Lanes past the chunk's entries, and every lane without random numbers, sample at 0.
    const size_t drawn = random ? e - b : 0;
    if (random) {
      // The chunk's random numbers in one SIMD call (entries that need none draw them too).
      alignas(64) uint32_t pixel[kLightChunk], sample[kLightChunk], group[kLightChunk];
      LightRngKeyLanes(q, b, e - b, pixel, sample, group);
      SampleBatch(sampler, kLightLayout, pixel, sample, group, e - b, u0, lb.u1, lb.u2, nullptr);
    }
    for (size_t j = drawn; j < RoundUpToLanes(e - b); ++j) u0[j] = lb.u1[j] = lb.u2[j] = 0.0f;
    // Per entry on lanes: which light (or none) and, for an area light, which of its
    // triangles (u1 reused for the point on it). Then the lanes gather the records.
    LightChoiceLanes(q, b, e - b, u0, t, mode.maxDepth, &lb);
    LightLanes(lb, e - b, t.lights, t.emitterPickPdf, q, b, s);
    if (t.lights.sphereLights) SphereLightLanes(lb, e - b, t.lights, t.emitterPickPdf, q, b, s);
  });
  s->size = q.size;
}

}  // namespace wf
