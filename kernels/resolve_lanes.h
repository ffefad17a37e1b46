#pragma once
// The SIMD pass of hit resolution: the scalar pass fetches each hit's triangle (vertices and,
// where the mesh has them, vertex normals) through its mesh's index buffer; this pass computes
// hit points, normals and error bounds on whole vectors, with the scalar formulas' operations in
// their order (kernels/ray_offset.h, core/vec.h), so the results are the same bit for bit.

#include <cstddef>
#include <cstdint>

#include "kernels/queues.h"

namespace wf {

/// Entries per SIMD pass.
inline constexpr size_t kResolveChunk = 256;

struct ResolveLaneBuffers {
  alignas(64) float p[9][kResolveChunk];  ///< vertices p0, p1, p2 (x, y, z each)
  alignas(64) float n[9][kResolveChunk];  ///< their normals (when hasNormals)
  alignas(64) uint32_t hasNormals[kResolveChunk];
};

/// Resolves entries [base, base + n) of q (all hits; n <= kResolveChunk, buffers from 0).
void ResolveLanes(const ResolveLaneBuffers& b, size_t n, size_t base, RayQueue* q);

}  // namespace wf
