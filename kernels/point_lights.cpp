#include "kernels/point_lights.h"

#include <algorithm>
#include <cmath>

#include "core/bsdf.h"
#include "core/compaction.h"
#include "core/frame.h"
#include "kernels/intersect.h"
#include "kernels/queue_access.h"
#include "kernels/ray_offset.h"

namespace wf {

namespace {

// The hit's unshadowed light from the point light at `light` with intensity I (W/sr):
// f(wi, wo) cos theta_o I / d^2, zero where the BSDF is (the light below a one-sided surface).
Color3 PointLightContribution(const SceneTables& t, const RayQueue& q, size_t i, Vec3 light, Color3 intensity,
                              bool textures, Vec3* toLightDir, float* distance) {
  const Vec3 toLight = light - HitPoint(q, i);
  const float dist2 = Dot(toLight, toLight);
  if (!(dist2 > 0)) return Color3(0.0f);
  const float dist = std::sqrt(dist2);
  const Vec3 d = toLight / dist;
  const Frame frame = Frame::FromNormal(ShadingNormal(q, i));
  const Vec3 wi = frame.ToLocal(-RayDirection(q, i)), wo = frame.ToLocal(d);
  const BsdfDesc& bsdf = t.bsdfs[t.meshBsdf[q.geomId[i]]];
  *toLightDir = d;
  *distance = dist;
  if (!textures) return EvalBsdf(bsdf, wi, wo) * intensity * (std::max(wo.z, 0.0f) / dist2);
  BsdfDesc textured;  // the parameters without the source location (no string copy per hit)
  textured.type = bsdf.type;
  textured.colour = {q.colourR[i], q.colourG[i], q.colourB[i]};
  textured.alpha = bsdf.alpha;
  textured.intIOR = bsdf.intIOR;
  textured.extIOR = bsdf.extIOR;
  return EvalBsdf(textured, wi, wo) * intensity * (std::max(wo.z, 0.0f) / dist2);
}

}  // namespace

void SamplePointLight(const SceneTables& t, const RayQueue& q, uint32_t emitter, ShadowQueue* shadows, bool textures) {
  const EmitterView& e = t.emitters[emitter];
  // The contribution is computed twice for the entries that get a ray: once to decide, once to
  // write it (CompactStable's two passes); the BSDF value is cheap next to the shadow ray.
  auto lit = [&](size_t i) {
    if (q.geomId[i] == RayTracer::kInvalidId) return false;
    Vec3 d;
    float dist;
    const Color3 c = PointLightContribution(t, q, i, e.position, e.intensity, textures, &d, &dist);
    return c.r > 0 || c.g > 0 || c.b > 0;
  };
  shadows->size = CompactStable(q.size, lit, [&](size_t i, size_t j) {
    Vec3 d;
    float dist;
    const Color3 c = PointLightContribution(t, q, i, e.position, e.intensity, textures, &d, &dist);
    const Vec3 o = OffsetRayOrigin(HitPoint(q, i), GeometricNormal(q, i), q.pError[i], d);
    // The segment ends just short of the light, as the simple integrator's (kernels/simple_light.cpp).
    const float tfar = Length(e.position - o) * (1.0f - 0x1p-20f);
    PutShadowRay(*shadows, j, o, d, 0.0f, tfar, q.slot[i], c);
  });
}

}  // namespace wf
