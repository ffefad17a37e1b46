#include "tests/reference_path_tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/bsdf.h"
#include "core/frame.h"
#include "core/sampler.h"
#include "core/texture.h"
#include "core/warp.h"
#include "kernels/camera_rays.h"
#include "kernels/ray_offset.h"
#include "kernels/sample_dims.h"
#include "kernels/sphere_lanes.h"

namespace wf::test {
namespace {

struct Surface {
  Vec3 p, ng, ns;
  float err = 0;
  const MeshView* mesh = nullptr;
  float u = 0, v = 0;  ///< what the hit's u, v columns hold: barycentrics, or a sphere's uv
};

// A hit on an analytic sphere: the one-lane version of resolve-sphere-hits' maths.
Surface ResolveSphere(const SceneTables& t, const RayTracer::Hit& h, Vec3 o, Vec3 dir) {
  Surface s;
  s.mesh = &t.meshes[h.geomId];
  const SphereTable& sp = t.spheres;
  const SphereSurface ss = SphereSurfaceOne({sp.cx[h.geomId], sp.cy[h.geomId], sp.cz[h.geomId]}, sp.radius[h.geomId],
                                            o + dir * h.t);
  s.p = ss.p;
  s.ng = s.ns = ss.n;
  s.err = ss.err;
  s.u = ss.u;
  s.v = ss.v;
  return s;
}

Surface Resolve(const SceneTables& t, const RayTracer::Hit& h, Vec3 o, Vec3 dir) {
  if (!t.spheres.isSphere.empty() && t.spheres.isSphere[h.geomId]) return ResolveSphere(t, h, o, dir);
  Surface s;
  s.mesh = &t.meshes[h.geomId];
  s.u = h.u;
  s.v = h.v;
  const uint32_t* tri = s.mesh->indices + 3 * size_t(h.primId);
  const Vec3 p0 = s.mesh->positions[tri[0]], p1 = s.mesh->positions[tri[1]], p2 = s.mesh->positions[tri[2]];
  const float b1 = h.u, b2 = h.v, b0 = 1 - b1 - b2;
  s.p = p0 * b0 + p1 * b1 + p2 * b2;
  const Vec3 n = Cross(p1 - p0, p2 - p0);
  s.ng = Length(n) > 0 ? Normalize(n) : -dir;
  s.ns = s.ng;
  if (s.mesh->normals) {
    const Vec3 m = s.mesh->normals[tri[0]] * b0 + s.mesh->normals[tri[1]] * b1 + s.mesh->normals[tri[2]] * b2;
    if (Length(m) > 0) s.ns = Normalize(m);
  }
  s.err = HitPointError(p0, p1, p2, b0, b1, b2, s.ng);
  return s;
}

// Light sample as SampleLights draws it: direction, distance, Le / pdf, pdf (0 for points).
struct LightSample {
  Vec3 y, dir;
  float dist = 0, pdf = 0;
  Color3 leOverPdf;
  bool valid = false;
  bool aimFromOrigin = false;  ///< spheres: the shadow ray aims at y from its offset origin
};

LightSample SampleLight(const SceneTables& t, Vec3 x, const std::array<float, 4>& u) {
  LightSample ls;
  const size_t n = t.emitters.size();
  const EmitterView& e = t.emitters[std::min(size_t(u[0] * float(n)), n - 1)];
  if (e.type == EmitterType::kPoint) {
    ls.y = e.position;
    ls.dist = Length(ls.y - x);
    ls.leOverPdf = e.intensity * (1.0f / (ls.dist * ls.dist * t.emitterPickPdf));
  } else if (!t.spheres.isSphere.empty() && t.spheres.isSphere[size_t(e.mesh)]) {
    // Uniform by area on the whole sphere; points facing away give nothing (one-sided).
    const size_t g = size_t(e.mesh);
    Vec3 nl;
    SphereLightPointOne({t.spheres.cx[g], t.spheres.cy[g], t.spheres.cz[g]}, t.spheres.radius[g], u[1], u[2], &ls.y,
                        &nl);
    ls.dist = Length(ls.y - x);
    const float cosL = ls.dist > 0 ? -Dot(nl, ls.y - x) / ls.dist : 0;
    ls.pdf = cosL > 0 ? t.emitterPickPdf * ls.dist * ls.dist / (e.area * cosL) : 0;
    ls.leOverPdf = ls.pdf > 0 && std::isfinite(ls.pdf) ? e.radiance * (1 / ls.pdf) : Color3(0);
    ls.aimFromOrigin = true;
  } else {
    float u1 = u[1];
    const size_t tri = e.triangles->SampleReuse(u1);
    const Vec2 b = SquareToUniformTriangle({u1, u[2]});
    const MeshView& m = t.meshes[size_t(e.mesh)];
    const uint32_t* idx = m.indices + 3 * tri;
    const Vec3 p0 = m.positions[idx[0]], p1 = m.positions[idx[1]], p2 = m.positions[idx[2]];
    const float b0 = b.x, b1 = b.y, b2 = 1 - b0 - b1;
    ls.y = p0 * b0 + p1 * b1 + p2 * b2;
    Vec3 nl = Cross(p1 - p0, p2 - p0);
    if (m.normals) nl = m.normals[idx[0]] * b0 + m.normals[idx[1]] * b1 + m.normals[idx[2]] * b2;
    nl = Length(nl) > 0 ? Normalize(nl) : Vec3{};
    ls.dist = Length(ls.y - x);
    const float cosL = ls.dist > 0 ? -Dot(nl, ls.y - x) / ls.dist : 0;
    ls.pdf = cosL > 0 ? t.emitterPickPdf * ls.dist * ls.dist / (e.area * cosL) : 0;
    ls.leOverPdf = ls.pdf > 0 && std::isfinite(ls.pdf) ? e.radiance * (1 / ls.pdf) : Color3(0);
  }
  ls.valid = ls.dist > 0 && !IsBlack(ls.leOverPdf) && IsFinite(ls.leOverPdf);
  if (ls.valid) ls.dir = (ls.y - x) / ls.dist;
  return ls;
}

}  // namespace

Color3 ReferenceSample(const SceneTables& t, const RayTracer& tracer, const CameraModel& cam, const PathMode& mode,
                       const Sampler& sampler, int px, int py, uint32_t sample) {
  const uint32_t pixel = uint32_t(py) * uint32_t(cam.width) + uint32_t(px);
  const auto uc = Sample4(sampler, kCameraLayout, pixel, sample, kCameraGroup);
  const CameraRay cr = GenerateCameraRay(cam, {float(px) + uc[0], float(py) + uc[1]}, {uc[2], uc[3]});
  Vec3 o = cr.origin, d = cr.direction;
  float tnear = cr.tnear, tfar = cr.tfar;
  Color3 L(0.0f), beta(1.0f);
  float eta = 1, prevPdf = 0;
  bool prevDelta = true;
  for (uint32_t depth = 0;; ++depth) {
    RayTracer::Hit h;
    if (!tracer.IntersectOne(o, d, tnear, tfar, &h)) break;
    const Surface s = Resolve(t, h, o, d);
    // Emission, weighted as the integrator asks.
    if (s.mesh->emitter >= 0) {
      const EmitterView& e = t.emitters[size_t(s.mesh->emitter)];
      const float cosL = -Dot(s.ns, d);
      if (cosL > 0) {
        float w = 1;
        if (depth > 0 && !prevDelta) {
          if (mode.emission == EmissionWeight::kAfterDelta) w = 0;
          if (mode.emission == EmissionWeight::kBalance) {
            const float pl = t.emitterPickPdf * h.t * h.t / (e.area * cosL);
            w = prevPdf + pl > 0 ? prevPdf / (prevPdf + pl) : 0;
          }
        }
        L += beta * e.radiance * w;
      }
    }
    if (!BouncesLeft(mode, depth)) break;
    BsdfDesc bsdf = t.bsdfs[size_t(s.mesh->bsdf)];
    // A textured colour, as texture-lookup finds it (core/texture.h, one lane).
    if (mode.textures) bsdf.colour = SurfaceColour(t.textures, h.geomId, h.primId, s.u, s.v);
    const Frame f = Frame::FromNormal(s.ns);
    const Vec3 wi = f.ToLocal(-d);
    // Next-event estimation.
    if (mode.nextEvent && !t.emitters.empty() && !IsDeltaBsdf(bsdf.type)) {
      const LightSample ls = SampleLight(t, s.p, Sample4(sampler, kLightLayout, pixel, sample, LightGroup(depth)));
      if (ls.valid) {
        const Vec3 so = OffsetRayOrigin(s.p, s.ng, s.err, ls.dir);
        const Vec3 sd = ls.aimFromOrigin ? Normalize(ls.y - so) : ls.dir;
        const Vec3 wl = f.ToLocal(sd);
        const float pb = PdfBsdf(bsdf, wi, wl);
        const float w = mode.misNextEvent && ls.pdf > 0 ? ls.pdf / (ls.pdf + pb) : 1;
        const Color3 c = beta * EvalBsdf(bsdf, wi, wl) * ls.leOverPdf * (std::fabs(wl.z) * w);
        if (!IsBlack(c) && IsFinite(c) && !tracer.OccludedOne(so, sd, 0, Length(ls.y - so) * (1 - 0x1p-12f)))
          L += c;
      }
    }
    // Continuation.
    const auto ub = Sample4(sampler, kBsdfLayout, pixel, sample, BsdfGroup(depth));
    const BsdfSample bs = SampleBsdf(bsdf, wi, {ub[0], ub[1]});
    float scale = 1;
    bool go = bs.isDelta ? true : mode.continueNonDelta;
    if (bs.isDelta && mode.deltaContinueProbability < 1) {
      go = ub[2] < mode.deltaContinueProbability;
      scale = 1 / mode.deltaContinueProbability;
    }
    const Color3 w = bs.weight * scale;
    if (!go || IsBlack(w) || !IsFinite(w)) break;
    beta = beta * w;
    eta *= bs.eta;
    prevPdf = bs.pdf;
    prevDelta = bs.isDelta;
    d = Normalize(f.ToWorld(bs.wo));
    o = OffsetRayOrigin(s.p, s.ng, s.err, d);
    tnear = 0;
    tfar = std::numeric_limits<float>::infinity();
    if (mode.russianRoulette && depth >= kRouletteDepth) {
      const float p = std::min(MaxComponent(beta) * eta * eta, kRouletteMaxProbability);
      if (!(ub[3] < p)) break;
      beta = beta / p;
    }
  }
  return L;
}

}  // namespace wf::test
