#include "kernels/resolve_hits.h"

#include "core/parallel.h"
#include "kernels/resolve_lanes.h"

namespace wf {

void ResolveHits(const SceneTables& tables, RayQueue* q) {
  ParallelChunks(q->size, kResolveChunk, [&](size_t b, size_t e) {
    ResolveLanes(tables.triangles, tables.spheres.isSphere, b, e, q);
    if (tables.fixedRayOffset > 0)
      for (size_t i = b; i < e; ++i) q->pError[i] = tables.fixedRayOffset;
  });
}

}  // namespace wf
