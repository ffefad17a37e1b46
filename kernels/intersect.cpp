// The only file that includes Embree: device and scene set-up, and the batched ray queries
// over the SoA queues (stream calls on the columns, or 16-wide packets for comparison).
#include "kernels/intersect.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"
#include "kernels/intersect_sphere.h"

namespace wf {

struct RayTracer::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  TraceApi api = TraceApi::kStream;
  ConstantColumns constants;
  std::vector<SphereGeometryData> spheres;  ///< user data of the sphere geometries (kept in place)
  std::string firstError;
};

namespace {

void OnEmbreeError(void* user, RTCError code, const char* message) {
  auto* impl = static_cast<RayTracer::Impl*>(user);
  if (impl->firstError.empty())
    impl->firstError = fmt::format("Embree error {}: {}", int(code), message ? message : "");
}

RTCBuildQuality ToEmbree(AccelOptions::Quality q) {
  switch (q) {
    case AccelOptions::Quality::kLow: return RTC_BUILD_QUALITY_LOW;
    case AccelOptions::Quality::kMedium: return RTC_BUILD_QUALITY_MEDIUM;
    case AccelOptions::Quality::kHigh: return RTC_BUILD_QUALITY_HIGH;
  }
  return RTC_BUILD_QUALITY_HIGH;
}

RTCIntersectContext MakeContext(Coherence c) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = (c == Coherence::kCoherent) ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT
                                          : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  return ctx;
}

}  // namespace

RayTracer::RayTracer(const SceneDesc& desc, const AccelOptions& options) : impl_(new Impl) {
  impl_->api = options.api;
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) throw Error("cannot create the Embree device");
  rtcSetDeviceErrorFunction(impl_->device, OnEmbreeError, impl_.get());
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, ToEmbree(options.quality));
  int flags = RTC_SCENE_FLAG_NONE;
  if (options.robust) flags |= RTC_SCENE_FLAG_ROBUST;
  if (options.compact) flags |= RTC_SCENE_FLAG_COMPACT;
  rtcSetSceneFlags(impl_->scene, RTCSceneFlags(flags));

  impl_->spheres.reserve(desc.meshes.size());
  for (size_t id = 0; id < desc.meshes.size(); ++id) {
    const MeshDesc& m = desc.meshes[id];
    if (m.sphere) {
      impl_->spheres.push_back({m.center, m.radius});
      AttachSphereGeometry(impl_->device, impl_->scene, unsigned(id), &impl_->spheres.back());
      continue;
    }
    RTCGeometry g = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(g, ToEmbree(options.quality));
    // Embree-owned copies: Embree reads vertex buffers with 16-byte loads past the last
    // element, which a std::vector<Vec3> does not guarantee to be readable.
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, sizeof(float) * 3, m.positions.size()));
    if (v) std::memcpy(v, m.positions.data(), m.positions.size() * sizeof(Vec3));
    auto* tri = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, sizeof(uint32_t) * 3, m.TriangleCount()));
    if (tri) std::memcpy(tri, m.indices.data(), m.indices.size() * sizeof(uint32_t));
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(impl_->scene, g, unsigned(id));
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(impl_->scene);
  if (!impl_->firstError.empty()) throw Error(impl_->firstError);
}

RayTracer::~RayTracer() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

void RayTracer::ReserveConstants(size_t capacity) { impl_->constants.Reserve(capacity); }

Vec3 RayTracer::BoundsMin() const {
  RTCBounds b;
  rtcGetSceneBounds(impl_->scene, &b);
  return {b.lower_x, b.lower_y, b.lower_z};
}

Vec3 RayTracer::BoundsMax() const {
  RTCBounds b;
  rtcGetSceneBounds(impl_->scene, &b);
  return {b.upper_x, b.upper_y, b.upper_z};
}

