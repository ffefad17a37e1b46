#include "kernels/ambient_occlusion.h"

#include <limits>

#include "core/compaction.h"
#include "core/frame.h"
#include "core/sampler.h"
#include "core/warp.h"
#include "kernels/intersect.h"
#include "kernels/queue_access.h"
#include "kernels/ray_offset.h"
#include "kernels/sample_dims.h"

namespace wf {

void SampleAmbientOcclusion(const RayQueue& q, const Sampler& sampler, ShadowQueue* shadows) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  shadows->size = CompactStable(
      q.size, [&](size_t i) { return q.geomId[i] != RayTracer::kInvalidId; },
      [&](size_t i, size_t j) {
        const uint32_t k = q.slot[i];
        const auto u = Sample4(sampler, kBsdfLayout, q.pixel[i], q.sample[i], BsdfGroup(0));
        const Vec3 ns = ShadingNormal(q, i);
        const Vec3 d = Normalize(Frame::FromNormal(ns).ToWorld(SquareToCosineHemisphere({u[0], u[1]})));
        const Vec3 o = OffsetRayOrigin(HitPoint(q, i), GeometricNormal(q, i), q.pError[i], d);
        PutShadowRay(*shadows, j, o, d, 0.0f, kInf, k, Color3(1.0f));
      });
}

}  // namespace wf
