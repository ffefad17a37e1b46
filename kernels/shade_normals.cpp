#include "kernels/shade_normals.h"

#include <cmath>

#include "core/parallel.h"
#include "kernels/intersect.h"

namespace wf {

void ShadeNormals(const RayQueue& q, SampleSlots* slots) {
  ParallelChunks(q.size, kChunkSize, [&](size_t b, size_t e) {
    for (size_t i = b; i < e; ++i) {
      if (q.geomId[i] == RayTracer::kInvalidId) continue;
      const uint32_t k = q.slot[i];
      slots->radianceR[k] = std::fabs(q.nsX[i]);
      slots->radianceG[k] = std::fabs(q.nsY[i]);
      slots->radianceB[k] = std::fabs(q.nsZ[i]);
    }
  });
}

}  // namespace wf