namespace {

RTCRay MakeRay1(Vec3 o, Vec3 d, float tnear, float tfar) {
  RTCRay r;
  r.org_x = o.x;
  r.org_y = o.y;
  r.org_z = o.z;
  r.tnear = tnear;
  r.dir_x = d.x;
  r.dir_y = d.y;
  r.dir_z = d.z;
  r.time = 0;
  r.tfar = tfar;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  return r;
}

}  // namespace

bool RayTracer::IntersectOne(Vec3 o, Vec3 d, float tnear, float tfar, Hit* hit) const {
  RTCIntersectContext ctx = MakeContext(Coherence::kIncoherent);
  RTCRayHit rh;
  rh.ray = MakeRay1(o, d, tnear, tfar);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  hit->t = rh.ray.tfar;
  hit->u = rh.hit.u;
  hit->v = rh.hit.v;
  hit->geomId = rh.hit.geomID;
  hit->primId = rh.hit.primID;
  return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
}

bool RayTracer::OccludedOne(Vec3 o, Vec3 d, float tnear, float tfar) const {
  RTCIntersectContext ctx = MakeContext(Coherence::kIncoherent);
  RTCRay r = MakeRay1(o, d, tnear, tfar);
  rtcOccluded1(impl_->scene, &ctx, &r);
  return !(r.tfar >= 0.0f);
}

namespace {

// Binds the queue's columns (offset by `begin`) to an RTCRayNp.
template <class Queue>
RTCRayNp BindRays(Queue& q, ConstantColumns& k, size_t begin) {
  RTCRayNp r;
  r.org_x = q.orgX.data() + begin;
  r.org_y = q.orgY.data() + begin;
  r.org_z = q.orgZ.data() + begin;
  r.tnear = q.tnear.data() + begin;
  r.dir_x = q.dirX.data() + begin;
  r.dir_y = q.dirY.data() + begin;
  r.dir_z = q.dirZ.data() + begin;
  r.time = k.time.data() + begin;
  r.tfar = q.tfar.data() + begin;
  r.mask = k.mask.data() + begin;
  r.id = k.zero.data() + begin;
  r.flags = k.zero.data() + begin;
  return r;
}

template <class Queue, class Packet>
void CopyRaysToPacket(const Queue& q, size_t i, size_t n, Packet& p, int* valid) {
  for (size_t k = 0; k < 16; ++k) {
    const size_t j = i + std::min(k, n - 1);  // pad with a copy of the last ray
    // Rays with an empty extent (ended paths, inactive shadow rays) are left out: Embree's
    // packet calls check every valid lane's ray for finite values, which an ended path's
    // need not have.
    valid[k] = k < n && q.tnear[j] <= q.tfar[j] ? -1 : 0;
    p.org_x[k] = q.orgX[j];
    p.org_y[k] = q.orgY[j];
    p.org_z[k] = q.orgZ[j];
    p.tnear[k] = q.tnear[j];
    p.dir_x[k] = q.dirX[j];
    p.dir_y[k] = q.dirY[j];
    p.dir_z[k] = q.dirZ[j];
    p.time[k] = 0.0f;
    p.tfar[k] = q.tfar[j];
    p.mask[k] = 0xFFFFFFFFu;
    p.id[k] = 0;
    p.flags[k] = 0;
  }
}

}  // namespace

