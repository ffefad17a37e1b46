#include "kernels/plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "core/error.h"
#include "scene/compiled_bsdfs.h"

namespace wf {

const char* StageName(Stage s) {
  switch (s) {
    case Stage::kCameraRays: return "camera-rays";
    case Stage::kTraceClosest: return "trace-closest";
    case Stage::kCompactHits: return "compact-hits";
    case Stage::kResolveHits: return "resolve-hits";
    case Stage::kResolveSphereHits: return "resolve-sphere-hits";
    case Stage::kTextureLookup: return "texture-lookup";
    case Stage::kShadeNormals: return "shade-normals";
    case Stage::kSampleAmbientOcclusion: return "sample-ambient-occlusion";
    case Stage::kSampleSimpleLight: return "sample-simple-light";
    case Stage::kSampleAverageVisibility: return "sample-average-visibility";
    case Stage::kSamplePointLight: return "sample-point-light";
    case Stage::kEmitterHits: return "emitter-hits";
    case Stage::kClassifyHits: return "classify-hits";
    case Stage::kSampleLights: return "sample-lights";
    case Stage::kBsdf: return "bsdf";
    case Stage::kTraceShadowRays: return "trace-shadow-rays";
    case Stage::kContinuePaths: return "continue-paths";
    case Stage::kSplat: return "splat";
  }
  return "?";
}

namespace {

// The path-tracing family: how each Nori integrator weights emission, samples lights and
// continues paths.
bool PathModeFor(const IntegratorDesc& in, PathMode& m) {
  const std::string& t = in.type;
  if (t == "whitted") {
    m = {.emission = EmissionWeight::kAfterDelta, .nextEvent = true, .continueNonDelta = false,
         .deltaContinueProbability = 0.95f, .russianRoulette = false};
  } else if (t == "direct_ems") {
    m = {.emission = EmissionWeight::kAfterDelta, .nextEvent = true, .continueNonDelta = false,
         .deltaContinueProbability = 0.0f, .russianRoulette = false};
  } else if (t == "direct_mats") {
    m = {.emission = EmissionWeight::kAlways, .russianRoulette = false, .maxDepth = 1};
  } else if (t == "direct_mis") {
    m = {.emission = EmissionWeight::kBalance, .nextEvent = true, .misNextEvent = true, .russianRoulette = false,
         .maxDepth = 1};
  } else if (t == "path_mats") {
    m = {.emission = EmissionWeight::kAlways, .maxDepth = in.maxDepth};
  } else if (t == "path_ems") {
    m = {.emission = EmissionWeight::kAfterDelta, .nextEvent = true, .maxDepth = in.maxDepth};
  } else if (t == "path_mis") {
    m = {.emission = EmissionWeight::kBalance, .nextEvent = true, .misNextEvent = true, .maxDepth = in.maxDepth};
  } else {
    return false;
  }
  if (t.rfind("path_", 0) == 0) m.russianRoulette = in.russianRoulette;
  return true;
}

void AddPathStages(Plan& p, const SceneFeatures& f) {
  const PathMode& m = p.mode;
  p.bounce.push_back({Stage::kTraceClosest, Coherence::kCoherent});
  p.bounce.push_back({Stage::kCompactHits});
  p.bounce.push_back({Stage::kResolveHits});
  if (f.hasAreaEmitters) p.bounce.push_back({Stage::kEmitterHits});
  else p.skipped.push_back("emitter-hits: no area emitters");
  p.bounce.push_back({Stage::kClassifyHits});
  const bool lights = m.nextEvent && f.HasEmitters();
  if (lights) p.bounce.push_back({Stage::kSampleLights});
  else p.skipped.push_back(m.nextEvent ? "sample-lights, trace-shadow-rays: no emitters"
                                       : "sample-lights, trace-shadow-rays: the integrator does not sample lights");
  // A type the build left out has no kernel: the loader rejects scenes naming it, but a mesh
  // without a <bsdf> is diffuse, and a SceneDesc can be made in code.
  constexpr BsdfTypeSet compiled = CompiledBsdfTypes();
  for (int t = 0; t < kBsdfTypeCount; ++t) {
    const BsdfType type = BsdfType(t);
    if (f.hasBsdf[size_t(t)] && !compiled[size_t(t)]) throw Error(BsdfNotCompiledMessage(type, compiled));
    if (f.hasBsdf[size_t(t)]) p.bounce.push_back({Stage::kBsdf, Coherence::kIncoherent, type, lights && !IsDeltaBsdf(type)});
    else if (!compiled[size_t(t)])
      p.skipped.push_back(fmt::format("bsdf {}: not compiled into this build", BsdfTypeName(type)));
    else p.skipped.push_back(fmt::format("bsdf {}: not in the scene", BsdfTypeName(type)));
  }
  // Shadow rays from the camera's hits start at neighbouring points (pixel order) and end on
  // one light, which Embree's coherent mode traces faster; later bounces scatter them, so the
  // scheduler traces every bounce after the first incoherent (docs/performance.md).
  if (lights) p.bounce.push_back({Stage::kTraceShadowRays, Coherence::kCoherent});
  p.bounce.push_back({Stage::kContinuePaths});
  if (m.maxDepth >= 0 && !m.emittersToHit)
    p.skipped.push_back("the rays leaving the last scattering vertex: no area emitters for them to hit");
}

// The analytic spheres' work, only for scenes that have spheres: their hits resolved before
// resolve-hits, and the tracing and light-sampling steps marked.
void AddSphereStages(Plan& p, const SceneFeatures& f) {
  if (f.sphereCount == 0) return;
  p.mode.spheres = true;
  std::vector<PlanStep> bounce;
  for (PlanStep s : p.bounce) {
    if (s.stage == Stage::kResolveHits) bounce.push_back({Stage::kResolveSphereHits});
    if (s.stage == Stage::kTraceClosest || s.stage == Stage::kTraceShadowRays) s.spheres = true;
    if (s.stage == Stage::kSampleLights) s.spheres = f.hasSphereEmitters;
    bounce.push_back(s);
  }
  p.bounce = std::move(bounce);
}

// Texture lookups, only for scenes with a textured BSDF and plans whose stages read a BSDF's
// colour (BSDF kernels, the direct integrator's point lights): right after resolve-hits.
void AddTextureStages(Plan& p, const SceneFeatures& f) {
  if (f.texturedMeshes == 0) return;
  const bool reads = std::any_of(p.bounce.begin(), p.bounce.end(), [](const PlanStep& s) {
    return s.stage == Stage::kBsdf || s.stage == Stage::kSamplePointLight;
  });
  if (!reads) {
    p.skipped.push_back(fmt::format("texture-lookup: the '{}' integrator reads no BSDF colour", p.integrator));
    return;
  }
  p.mode.textures = true;
  const auto resolve = std::find_if(p.bounce.begin(), p.bounce.end(),
                                    [](const PlanStep& s) { return s.stage == Stage::kResolveHits; });
  p.bounce.insert(resolve + 1, PlanStep{Stage::kTextureLookup});
}

Plan MakeStagePlan(const IntegratorDesc& integrator, const SceneFeatures& features);

}  // namespace

Plan MakePlan(const IntegratorDesc& integrator, const SceneFeatures& features) {
  Plan p = MakeStagePlan(integrator, features);
  AddSphereStages(p, features);
  AddTextureStages(p, features);
  return p;
}

namespace {

Plan MakeStagePlan(const IntegratorDesc& integrator, const SceneFeatures& features) {
  Plan p;
  p.integrator = integrator.type;
  p.camera = {{Stage::kCameraRays}};
  p.finish = {{Stage::kSplat}};
  const PlanStep trace{Stage::kTraceClosest, Coherence::kCoherent};
  const PlanStep resolve{Stage::kResolveHits};
  if (integrator.type == "normals") {
    p.bounce = {trace, resolve, {Stage::kShadeNormals}};
    p.maxBounces = 1;
  } else if (integrator.type == "ao") {
    p.bounce = {trace, resolve, {Stage::kSampleAmbientOcclusion}, {Stage::kTraceShadowRays, Coherence::kIncoherent}};
    p.maxBounces = 1;
  } else if (integrator.type == "simple") {
    // All shadow rays converge on one point: coherent.
    p.bounce = {trace, resolve, {Stage::kSampleSimpleLight}, {Stage::kTraceShadowRays, Coherence::kCoherent}};
    p.maxBounces = 1;
  } else if (integrator.type == "av") {
    // Every ray leaves a different point in a different direction: incoherent.
    p.bounce = {trace, resolve, {Stage::kSampleAverageVisibility}, {Stage::kTraceShadowRays, Coherence::kIncoherent}};
    p.maxBounces = 1;
  } else if (integrator.type == "direct") {
    // One light at a time, each with its own shadow rays (converging on it: coherent).
    p.bounce = {trace, resolve};
    for (uint32_t e : features.pointEmitters) {
      PlanStep light{Stage::kSamplePointLight};
      light.light = e;
      p.bounce.push_back(light);
      p.bounce.push_back({Stage::kTraceShadowRays, Coherence::kCoherent});
    }
    p.maxBounces = 1;
    if (features.pointEmitters.empty()) p.skipped.push_back("sample-point-light, trace-shadow-rays: no point emitters");
    if (features.hasAreaEmitters)
      p.skipped.push_back("emitter stages: the 'direct' integrator ignores area emitters");
    return p;
  } else if (PathModeFor(integrator, p.mode)) {
    p.mode.emittersToHit = features.hasAreaEmitters;
    p.mode.refraction = features.HasTransmissiveBsdf();
    AddPathStages(p, features);
    return p;
  } else {
    throw Error(fmt::format("{}: unknown integrator '{}'", integrator.where.ToString(), integrator.type));
  }
  if (features.HasEmitters())
    p.skipped.push_back(fmt::format("emitter stages: the '{}' integrator ignores the scene's emitters", integrator.type));
  return p;
}

}  // namespace

std::string StepName(const PlanStep& step) {
  std::string name = StageName(step.stage);
  if (step.stage == Stage::kBsdf) name += std::string(" ") + BsdfTypeName(step.bsdf);
  if (step.stage == Stage::kSamplePointLight) name += fmt::format(" {}", step.light);
  if (step.spheres) name += step.stage == Stage::kSampleLights ? " +sphere-lights" : " +spheres";
  return name;
}

std::string DescribePlan(const Plan& p) {
  std::string s = fmt::format("integrator {}: per wavefront\n", p.integrator);
  for (const PlanStep& st : p.camera) s += fmt::format("  {}\n", StageName(st.stage));
  if (p.maxBounces < (1 << 20)) s += fmt::format("  per bounce (at most {}):\n", p.maxBounces);
  else s += "  per bounce, while paths are alive:\n";
  for (const PlanStep& st : p.bounce) {
    std::string extra;
    if (st.stage == Stage::kTraceClosest)
      extra = st.coherence == Coherence::kCoherent ? " (coherent at the camera, then incoherent)" : " (incoherent)";
    if (st.stage == Stage::kTraceShadowRays)
      extra = st.coherence == Coherence::kIncoherent ? " (incoherent)"
              : p.maxBounces > 1                     ? " (coherent from the camera's hits, then incoherent)"
                                                     : " (coherent)";
    s += fmt::format("    {}{}\n", StepName(st), extra);
  }
  for (const PlanStep& st : p.finish) s += fmt::format("  {}\n", StageName(st.stage));
  for (const std::string& why : p.skipped) s += fmt::format("  skipped: {}\n", why);
  return s;
}

}  // namespace wf
