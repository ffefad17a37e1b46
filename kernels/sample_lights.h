#pragma once
// Stage: light sampling for next-event estimation. At every hit whose BSDF is not a delta, pick
// one emitter uniformly (Nori), then a point on it uniformly by area (triangle by area with
// sample reuse, then uniform barycentrics), or the point light's position. The result is an
// unfinished shadow ray per entry: direction, length, Le / pdf and the solid-angle pdf, which
// the BSDF kernel completes (or deactivates).
// On SIMD lanes, in three passes over a chunk: the random-number keys; the choice per entry
// (which emitter, which of its triangles) into LightLaneBuffers; then the geometry (points,
// normals, distances, pdfs, offsets), gathering the chosen records and the emission from the
// light table, in the scalar formulas' operations and order (bit for bit). Sphere lights
// replace the lanes that chose one (kernels/sphere_lanes.h).

#include <cstddef>
#include <cstdint>

#include "core/sampler.h"
#include "kernels/path_mode.h"
#include "kernels/queues.h"
#include "kernels/scene_tables.h"

namespace wf {

/// Entries per SIMD pass.
inline constexpr size_t kLightChunk = 256;

/// Per entry, what the choice pass chose: the light and its record (LightTable), and the
/// samples left for the point on it.
struct LightLaneBuffers {
  alignas(64) float u1[kLightChunk], u2[kLightChunk];  ///< u1 after the triangle choice's reuse
  alignas(64) uint32_t emitter[kLightChunk];           ///< emitter index (0 when inactive)
  alignas(64) uint32_t record[kLightChunk];            ///< record index (0 when inactive)
  alignas(64) uint32_t flags[kLightChunk];             ///< kLightActive | the emitter's flags
};

/// For each entry of q: a shadow ray at the same index of `shadows` (shadows->size = q.size);
/// entries with no valid light sample (miss, delta BSDF, no bounces left, light facing away) are inactive
/// (tfar < tnear) with zero contribution. Random numbers: LightGroup(depth).
void SampleLights(const SceneTables& tables, const RayQueue& q, const PathMode& mode, const Sampler& sampler,
                  ShadowQueue* shadows);

/// The choice pass, for lanes [0, RoundUpToLanes(n)) of entries [base, base + n) of q: whether
/// the entry samples a light (it hit a surface, bounces are left below maxDepth (-1: no cap),
/// its BSDF is not delta), which emitter u0 picks (uniformly among `emitters`), the flags and
/// the emitter's first record, into b; for an area light also its triangle (record += its
/// index, chosen by b's u1 as DiscretePdf::SampleReuse, which rewrites u1). Lanes past n are
/// inactive.
void LightChoiceLanes(const RayQueue& q, size_t base, size_t n, const float* u0, const SceneTables& t,
                      int maxDepth, LightLaneBuffers* b);

/// Marks shadow ray j inactive: Embree skips it, TraceShadowRays adds nothing.
inline void DeactivateShadowRay(ShadowQueue& s, size_t j) {
  s.tnear[j] = 0.0f;
  s.tfar[j] = -1.0f;
  s.contribR[j] = s.contribG[j] = s.contribB[j] = 0.0f;
  s.lightPdf[j] = 0.0f;
}

}  // namespace wf