void RayTracer::Intersect(RayQueue& q, size_t begin, size_t end, Coherence coherence) const {
  if (end <= begin) return;
  RTCIntersectContext ctx = MakeContext(coherence);
  const size_t n = end - begin;
  if (impl_->api == TraceApi::kStream) {
    uint32_t* inst = impl_->constants.instIdScratch.data();
    for (size_t i = begin; i < end; ++i) {
      q.geomId[i] = RTC_INVALID_GEOMETRY_ID;
      inst[i] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCRayHitNp rh;
    rh.ray = BindRays(q, impl_->constants, begin);
    rh.hit.Ng_x = q.ngX.data() + begin;
    rh.hit.Ng_y = q.ngY.data() + begin;
    rh.hit.Ng_z = q.ngZ.data() + begin;
    rh.hit.u = q.u.data() + begin;
    rh.hit.v = q.v.data() + begin;
    rh.hit.primID = q.primId.data() + begin;
    rh.hit.geomID = q.geomId.data() + begin;
    rh.hit.instID[0] = inst + begin;
    rtcIntersectNp(impl_->scene, &ctx, &rh, unsigned(n));
    return;
  }
  if (impl_->api == TraceApi::kSingle) {
    for (size_t i = begin; i < end; ++i) {
      if (!(q.tnear[i] <= q.tfar[i])) {  // an ended path: no query (see CopyRaysToPacket)
        q.geomId[i] = RTC_INVALID_GEOMETRY_ID;
        continue;
      }
      RTCRayHit h;
      h.ray = MakeRay1({q.orgX[i], q.orgY[i], q.orgZ[i]}, {q.dirX[i], q.dirY[i], q.dirZ[i]}, q.tnear[i], q.tfar[i]);
      h.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      h.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(impl_->scene, &ctx, &h);
      q.tfar[i] = h.ray.tfar;
      q.ngX[i] = h.hit.Ng_x;
      q.ngY[i] = h.hit.Ng_y;
      q.ngZ[i] = h.hit.Ng_z;
      q.u[i] = h.hit.u;
      q.v[i] = h.hit.v;
      q.primId[i] = h.hit.primID;
      q.geomId[i] = h.hit.geomID;
    }
    return;
  }
  alignas(64) RTCRayHit16 p;
  alignas(64) int valid[16];
  for (size_t i = begin; i < end; i += 16) {
    const size_t m = std::min<size_t>(16, end - i);
    CopyRaysToPacket(q, i, m, p.ray, valid);
    for (int k = 0; k < 16; ++k) {
      p.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      p.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, impl_->scene, &ctx, &p);
    for (size_t k = 0; k < m; ++k) {
      q.tfar[i + k] = p.ray.tfar[k];
      q.ngX[i + k] = p.hit.Ng_x[k];
      q.ngY[i + k] = p.hit.Ng_y[k];
      q.ngZ[i + k] = p.hit.Ng_z[k];
      q.u[i + k] = p.hit.u[k];
      q.v[i + k] = p.hit.v[k];
      q.primId[i + k] = p.hit.primID[k];
      q.geomId[i + k] = p.hit.geomID[k];
    }
  }
}

void RayTracer::Occluded(ShadowQueue& q, size_t begin, size_t end, Coherence coherence) const {
  if (end <= begin) return;
  RTCIntersectContext ctx = MakeContext(coherence);
  const size_t n = end - begin;
  if (impl_->api == TraceApi::kStream) {
    RTCRayNp r = BindRays(q, impl_->constants, begin);
    rtcOccludedNp(impl_->scene, &ctx, &r, unsigned(n));
    return;
  }
  if (impl_->api == TraceApi::kSingle) {
    for (size_t i = begin; i < end; ++i) {
      if (!(q.tnear[i] <= q.tfar[i])) continue;  // inactive entry, as the stream call skips it
      RTCRay r1 = MakeRay1({q.orgX[i], q.orgY[i], q.orgZ[i]}, {q.dirX[i], q.dirY[i], q.dirZ[i]}, q.tnear[i], q.tfar[i]);
      rtcOccluded1(impl_->scene, &ctx, &r1);
      q.tfar[i] = r1.tfar;
    }
    return;
  }
  alignas(64) RTCRay16 p;
  alignas(64) int valid[16];
  for (size_t i = begin; i < end; i += 16) {
    const size_t m = std::min<size_t>(16, end - i);
    CopyRaysToPacket(q, i, m, p, valid);
    rtcOccluded16(valid, impl_->scene, &ctx, &p);
    for (size_t k = 0; k < m; ++k) q.tfar[i + k] = p.tfar[k];
  }
}

}  // namespace wf
