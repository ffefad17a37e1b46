#pragma once
// What a scene contains, so the renderer runs only the stages it needs: a BSDF kernel only for
// BSDF types present, light sampling only with emitters, and so on.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene_desc.h"

namespace wf {

/// Summary of a scene's contents, derived once after loading.
struct SceneFeatures {
  std::array<bool, kBsdfTypeCount> hasBsdf{};  ///< indexed by BsdfType
  bool hasAreaEmitters = false;
  bool hasPointEmitters = false;
  bool hasThinLens = false;
  size_t emitterCount = 0;
  std::vector<uint32_t> pointEmitters;  ///< indices of the point emitters in SceneDesc::emitters
  size_t meshCount = 0;
  size_t triangleCount = 0;
  size_t sphereCount = 0;         ///< analytic spheres (sphere intersection and resolution)
  bool hasSphereEmitters = false; ///< an area emitter on a sphere (sphere light sampling)
  size_t texturedMeshes = 0;      ///< meshes whose BSDF's colour is a texture (texture lookups)

  bool Has(BsdfType t) const { return hasBsdf[size_t(t)]; }
  /// Whether a type present refracts (the paths' eta can change).
  bool HasTransmissiveBsdf() const {
    for (int t = 0; t < kBsdfTypeCount; ++t)
      if (hasBsdf[size_t(t)] && IsTransmissiveBsdf(BsdfType(t))) return true;
    return false;
  }
  bool HasEmitters() const { return hasAreaEmitters || hasPointEmitters; }
  /// One line, e.g. "bsdfs: diffuse mirror; emitters: 1 area; triangles: 1234".
  std::string ToString() const;
};

SceneFeatures ComputeSceneFeatures(const SceneDesc& scene);

}  // namespace wf
