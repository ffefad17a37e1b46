#pragma once
// The light-sampling stage on SIMD lanes, in three passes over a chunk: the random-number
// keys; the choice per entry (which emitter, which of its triangles) into LightLaneBuffers;
// then the geometry (points, normals, distances, pdfs, offsets), gathering the chosen
// records and the emission from the light table.

#include <cstddef>
#include <cstdint>

#include "kernels/queues.h"
#include "kernels/scene_tables.h"

namespace wf {

/// Entries per SIMD pass.
inline constexpr size_t kLightChunk = 256;

/// Bits of LightLaneBuffers::flags and LightTable::flags.
inline constexpr uint32_t kLightActive = 1u;   ///< the entry samples a light
inline constexpr uint32_t kLightPoint = 2u;    ///< a point light at p0
inline constexpr uint32_t kLightNormals = 4u;  ///< the triangle has vertex normals n0..n2
inline constexpr uint32_t kLightSphere = 8u;   ///< a sphere: centre p0, radius p1.x (kernels/sphere_lanes.h)

/// Per entry, what the choice pass chose: the light and its record (LightTable), and the
/// samples left for the point on it.
struct LightLaneBuffers {
  alignas(64) float u1[kLightChunk], u2[kLightChunk];  ///< u1 after the triangle choice's reuse
  alignas(64) uint32_t emitter[kLightChunk];           ///< emitter index (0 when inactive)
  alignas(64) uint32_t record[kLightChunk];            ///< record index (0 when inactive)
  alignas(64) uint32_t flags[kLightChunk];             ///< kLightActive | the emitter's flags
};

/// For lanes [0, RoundUpToLanes(n)) of entries [base, base + n) of q: whether the entry
/// samples a light (it hit a surface, bounces are left below maxDepth (-1: no cap), its BSDF is
/// not delta), which emitter u0 picks (uniformly among `emitters`), the flags and the
/// emitter's first record, into b; for an area light also its triangle (record += its index,
/// chosen by b's u1 as DiscretePdf::SampleReuse, which rewrites u1). Lanes past n are inactive.
void LightChoiceLanes(const RayQueue& q, size_t base, size_t n, const float* u0, const SceneTables& t,
                      int maxDepth, LightLaneBuffers* b);

/// The random-number keys of the light samples of entries [base, base + n) of q, for lanes
/// [0, RoundUpToLanes(n)): the path's pixel and sample, and LightGroup of its depth. Lanes
/// past n get the columns' padding (keys of numbers nobody uses).
void LightRngKeyLanes(const RayQueue& q, size_t base, size_t n, uint32_t* pixel, uint32_t* sample,
                      uint32_t* group);

/// Finishes the shadow rays of entries [base, base + n) of q (n <= kLightChunk, buffers
/// indexed from 0) into the same entries of s, as SampleLights documents: gathers each lane's
/// record and emitter values from `lights`, then the geometry on full vectors.
void LightLanes(const LightLaneBuffers& b, size_t n, const LightTable& lights, float emitterPickPdf,
                const RayQueue& q, size_t base, ShadowQueue* s);

}  // namespace wf
