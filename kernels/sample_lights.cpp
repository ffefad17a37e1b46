#include "kernels/sample_lights.h"

#include <algorithm>
#include <cmath>

#include "core/parallel.h"
#include "core/rng_simd.h"
#include "core/warp.h"
#include "kernels/intersect.h"
#include "kernels/queue_access.h"
#include "kernels/ray_offset.h"
#include "kernels/sample_dims.h"

namespace wf {
namespace {

// A point on an area emitter: position, unit normal (interpolated, as Nori's emitter uses) .
struct LightPoint {
  Vec3 p, n;
};

LightPoint SampleAreaEmitterPoint(const SceneTables& t, const EmitterView& e, float u1, float u2) {
  const MeshView& m = t.meshes[size_t(e.mesh)];
  const size_t tri = e.triangles->SampleReuse(u1);
  const Vec2 b = SquareToUniformTriangle({u1, u2});
  const float b0 = b.x, b1 = b.y, b2 = 1.0f - b0 - b1;
  const uint32_t* idx = m.indices + 3 * tri;
  const Vec3 p0 = m.positions[idx[0]], p1 = m.positions[idx[1]], p2 = m.positions[idx[2]];
  LightPoint lp;
  lp.p = p0 * b0 + p1 * b1 + p2 * b2;
  Vec3 n = Cross(p1 - p0, p2 - p0);
  if (m.normals) n = m.normals[idx[0]] * b0 + m.normals[idx[1]] * b1 + m.normals[idx[2]] * b2;
  const float len = Length(n);
  lp.n = len > 0 ? n / len : Vec3{0, 0, 0};
  return lp;
}

}  // namespace

void SampleLights(const SceneTables& t, const RayQueue& q, const SampleSlots& slots, const PathMode& mode,
                  uint64_t seed, ShadowQueue* s) {
  const size_t nEmitters = t.emitters.size();
  ParallelChunks(q.size, kChunkSize, [&](size_t b, size_t e) {
    // The chunk's random numbers in one SIMD call (entries that need none draw them too).
    uint32_t pixel[kChunkSize], sample[kChunkSize], group[kChunkSize];
    float u0[kChunkSize], u1[kChunkSize], u2[kChunkSize];
    for (size_t i = b; i < e; ++i) {
      const uint32_t k = q.slot[i];
      pixel[i - b] = slots.pixel[k];
      sample[i - b] = slots.sample[k];
      group[i - b] = LightGroup(q.depth[i]);
    }
    Uniform4Batch(seed, pixel, sample, group, e - b, u0, u1, u2, nullptr);
    for (size_t i = b; i < e; ++i) {
      const uint32_t g = q.geomId[i];
      if (g == RayTracer::kInvalidId || nEmitters == 0 || !BouncesLeft(mode, q.depth[i]) ||
          IsDeltaBsdf(t.bsdfs[size_t(t.meshes[g].bsdf)].type)) {
        DeactivateShadowRay(*s, i);
        continue;
      }
      const uint32_t k = q.slot[i];
      const size_t j = i - b;
      const EmitterView& em = t.emitters[std::min(size_t(u0[j] * float(nEmitters)), nEmitters - 1)];
      const Vec3 x = HitPoint(q, i);
      Vec3 y;
      Color3 leOverPdf;
      float pdf = 0, dist = 0;
      if (em.type == EmitterType::kPoint) {
        y = em.position;
        dist = Length(y - x);
        leOverPdf = em.intensity * (1.0f / (dist * dist * t.emitterPickPdf));
      } else {
        const LightPoint lp = SampleAreaEmitterPoint(t, em, u1[j], u2[j]);
        y = lp.p;
        dist = Length(y - x);
        const float cosLight = dist > 0 ? -Dot(lp.n, y - x) / dist : 0.0f;
        pdf = AreaLightPdf(t, em, dist, cosLight);
        // One-sided emitters: a point whose normal faces away sends nothing towards x.
        leOverPdf = pdf > 0 && std::isfinite(pdf) ? em.radiance * (1.0f / pdf) : Color3(0.0f);
      }
      if (!(dist > 0) || IsBlack(leOverPdf) || !IsFinite(leOverPdf)) {
        DeactivateShadowRay(*s, i);
        continue;
      }
      const Vec3 d = (y - x) / dist;
      const Vec3 o = OffsetRayOrigin(x, GeometricNormal(q, i), q.pError[i], d);
      // Stop just short of the light point so its own triangle never counts as a blocker.
      const float tfar = Length(y - o) * (1.0f - 0x1p-12f);
      PutShadowRay(*s, i, o, d, 0.0f, tfar, k, leOverPdf);
      s->lightPdf[i] = pdf;
    }
  });
  s->size = q.size;
}

}  // namespace wf
