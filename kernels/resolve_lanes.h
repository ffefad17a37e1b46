#pragma once
// Hit resolution on SIMD lanes: each hit's triangle read from the triangle records (on AVX-512
// sixteen records loaded whole and transposed; elsewhere one lane at a time), then hit points,
// normals and error bounds computed on whole vectors, with the scalar formulas' operations in
// their order (kernels/ray_offset.h, core/vec.h), so the results are the same bit for bit.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernels/queues.h"
#include "kernels/scene_tables.h"

namespace wf {

/// Entries per chunk of ResolveHits' parallel loop.
inline constexpr size_t kResolveChunk = 256;

/// Resolves entries [begin, end) of q (misses are left alone; capacity is a lane multiple).
/// `skip`: per geomID, non-zero for geometries that are not triangle meshes (analytic spheres,
/// resolved by their own stage), whose entries are left alone too; empty when there are none.
void ResolveLanes(const TriangleRecords& triangles, const std::vector<uint32_t>& skip, size_t begin, size_t end,
                  RayQueue* q);

}  // namespace wf
