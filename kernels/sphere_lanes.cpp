// Per-target bodies of the sphere stages (Highway's skeleton pattern); see sphere_lanes.h.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/sphere_lanes.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "core/parallel.h"
#include "hwy/highway.h"
#include "kernels/area_light_pdf-inl.h"
#include "kernels/index_column-inl.h"
#include "kernels/intersect.h"
#include "kernels/ray_offset-inl.h"
#include "kernels/sphere_lanes-inl.h"
#include "kernels/sphere_lanes.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void ResolveSphereLanesImpl(const SphereTable& spheres, size_t b, size_t e, RayQueue* q) {
  const hn::ScalableTag<float> d;
  const hn::RebindToUnsigned<decltype(d)> du;
  const hn::RebindToSigned<decltype(d)> di;
  using V = hn::Vec<decltype(d)>;
  const size_t N = hn::Lanes(d);
  const IndexColumn<decltype(du)> isSphere(spheres.isSphere);
  const IndexColumn<decltype(d)> cxs(spheres.cx), cys(spheres.cy), czs(spheres.cz), rs(spheres.radius);
  const auto invalid = hn::Set(du, RayTracer::kInvalidId);
  for (size_t i = b; i < e; i += N) {
    const auto g = hn::LoadU(du, q->geomId.data() + i);
    const auto hit = hn::And(hn::FirstN(du, e - i), hn::Ne(g, invalid));
    const auto gi = hn::BitCast(di, hn::IfThenElseZero(hit, g));
    const auto sphereU = hn::And(hit, hn::Ne(isSphere.At(gi), hn::Zero(du)));
    if (hn::AllFalse(du, sphereU)) continue;
    const auto sphere = hn::RebindMask(d, sphereU);
    const V t = hn::LoadU(d, q->tfar.data() + i);
    const V hx = hn::Add(hn::LoadU(d, q->orgX.data() + i), hn::Mul(hn::LoadU(d, q->dirX.data() + i), t));
    const V hy = hn::Add(hn::LoadU(d, q->orgY.data() + i), hn::Mul(hn::LoadU(d, q->dirY.data() + i), t));
    const V hz = hn::Add(hn::LoadU(d, q->orgZ.data() + i), hn::Mul(hn::LoadU(d, q->dirZ.data() + i), t));
    V px, py, pz, nx, ny, nz, u, v, err;
    SphereSurfaceLanes(d, cxs.At(gi), cys.At(gi), czs.At(gi), rs.At(gi), hx, hy, hz, px, py, pz, nx, ny, nz, u, v, err);
    auto put = [&](V x, float* col) { hn::StoreU(hn::IfThenElse(sphere, x, hn::LoadU(d, col + i)), d, col + i); };
    put(px, q->orgX.data());
    put(py, q->orgY.data());
    put(pz, q->orgZ.data());
    put(nx, q->ngX.data());
    put(ny, q->ngY.data());
    put(nz, q->ngZ.data());
    put(nx, q->nsX.data());
    put(ny, q->nsY.data());
    put(nz, q->nsZ.data());
    put(u, q->u.data());
    put(v, q->v.data());
    put(err, q->pError.data());
  }
}

template <class D, class V = hn::Vec<D>>
HWY_INLINE V Dot3(V ax, V ay, V az, V bx, V by, V bz) {
  return hn::Add(hn::Add(hn::Mul(ax, bx), hn::Mul(ay, by)), hn::Mul(az, bz));
}

