#include "tools/bench_queues.h"

#include <cstring>
#include <limits>

#include "core/frame.h"
#include "core/rng.h"
#include "core/warp.h"
#include "kernels/camera_rays.h"
#include "kernels/sample_dims.h"
#include "kernels/queue_access.h"
#include "kernels/ray_offset.h"
#include "kernels/resolve_hits.h"
#include "kernels/trace_rays.h"
#include "scene/camera.h"
#include "scene/dialect.h"
#include "scene/scene_loader.h"

namespace wf {

namespace {
template <class Q>
void CopyRayColumns(const Q& q, Q* dst) {
  dst->Reserve(q.size);
  const size_t bytes = q.size * sizeof(float);
  std::memcpy(dst->orgX.data(), q.orgX.data(), bytes);
  std::memcpy(dst->orgY.data(), q.orgY.data(), bytes);
  std::memcpy(dst->orgZ.data(), q.orgZ.data(), bytes);
  std::memcpy(dst->tnear.data(), q.tnear.data(), bytes);
  std::memcpy(dst->dirX.data(), q.dirX.data(), bytes);
  std::memcpy(dst->dirY.data(), q.dirY.data(), bytes);
  std::memcpy(dst->dirZ.data(), q.dirZ.data(), bytes);
  std::memcpy(dst->tfar.data(), q.tfar.data(), bytes);
  dst->size = q.size;
}
}  // namespace

namespace {
Dialect gBenchDialect = Dialect::kNori;
}  // namespace

void SetBenchDialect(Dialect d) { gBenchDialect = d; }

SceneDesc LoadBenchScene(const std::string& path) {
  SceneDesc s = LoadScene(path);
  ApplyDialect(s, gBenchDialect);
  return s;
}

void CopyRays(const RayQueue& q, RayQueue* dst) { CopyRayColumns(q, dst); }
void CopyRays(const ShadowQueue& q, ShadowQueue* dst) { CopyRayColumns(q, dst); }

std::unique_ptr<BenchScene> CaptureBenchScene(const std::string& path, int width, int height,
                                              const AccelOptions& accel) {
  auto b = std::make_unique<BenchScene>();
  b->name = path;
  b->desc = LoadBenchScene(path);
  b->tables = MakeSceneTables(b->desc);
  b->tracer = std::make_unique<RayTracer>(b->desc, accel);
  const CameraModel cam = MakeCameraModel(b->desc.camera, width, height);
  const WorkRange work{cam.width, cam.height, 0, 0, cam.width, cam.height, 0, 1};
  const size_t n = size_t(work.SampleCount());
  b->tracer->ReserveConstants(RoundUpToLanes(n));
  SampleSlots slots;
  slots.Reserve(n);
  b->camera.Reserve(n);
  GenerateCameraRays(cam, work, PathSampler(SamplerType::kIndependent, 1), 0, n, &b->camera, &slots);

  // Trace a copy to find the camera hits; bounce and shadow rays start there.
  RayQueue hits;
  hits.Reserve(n);
  CopyRays(b->camera, &hits);
  TraceClosestHits(*b->tracer, Coherence::kCoherent, &hits);
  ResolveHits(b->tables, &hits);
  const Vec3 lo = b->tracer->BoundsMin(), hi = b->tracer->BoundsMax();
  const Vec3 light = {0.5f * (lo.x + hi.x), lo.y + 0.95f * (hi.y - lo.y), 0.5f * (lo.z + hi.z)};
  b->bounce.Reserve(n);
  b->shadows.Reserve(n);
  size_t m = 0;
  for (size_t i = 0; i < n; ++i) {
    if (hits.geomId[i] == RayTracer::kInvalidId) continue;
    const auto u = Uniform4(1, uint32_t(i), 0, 1);
    Vec3 ns = ShadingNormal(hits, i);
    if (Dot(ns, RayDirection(hits, i)) > 0) ns = -ns;
    const Vec3 d = Normalize(Frame::FromNormal(ns).ToWorld(SquareToCosineHemisphere({u[0], u[1]})));
    const Vec3 p = HitPoint(hits, i), ng = GeometricNormal(hits, i);
    const Vec3 o = OffsetRayOrigin(p, ng, hits.pError[i], d);
    b->bounce.orgX[m] = o.x;
    b->bounce.orgY[m] = o.y;
    b->bounce.orgZ[m] = o.z;
    b->bounce.dirX[m] = d.x;
    b->bounce.dirY[m] = d.y;
    b->bounce.dirZ[m] = d.z;
    b->bounce.tnear[m] = 0;
    b->bounce.tfar[m] = std::numeric_limits<float>::infinity();
    const Vec3 toLight = light - p;
    const Vec3 ld = Normalize(toLight);
    PutShadowRay(b->shadows, m, OffsetRayOrigin(p, ng, hits.pError[i], ld), ld, 0, Length(toLight) * 0.999f, 0,
                 Color3(1.0f));
    ++m;
  }
  b->bounce.size = b->shadows.size = m;
  b->bounceShadows.Reserve(m);
  for (size_t i = 0; i < m; ++i) {
    PutShadowRay(b->bounceShadows, i, {b->bounce.orgX[i], b->bounce.orgY[i], b->bounce.orgZ[i]},
                 {b->bounce.dirX[i], b->bounce.dirY[i], b->bounce.dirZ[i]}, 0, b->bounce.tfar[i], 0, Color3(1.0f));
  }
  b->bounceShadows.size = m;
  return b;
}

}  // namespace wf
