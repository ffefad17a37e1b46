#include "kernels/resolve_hits.h"

#include "core/parallel.h"
#include "kernels/intersect.h"
#include "kernels/ray_offset.h"

namespace wf {

void ResolveHits(const SceneTables& tables, RayQueue* q) {
  ParallelChunks(q->size, kChunkSize, [&](size_t b, size_t e) {
    for (size_t i = b; i < e; ++i) {
      const uint32_t g = q->geomId[i];
      if (g == RayTracer::kInvalidId) continue;
      const MeshView& m = tables.meshes[g];
      const uint32_t* tri = m.indices + 3 * size_t(q->primId[i]);
      const Vec3 p0 = m.positions[tri[0]], p1 = m.positions[tri[1]], p2 = m.positions[tri[2]];
      // Embree's barycentrics: p = (1 - u - v) p0 + u p1 + v p2.
      const float b1 = q->u[i], b2 = q->v[i], b0 = 1.0f - b1 - b2;
      const Vec3 p = p0 * b0 + p1 * b1 + p2 * b2;
      Vec3 ng = Cross(p1 - p0, p2 - p0);
      const float ngLen = Length(ng);
      // Degenerate (sliver) triangles Embree still reports get the ray's reverse as normal,
      // which keeps every later computation finite.
      ng = ngLen > 0 ? ng / ngLen : Vec3{-q->dirX[i], -q->dirY[i], -q->dirZ[i]};
      Vec3 ns = ng;
      if (m.normals) {
        const Vec3 n = m.normals[tri[0]] * b0 + m.normals[tri[1]] * b1 + m.normals[tri[2]] * b2;
        const float len = Length(n);
        if (len > 0 && std::isfinite(len)) ns = n / len;
      }
      q->orgX[i] = p.x;
      q->orgY[i] = p.y;
      q->orgZ[i] = p.z;
      q->ngX[i] = ng.x;
      q->ngY[i] = ng.y;
      q->ngZ[i] = ng.z;
      q->nsX[i] = ns.x;
      q->nsY[i] = ns.y;
      q->nsZ[i] = ns.z;
      q->pError[i] = HitPointError(p0, p1, p2, b0, b1, b2, ng);
    }
  });
}

}  // namespace wf