void SphereLightLanesImpl(const LightLaneBuffers& b, size_t n, const LightTable& lights, float emitterPickPdf,
                          const RayQueue& q, size_t base, ShadowQueue* s) {
  const hn::ScalableTag<float> d;
  const hn::RebindToUnsigned<decltype(d)> du;
  const hn::RebindToSigned<decltype(d)> di;
  using V = hn::Vec<decltype(d)>;
  const size_t N = hn::Lanes(d);
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f), pick = hn::Set(d, emitterPickPdf);
  using Column = IndexColumn<hn::ScalableTag<float>>;
  const Column area(lights.area), leR(lights.le[0]), leG(lights.le[1]), leB(lights.le[2]);
  const auto wanted = hn::Set(du, kLightActive | kLightSphere);
  for (size_t j = 0; j < n; j += N) {
    const size_t i = base + j;
    const auto flags = hn::Load(du, b.flags + j);
    const auto sphere = hn::RebindMask(d, hn::And(hn::FirstN(du, n - j), hn::Eq(hn::And(flags, wanted), wanted)));
    if (hn::AllFalse(d, sphere)) continue;
    const auto record = hn::Mul(hn::BitCast(di, hn::Load(du, b.record + j)), hn::Set(di, int32_t(LightTable::kRecordFloats)));
    const auto emitter = hn::BitCast(di, hn::Load(du, b.emitter + j));
    const float* r = lights.records.data();
    V yx, yy, yz, nx, ny, nz;
    SphereLightPointLanes(d, hn::GatherIndex(d, r, record), hn::GatherIndex(d, r + 1, record),
                          hn::GatherIndex(d, r + 2, record), hn::GatherIndex(d, r + 3, record), hn::Load(d, b.u1 + j),
                          hn::Load(d, b.u2 + j), yx, yy, yz, nx, ny, nz);
    // From here as sample-lights forms an area light's shadow ray.
    const V xx = hn::LoadU(d, q.orgX.data() + i), xy = hn::LoadU(d, q.orgY.data() + i),
            xz = hn::LoadU(d, q.orgZ.data() + i);
    const V vx = hn::Sub(yx, xx), vy = hn::Sub(yy, xy), vz = hn::Sub(yz, xz);
    const V dist = hn::Sqrt(Dot3<decltype(d)>(vx, vy, vz, vx, vy, vz));
    const auto distOk = hn::Gt(dist, zero);
    const V cosLight = hn::IfThenElseZero(distOk, hn::Div(hn::Neg(Dot3<decltype(d)>(nx, ny, nz, vx, vy, vz)), dist));
    const V pdf = AreaLightPdfLanes(d, pick, dist, area.At(emitter), cosLight);
    const auto pdfOk = hn::And(hn::Gt(pdf, zero), hn::Lt(hn::Abs(pdf), hn::Set(d, HUGE_VALF)));
    const V scale = hn::IfThenElseZero(pdfOk, hn::Div(one, pdf));
    const V cr = hn::Mul(leR.At(emitter), scale), cg = hn::Mul(leG.At(emitter), scale),
            cb = hn::Mul(leB.At(emitter), scale);
    const V inf = hn::Set(d, HUGE_VALF);
    const auto finite = hn::And(hn::And(hn::Lt(hn::Abs(cr), inf), hn::Lt(hn::Abs(cg), inf)), hn::Lt(hn::Abs(cb), inf));
    const auto black = hn::And(hn::And(hn::Eq(cr, zero), hn::Eq(cg, zero)), hn::Eq(cb, zero));
    const auto valid = hn::And(distOk, hn::AndNot(black, finite));
    const V invDist = hn::Div(one, dist);
    const V dx = hn::Mul(vx, invDist), dy = hn::Mul(vy, invDist), dz = hn::Mul(vz, invDist);
    V ox, oy, oz;
    OffsetRayOriginLanes(d, xx, xy, xz, hn::LoadU(d, q.ngX.data() + i), hn::LoadU(d, q.ngY.data() + i),
                         hn::LoadU(d, q.ngZ.data() + i), hn::LoadU(d, q.pError.data() + i), dx, dy, dz, ox, oy, oz);
    // Aimed at y from the offset origin: on a curved light, the direction from x, moved by the
    // offset, passes beside y and enters the sphere before it at grazing angles (at an offset
    // of 1e-4, every sample under cos 0.25 would be lost).
    const V wx = hn::Sub(yx, ox), wy = hn::Sub(yy, oy), wz = hn::Sub(yz, oz);
    const V wl = hn::Sqrt(Dot3<decltype(d)>(wx, wy, wz, wx, wy, wz));
    const V invW = hn::Div(one, wl);
    const V sx = hn::Mul(wx, invW), sy = hn::Mul(wy, invW), sz = hn::Mul(wz, invW);
    const V tfar = hn::Mul(wl, hn::Set(d, 1.0f - 0x1p-12f));
    auto put = [&](V x, float* col) { hn::StoreU(hn::IfThenElse(sphere, x, hn::LoadU(d, col + i)), d, col + i); };
    put(hn::IfThenElseZero(valid, ox), s->orgX.data());
    put(hn::IfThenElseZero(valid, oy), s->orgY.data());
    put(hn::IfThenElseZero(valid, oz), s->orgZ.data());
    put(hn::IfThenElseZero(valid, sx), s->dirX.data());
    put(hn::IfThenElseZero(valid, sy), s->dirY.data());
    put(hn::IfThenElse(valid, sz, one), s->dirZ.data());
    put(zero, s->tnear.data());
    put(hn::IfThenElse(valid, tfar, hn::Set(d, -1.0f)), s->tfar.data());
    put(hn::IfThenElseZero(valid, cr), s->contribR.data());
    put(hn::IfThenElseZero(valid, cg), s->contribG.data());
    put(hn::IfThenElseZero(valid, cb), s->contribB.data());
    put(hn::IfThenElseZero(valid, pdf), s->lightPdf.data());
  }
}

