#include "kernels/scene_tables.h"

namespace wf {

SceneTables MakeSceneTables(const SceneDesc& scene) {
  SceneTables t;
  t.meshes.reserve(scene.meshes.size());
  for (const MeshDesc& m : scene.meshes) {
    MeshView v;
    v.positions = m.positions.data();
    v.normals = m.normals.empty() ? nullptr : m.normals.data();
    v.indices = m.indices.data();
    v.triangleCount = uint32_t(m.TriangleCount());
    v.bsdf = m.bsdf;
    v.emitter = m.emitter;
    t.meshes.push_back(v);
  }
  t.bsdfs = scene.bsdfs;
  for (const MeshView& v : t.meshes) t.meshBsdfType.push_back(uint8_t(t.bsdfs[size_t(v.bsdf)].type));
  for (const EmitterDesc& e : scene.emitters) {
    EmitterView v;
    v.type = e.type;
    v.radiance = e.radiance;
    v.mesh = e.mesh;
    if (e.type == EmitterType::kArea) {
      const MeshDesc& m = scene.meshes[size_t(e.mesh)];
      v.triangles = &m.triangleAreas;
      v.area = m.surfaceArea;
    }
    v.position = e.position;
    v.intensity = e.power * kInvFourPi;
    t.emitters.push_back(v);
  }
  t.emitterPickPdf = t.emitters.empty() ? 0.0f : 1.0f / float(t.emitters.size());
  return t;
}

}  // namespace wf
