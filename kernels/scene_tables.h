#pragma once
// Flat, read-only views of the scene that kernels index by Embree's geomID and primID.
// Built once per render from the SceneDesc; kernels receive this, never the whole scene.

#include <array>
#include <cstdint>
#include <vector>

#include "scene/scene_desc.h"

namespace wf {

/// One mesh as kernels see it (geomID = index in SceneTables::meshes).
struct MeshView {
  const Vec3* positions = nullptr;
  const Vec3* normals = nullptr;  ///< null when the mesh has no vertex normals
  const uint32_t* indices = nullptr;
  uint32_t triangleCount = 0;
  int bsdf = -1;     ///< index into SceneTables::bsdfs
  int emitter = -1;  ///< index into SceneTables::emitters, or -1
};

/// One emitter as the light-sampling and emitter-hit kernels see it.
struct EmitterView {
  EmitterType type = EmitterType::kArea;
  Color3 radiance;                        ///< area: emitted radiance (on the side its normal faces)
  int mesh = -1;                          ///< area: the emitting mesh
  const DiscretePdf* triangles = nullptr; ///< area: triangle choice by area
  float area = 0;                         ///< area: total surface area
  Vec3 position;                          ///< point
  Color3 intensity;                       ///< point: power / (4 pi), W/sr
};

/// Everything kernels read about the scene.
struct SceneTables {
  std::vector<MeshView> meshes;
  std::vector<BsdfDesc> bsdfs;
  std::vector<EmitterView> emitters;
  /// BsdfType of each mesh's BSDF (by geomID): one load for the per-type classification.
  std::vector<uint8_t> meshBsdfType;
  /// Lights are picked uniformly (Nori): probability 1 / emitters.size().
  float emitterPickPdf = 0;
  /// > 0: rays leave surfaces offset by this fixed distance along the normal instead of by the
  /// hit point's error bound (an accuracy-versus-time knob, `render --fixed-offset`).
  float fixedRayOffset = 0;
};

/// Views into `scene` (which must outlive the tables).
SceneTables MakeSceneTables(const SceneDesc& scene);

}  // namespace wf
