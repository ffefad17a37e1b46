#include "kernels/average_visibility.h"

#include "core/compaction.h"
#include "core/frame.h"
#include "core/sampler.h"
#include "core/warp.h"
#include "kernels/intersect.h"
#include "kernels/queue_access.h"
#include "kernels/ray_offset.h"
#include "kernels/sample_dims.h"

namespace wf {

void SampleAverageVisibility(const RayQueue& q, float length, const Sampler& sampler, ShadowQueue* shadows,
                             SampleSlots* slots) {
  // Sky: fully visible. The slots belong to this stream alone, so the writes do not race.
  for (size_t i = 0; i < q.size; ++i)
    if (q.geomId[i] == RayTracer::kInvalidId) {
      const uint32_t k = q.slot[i];
      slots->radianceR[k] = slots->radianceG[k] = slots->radianceB[k] = 1.0f;
    }
  shadows->size = CompactStable(
      q.size, [&](size_t i) { return q.geomId[i] != RayTracer::kInvalidId; },
      [&](size_t i, size_t j) {
        const auto u = Sample4(sampler, kBsdfLayout, q.pixel[i], q.sample[i], BsdfGroup(0));
        const Vec3 ns = ShadingNormal(q, i);
        const Vec3 d = Normalize(Frame::FromNormal(ns).ToWorld(SquareToUniformHemisphere({u[0], u[1]})));
        const Vec3 o = OffsetRayOrigin(HitPoint(q, i), GeometricNormal(q, i), q.pError[i], d);
        PutShadowRay(*shadows, j, o, d, 0.0f, length, q.slot[i], Color3(1.0f));
      });
}

}  // namespace wf
