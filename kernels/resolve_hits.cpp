#include "kernels/resolve_hits.h"

#include <memory>

#include "core/parallel.h"
#include "kernels/intersect.h"
#include "kernels/resolve_lanes.h"

namespace wf {

void ResolveHits(const SceneTables& tables, RayQueue* q) {
  ParallelChunks(q->size, kResolveChunk, [&](size_t b, size_t e) {
    thread_local std::unique_ptr<ResolveLaneBuffers> buffers(new ResolveLaneBuffers);
    ResolveLaneBuffers& lb = *buffers;
    // Per hit, through its mesh's index buffer: the triangle's vertices (and normals).
    const size_t padded = RoundUpToLanes(e - b);
    // Normals in a second pass over the hits that have them, listed without a branch: after a
    // bounce, hits on meshes with and without normals alternate at random, and a branch per hit
    // would often guess wrong.
    struct WithNormals {
      uint32_t lane;        // the hit's lane in the buffers
      const uint32_t* tri;  // its triangle's vertex indices
      const Vec3* normals;  // its mesh's vertex normals
    } withNormals[kResolveChunk];
    size_t normalCount = 0;
    for (size_t j = 0; j < padded; ++j) {
      const size_t i = b + j;
      const uint32_t g = i < e ? q->geomId[i] : RayTracer::kInvalidId;
      lb.hasNormals[j] = 0;
      if (g == RayTracer::kInvalidId) {
        for (auto& c : lb.p) c[j] = 0.0f;  // a finite stand-in; the result is not stored
        continue;
      }
      const MeshView& m = tables.meshes[g];
      const uint32_t* tri = m.indices + 3 * size_t(q->primId[i]);
      for (int v = 0; v < 3; ++v) {
        const Vec3 pv = m.positions[tri[v]];
        lb.p[3 * v][j] = pv.x;
        lb.p[3 * v + 1][j] = pv.y;
        lb.p[3 * v + 2][j] = pv.z;
      }
      const uint32_t has = m.normals != nullptr;
      lb.hasNormals[j] = has;
      withNormals[normalCount] = {uint32_t(j), tri, m.normals};
      normalCount += has;
    }
    for (size_t k = 0; k < normalCount; ++k) {
      const auto [j, tri, normals] = withNormals[k];
      for (int v = 0; v < 3; ++v) {
        const Vec3 nv = normals[tri[v]];
        lb.n[3 * v][j] = nv.x;
        lb.n[3 * v + 1][j] = nv.y;
        lb.n[3 * v + 2][j] = nv.z;
      }
    }
    ResolveLanes(lb, e - b, b, q);
    if (tables.fixedRayOffset > 0)
      for (size_t i = b; i < e; ++i) q->pError[i] = tables.fixedRayOffset;
  });
}

}  // namespace wf
