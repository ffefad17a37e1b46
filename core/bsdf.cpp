// The scalar BSDF API: the generic Highway code of core/bsdf_*-inl.h instantiated once, for the
// static target and one lane (as core/warp.cpp). The SIMD entry points live in bsdf_simd.cpp.

#include "core/bsdf.h"

#include <hwy/highway.h>

#include "core/bsdfs-inl.h"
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

// A BsdfDesc's parameters on one lane.
wn::BsdfParamLanes<D1> ParamsOf(const BsdfDesc& b) {
  return {Lane(b.colour.r), Lane(b.colour.g), Lane(b.colour.b), Lane(b.alpha), Lane(b.intIOR), Lane(b.extIOR)};
}

// Eval and Pdf share one evaluation (the kernels also get both at once); each API function
// keeps its half.
wn::BsdfEvalLanes<D1> EvalLanes(const BsdfDesc& b, Vec3 wi, Vec3 wo) {
  const D1 d;
  return wn::VisitBsdf(
      b.type,
      [&](auto tag) {
        return wn::BsdfOf<decltype(tag)::value>::EvalPdf(d, Lane(wi.x), Lane(wi.y), Lane(wi.z), Lane(wo.x), Lane(wo.y),
                                              Lane(wo.z), ParamsOf(b));
      },
      [] { return wn::BsdfEvalLanes<D1>{Lane(0), Lane(0), Lane(0), Lane(0)}; });
}

}  // namespace

// The type switch runs per call: a scalar API for tests and tools, where one switch per sample
// costs nothing next to the maths. The kernels instantiate one loop per type instead.
BsdfSample SampleBsdf(const BsdfDesc& b, Vec3 wi, Vec2 u) {
  const D1 d;
  return wn::VisitBsdf(
      b.type,
      [&](auto tag) {
        return ToSample(wn::BsdfOf<decltype(tag)::value>::Sample(d, Lane(wi.x), Lane(wi.y), Lane(wi.z), Lane(u.x), Lane(u.y),
                                                      ParamsOf(b)));
      },
      [] { return BsdfSample{}; });
}

Color3 EvalBsdf(const BsdfDesc& b, Vec3 wi, Vec3 wo) {
  const wn::BsdfEvalLanes<D1> e = EvalLanes(b, wi, wo);
  return {Get(e.fR), Get(e.fG), Get(e.fB)};
}

float PdfBsdf(const BsdfDesc& b, Vec3 wi, Vec3 wo) { return Get(EvalLanes(b, wi, wo).pdf); }

std::span<const BsdfParam> BsdfParamsOf(BsdfType type) {
  return wn::VisitBsdf(
      type, [](auto tag) { return std::span<const BsdfParam>(wn::BsdfOf<decltype(tag)::value>::kParams); },
      [] { return std::span<const BsdfParam>(); });
}

bool BsdfReads(BsdfType type, BsdfSlot slot) {
  for (const BsdfParam& p : BsdfParamsOf(type))
    if (p.slot == slot) return true;
  return false;
}

}  // namespace wf
