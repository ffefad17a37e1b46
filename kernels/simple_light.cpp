#include "kernels/simple_light.h"

#include "core/compaction.h"
#include "kernels/intersect.h"
#include "kernels/queue_access.h"
#include "kernels/ray_offset.h"

namespace wf {

void SampleSimplePointLight(const RayQueue& q, Vec3 light, Color3 energy, ShadowQueue* shadows) {
  const Color3 scale = energy * (1.0f / (4.0f * kPi * kPi));
  auto facesLight = [&](size_t i) {
    return q.geomId[i] != RayTracer::kInvalidId && Dot(ShadingNormal(q, i), light - HitPoint(q, i)) > 0;
  };
  shadows->size = CompactStable(q.size, facesLight, [&](size_t i, size_t j) {
    const Vec3 p = HitPoint(q, i);
    const Vec3 toLight = light - p;
    const float dist2 = Dot(toLight, toLight);
    const float dist = std::sqrt(dist2);
    const Vec3 d = toLight / dist;
    const float cosTheta = Dot(ShadingNormal(q, i), d);
    const Vec3 o = OffsetRayOrigin(p, GeometricNormal(q, i), q.pError[i], d);
    // The segment ends just short of the light: the light itself is not geometry, but a
    // surface through it would otherwise count as a blocker.
    const float tfar = Length(light - o) * (1.0f - 0x1p-20f);
    PutShadowRay(*shadows, j, o, d, 0.0f, tfar, q.slot[i], scale * (cosTheta / dist2));
  });
}

}  // namespace wf
