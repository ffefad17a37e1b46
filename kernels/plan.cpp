#include "kernels/plan.h"

#include <fmt/format.h>

#include "core/error.h"

namespace wf {

const char* StageName(Stage s) {
  switch (s) {
    case Stage::kCameraRays: return "camera-rays";
    case Stage::kTraceClosest: return "trace-closest";
    case Stage::kResolveHits: return "resolve-hits";
    case Stage::kShadeNormals: return "shade-normals";
    case Stage::kSampleAmbientOcclusion: return "sample-ambient-occlusion";
    case Stage::kSampleSimpleLight: return "sample-simple-light";
    case Stage::kTraceShadowRays: return "trace-shadow-rays";
    case Stage::kSplat: return "splat";
  }
  return "?";
}

Plan MakePlan(const IntegratorDesc& integrator, const SceneFeatures& features) {
  Plan p;
  p.integrator = integrator.type;
  p.camera = {{Stage::kCameraRays}};
  p.finish = {{Stage::kSplat}};
  const PlanStep trace{Stage::kTraceClosest, Coherence::kCoherent};
  const PlanStep resolve{Stage::kResolveHits};
  if (integrator.type == "normals") {
    p.bounce = {trace, resolve, {Stage::kShadeNormals}};
  } else if (integrator.type == "ao") {
    p.bounce = {trace, resolve, {Stage::kSampleAmbientOcclusion},
                {Stage::kTraceShadowRays, Coherence::kIncoherent}};
  } else if (integrator.type == "simple") {
    // All shadow rays converge on one point: coherent.
    p.bounce = {trace, resolve, {Stage::kSampleSimpleLight},
                {Stage::kTraceShadowRays, Coherence::kCoherent}};
  } else {
    throw Error(fmt::format("{}: integrator '{}' is not implemented yet (available: normals, ao, simple)",
                            integrator.where.ToString(), integrator.type));
  }
  if (features.HasEmitters())
    p.skipped.push_back(fmt::format("emitter stages: the '{}' integrator ignores the scene's emitters",
                                    integrator.type));
  return p;
}

std::string DescribePlan(const Plan& p) {
  std::string s = fmt::format("integrator {}: per wavefront\n", p.integrator);
  for (const PlanStep& st : p.camera) s += fmt::format("  {}\n", StageName(st.stage));
  s += fmt::format("  per bounce (at most {}):\n", p.maxBounces);
  for (const PlanStep& st : p.bounce) {
    const bool traces = st.stage == Stage::kTraceClosest || st.stage == Stage::kTraceShadowRays;
    s += fmt::format("    {}{}\n", StageName(st.stage),
                     traces ? (st.coherence == Coherence::kCoherent ? " (coherent)" : " (incoherent)") : "");
  }
  for (const PlanStep& st : p.finish) s += fmt::format("  {}\n", StageName(st.stage));
  for (const std::string& why : p.skipped) s += fmt::format("  skipped: {}\n", why);
  return s;
}

}  // namespace wf
