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
  t.emitters = scene.emitters;
  return t;
}

}  // namespace wf