void SphereSurfaceOneImpl(Vec3 c, float r, Vec3 h, SphereSurface* out) {
  const hn::CappedTag<float, 1> d1;
  hn::Vec<decltype(d1)> px, py, pz, nx, ny, nz, u, v, err;
  SphereSurfaceLanes(d1, hn::Set(d1, c.x), hn::Set(d1, c.y), hn::Set(d1, c.z), hn::Set(d1, r), hn::Set(d1, h.x),
                     hn::Set(d1, h.y), hn::Set(d1, h.z), px, py, pz, nx, ny, nz, u, v, err);
  out->p = {hn::GetLane(px), hn::GetLane(py), hn::GetLane(pz)};
  out->n = {hn::GetLane(nx), hn::GetLane(ny), hn::GetLane(nz)};
  out->u = hn::GetLane(u);
  out->v = hn::GetLane(v);
  out->err = hn::GetLane(err);
}

void SphereLightPointOneImpl(Vec3 c, float r, float u1, float u2, Vec3* y, Vec3* n) {
  const hn::CappedTag<float, 1> d1;
  hn::Vec<decltype(d1)> yx, yy, yz, nx, ny, nz;
  SphereLightPointLanes(d1, hn::Set(d1, c.x), hn::Set(d1, c.y), hn::Set(d1, c.z), hn::Set(d1, r), hn::Set(d1, u1),
                        hn::Set(d1, u2), yx, yy, yz, nx, ny, nz);
  *y = {hn::GetLane(yx), hn::GetLane(yy), hn::GetLane(yz)};
  *n = {hn::GetLane(nx), hn::GetLane(ny), hn::GetLane(nz)};
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(ResolveSphereLanesImpl);
HWY_EXPORT(SphereLightLanesImpl);
HWY_EXPORT(SphereSurfaceOneImpl);
HWY_EXPORT(SphereLightPointOneImpl);

void ResolveSphereLanes(const SphereTable& spheres, size_t b, size_t e, RayQueue* q) {
  HWY_DYNAMIC_DISPATCH(ResolveSphereLanesImpl)(spheres, b, e, q);
}

void ResolveSphereHits(const SphereTable& spheres, RayQueue* q) {
  if (spheres.count == 0) return;
  ParallelChunks(q->size, kChunkSize, [&](size_t b, size_t e) { ResolveSphereLanes(spheres, b, e, q); });
}

void SphereLightLanes(const LightLaneBuffers& b, size_t n, const LightTable& lights, float emitterPickPdf,
                      const RayQueue& q, size_t base, ShadowQueue* s) {
  HWY_DYNAMIC_DISPATCH(SphereLightLanesImpl)(b, n, lights, emitterPickPdf, q, base, s);
}

SphereSurface SphereSurfaceOne(Vec3 center, float radius, Vec3 h) {
  SphereSurface s;
  HWY_DYNAMIC_DISPATCH(SphereSurfaceOneImpl)(center, radius, h, &s);
  return s;
}

void SphereLightPointOne(Vec3 center, float radius, float u1, float u2, Vec3* y, Vec3* n) {
  HWY_DYNAMIC_DISPATCH(SphereLightPointOneImpl)(center, radius, u1, u2, y, n);
}
}  // namespace wf
#endif  // HWY_ONCE
