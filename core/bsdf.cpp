// The scalar BSDF API: the generic Highway code of core/bsdf_*-inl.h instantiated once, for the
// static target and one lane (as core/warp.cpp). The SIMD entry points live in bsdf_simd.cpp.

#include "core/bsdf.h"

#include <hwy/highway.h>

#include "core/bsdf_dielectric-inl.h"
#include "core/bsdf_diffuse-inl.h"
#include "core/bsdf_microfacet-inl.h"
#include "core/bsdf_mirror-inl.h"
#include "core/bsdf_roughdielectric-inl.h"

#include "core/one_lane.h"

namespace wf {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
namespace wn = wf::HWY_NAMESPACE;
using namespace one_lane;  // D1, V1, Lane, Get

// Lane 0 of a sample struct as the scalar BsdfSample.
BsdfSample ToSample(const wn::BsdfSampleLanes<D1>& s) {
  BsdfSample r;
  r.wo = {Get(s.wox), Get(s.woy), Get(s.woz)};
  r.weight = {Get(s.weightR), Get(s.weightG), Get(s.weightB)};
  r.pdf = Get(s.pdf);
  r.eta = Get(s.eta);
  r.isDelta = !hn::AllFalse(D1(), s.isDelta);
  return r;
}

// Eval and Pdf share one evaluation (the kernels also get both at once); each API function
// keeps its half.
wn::BsdfEvalLanes<D1> EvalLanes(const BsdfDesc& b, Vec3 wi, Vec3 wo) {
  const D1 d;
  const V1 ix = Lane(wi.x), iy = Lane(wi.y), iz = Lane(wi.z);
  const V1 ox = Lane(wo.x), oy = Lane(wo.y), oz = Lane(wo.z);
  switch (b.type) {
    case BsdfType::kDiffuse:
      return wn::EvalPdfDiffuse(d, ix, iy, iz, ox, oy, oz, Lane(b.albedo.r), Lane(b.albedo.g),
                                Lane(b.albedo.b));
    case BsdfType::kMirror:
      return wn::EvalPdfMirror(d);
    case BsdfType::kDielectric:
      return wn::EvalPdfDielectric(d);
    case BsdfType::kMicrofacet:
      return wn::EvalPdfMicrofacet(d, ix, iy, iz, ox, oy, oz, Lane(b.alpha), Lane(b.intIOR),
                                   Lane(b.extIOR), Lane(b.kd.r), Lane(b.kd.g), Lane(b.kd.b));
    case BsdfType::kRoughDielectric:
      return wn::EvalPdfRoughDielectric(d, ix, iy, iz, ox, oy, oz, Lane(b.alpha), Lane(b.intIOR),
                                        Lane(b.extIOR));
  }
  return wn::EvalPdfMirror(d);
}

}  // namespace

// The type switch runs per call: a scalar API for tests and tools, where one switch per sample
// costs nothing next to the maths. The kernels instantiate one loop per type instead.
BsdfSample SampleBsdf(const BsdfDesc& b, Vec3 wi, Vec2 u) {
  const D1 d;
  const V1 ix = Lane(wi.x), iy = Lane(wi.y), iz = Lane(wi.z);
  const V1 u1 = Lane(u.x), u2 = Lane(u.y);
  switch (b.type) {
    case BsdfType::kDiffuse:
      return ToSample(wn::SampleDiffuse(d, ix, iy, iz, u1, u2, Lane(b.albedo.r), Lane(b.albedo.g),
                                        Lane(b.albedo.b)));
    case BsdfType::kMirror:
      return ToSample(wn::SampleMirror(d, ix, iy, iz));
    case BsdfType::kDielectric:
      return ToSample(wn::SampleDielectric(d, ix, iy, iz, u1, u2, Lane(b.intIOR), Lane(b.extIOR)));
    case BsdfType::kMicrofacet:
      return ToSample(wn::SampleMicrofacet(d, ix, iy, iz, u1, u2, Lane(b.alpha), Lane(b.intIOR),
                                           Lane(b.extIOR), Lane(b.kd.r), Lane(b.kd.g),
                                           Lane(b.kd.b)));
    case BsdfType::kRoughDielectric:
      return ToSample(wn::SampleRoughDielectric(d, ix, iy, iz, u1, u2, Lane(b.alpha),
                                                Lane(b.intIOR), Lane(b.extIOR)));
  }
  return {};
}

Color3 EvalBsdf(const BsdfDesc& b, Vec3 wi, Vec3 wo) {
  const wn::BsdfEvalLanes<D1> e = EvalLanes(b, wi, wo);
  return {Get(e.fR), Get(e.fG), Get(e.fB)};
}

float PdfBsdf(const BsdfDesc& b, Vec3 wi, Vec3 wo) { return Get(EvalLanes(b, wi, wo).pdf); }

bool IsDelta(BsdfType type) { return IsDeltaBsdf(type); }

bool IsTransmissive(BsdfType type) {
  return type == BsdfType::kDielectric || type == BsdfType::kRoughDielectric;
}

}  // namespace wf
