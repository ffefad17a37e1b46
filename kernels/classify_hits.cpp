#include "kernels/classify_hits.h"

#include "core/compaction.h"
#include "kernels/intersect.h"

namespace wf {

void ClassifyHits(const SceneTables& t, const RayQueue& q, const std::array<bool, kBsdfTypeCount>& present,
                  const PathMode& mode, BsdfQueues* out) {
  for (int type = 0; type < kBsdfTypeCount; ++type) {
    out->size[size_t(type)] = 0;
    if (!present[size_t(type)]) continue;
    uint32_t* dst = out->entries[size_t(type)].data();
    out->size[size_t(type)] = CompactStable(
        q.size,
        [&](size_t i) {
          const uint32_t g = q.geomId[i];
          return g != RayTracer::kInvalidId && BouncesLeft(mode, q.depth[i]) &&
                 int(t.bsdfs[size_t(t.meshes[g].bsdf)].type) == type;
        },
        [&](size_t i, size_t j) { dst[j] = uint32_t(i); });
  }
}

}  // namespace wf
