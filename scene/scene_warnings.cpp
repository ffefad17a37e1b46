#include "scene/scene_warnings.h"

#include <fmt/format.h>

namespace wf {
namespace {

/// Which emitters an integrator can see.
enum class Lights {
  kNone,      ///< normals, ao, simple: no scene emitters needed
  kAreaOnly,  ///< BSDF sampling alone (direct_mats, path_mats) never hits a point light
  kAny,       ///< light sampling reaches every emitter
};

Lights LightsSeenBy(const std::string& integrator) {
  for (const char* none : {"normals", "ao", "simple"})
    if (integrator == none) return Lights::kNone;
  if (integrator == "direct_mats" || integrator == "path_mats") return Lights::kAreaOnly;
  return Lights::kAny;
}

bool Emits(const EmitterDesc& e) {
  const Color3& c = e.type == EmitterType::kArea ? e.radiance : e.power;
  return c.r > 0 || c.g > 0 || c.b > 0;
}

}  // namespace

std::vector<std::string> SceneWarnings(const SceneDesc& scene) {
  std::vector<std::string> warnings;
  const std::string& integrator = scene.integrator.type;
  size_t triangles = 0;
  for (const MeshDesc& m : scene.meshes) triangles += m.TriangleCount();
  if (triangles == 0)
    warnings.push_back(fmt::format("{}: the scene has no mesh: every camera ray misses, so {} renders black",
                                   scene.file, integrator));
  const Lights seen = LightsSeenBy(integrator);
  if (seen == Lights::kNone) return warnings;
  size_t emitting = 0, emittingArea = 0;
  for (const EmitterDesc& e : scene.emitters)
    if (Emits(e)) ++emitting, emittingArea += e.type == EmitterType::kArea;
  if (scene.emitters.empty())
    warnings.push_back(fmt::format("{}: the scene has no emitter: {} lights the image by emitters only, so it "
                                   "renders black",
                                   scene.file, integrator));
  else if (emitting == 0)
    warnings.push_back(fmt::format("{}: every emitter has zero radiance or power, so {} renders black", scene.file,
                                   integrator));
  else if (seen == Lights::kAreaOnly && emittingArea == 0)
    warnings.push_back(fmt::format("{}: the scene has only point lights, which {} cannot hit (it samples BSDFs "
                                   "only), so it renders black; path_ems or path_mis sample them",
                                   scene.file, integrator));
  return warnings;
}

}  // namespace wf
