#include "kernels/classify_hits.h"

#include <cstdint>

#include "kernels/intersect.h"

namespace wf {

void ClassifyHits(const SceneTables& t, const RayQueue& q, const std::array<bool, kBsdfTypeCount>& present,
                  const PathMode& mode, BsdfQueues* out) {
  // One pass over the queue, in entry order, appending each hit to its type's list (on the
  // calling thread: the scheduler runs one stream per thread). The type comes from the tables'
  // per-mesh type rather than two dependent loads per entry.
  std::array<uint32_t*, kBsdfTypeCount> dst{};
  std::array<size_t, kBsdfTypeCount> n{};
  for (size_t k = 0; k < size_t(kBsdfTypeCount); ++k) dst[k] = present[k] ? out->entries[k].data() : nullptr;
  for (size_t i = 0; i < q.size; ++i) {
    const uint32_t g = q.geomId[i];
    if (g == RayTracer::kInvalidId || !BouncesLeft(mode, q.depth[i])) continue;
    const size_t type = t.meshBsdfType[g];
    if (dst[type]) dst[type][n[type]++] = uint32_t(i);
  }
  for (size_t k = 0; k < size_t(kBsdfTypeCount); ++k) out->size[k] = n[k];
}

}  // namespace wf
