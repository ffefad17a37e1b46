#include "scene/scene_features.h"

#include <fmt/format.h>

namespace wf {

SceneFeatures ComputeSceneFeatures(const SceneDesc& scene) {
  SceneFeatures f;
  // Only BSDFs that some mesh uses count: an unused <bsdf> costs no kernel.
  for (const MeshDesc& m : scene.meshes) {
    f.triangleCount += m.TriangleCount();
    f.sphereCount += m.sphere ? 1 : 0;
    if (m.sphere && m.emitter >= 0) f.hasSphereEmitters = true;
    if (m.bsdf >= 0) f.hasBsdf[size_t(scene.bsdfs[size_t(m.bsdf)].type)] = true;
    if (m.bsdf >= 0 && scene.bsdfs[size_t(m.bsdf)].texture >= 0) ++f.texturedMeshes;
  }
  f.meshCount = scene.meshes.size();
  for (size_t i = 0; i < scene.emitters.size(); ++i) {
    const EmitterDesc& e = scene.emitters[i];
    if (e.type == EmitterType::kArea) f.hasAreaEmitters = true;
    if (e.type == EmitterType::kPoint) f.hasPointEmitters = true;
    if (e.type == EmitterType::kPoint) f.pointEmitters.push_back(uint32_t(i));
  }
  f.emitterCount = scene.emitters.size();
  f.hasThinLens = scene.camera.apertureRadius > 0;
  return f;
}

std::string SceneFeatures::ToString() const {
  std::string bsdfs;
  for (int t = 0; t < kBsdfTypeCount; ++t)
    if (hasBsdf[size_t(t)]) bsdfs += std::string(bsdfs.empty() ? "" : " ") + BsdfTypeName(BsdfType(t));
  return fmt::format("bsdfs: {}; emitters: {}{}{}; meshes: {}; triangles: {}{}{}",
                     bsdfs.empty() ? "none" : bsdfs, emitterCount,
                     hasAreaEmitters ? " area" : "", hasPointEmitters ? " point" : "", meshCount,
                     triangleCount, sphereCount ? fmt::format("; spheres: {}", sphereCount) : "",
                     hasThinLens ? "; thin lens" : "") +
         (texturedMeshes ? fmt::format("; textured meshes: {}", texturedMeshes) : "");
}

}  // namespace wf
