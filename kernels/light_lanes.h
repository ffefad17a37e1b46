#pragma once
// Lane buffers of the light-sampling stage: what the scalar pass looks up per entry (which
// emitter, which triangle and its vertices, the emitted radiance), for the SIMD pass that does
// the geometry (points, normals, distances, pdfs, offsets) on full vectors.

#include <cstddef>
#include <cstdint>

#include "kernels/queues.h"

namespace wf {

/// Entries per SIMD pass (the buffers are 37 KB).
inline constexpr size_t kLightChunk = 256;

/// Bits of LightLaneBuffers::flags.
inline constexpr uint32_t kLightActive = 1u;   ///< the entry samples a light
inline constexpr uint32_t kLightPoint = 2u;    ///< a point light at p0
inline constexpr uint32_t kLightNormals = 4u;  ///< the triangle has vertex normals n0..n2

struct LightLaneBuffers {
  alignas(64) float u1[kLightChunk], u2[kLightChunk];  ///< u1 after the triangle choice's reuse
  alignas(64) float p[9][kLightChunk];                 ///< triangle vertices p0, p1, p2 (x, y, z each)
  alignas(64) float n[9][kLightChunk];                 ///< their normals (when kLightNormals)
  alignas(64) float le[3][kLightChunk];                ///< area: radiance; point: intensity
  alignas(64) float area[kLightChunk];                 ///< area: the emitter's total area
  alignas(64) uint32_t flags[kLightChunk];
};

/// Finishes the shadow rays of entries [base, base + n) of q (n <= kLightChunk, buffers
/// indexed from 0) into the same entries of s, as SampleLights documents.
void LightLanes(const LightLaneBuffers& b, size_t n, float emitterPickPdf, const RayQueue& q, size_t base,
                ShadowQueue* s);

}  // namespace wf
