#include "kernels/sphere_table.h"

namespace wf {

SphereTable MakeSphereTable(const SceneDesc& scene) {
  SphereTable t;
  for (const MeshDesc& m : scene.meshes) t.count += m.sphere ? 1 : 0;
  if (t.count == 0) return t;
  for (const MeshDesc& m : scene.meshes) {
    t.isSphere.push_back(m.sphere ? 1u : 0u);
    t.cx.push_back(m.sphere ? m.center.x : 0.0f);
    t.cy.push_back(m.sphere ? m.center.y : 0.0f);
    t.cz.push_back(m.sphere ? m.center.z : 0.0f);
    t.radius.push_back(m.sphere ? m.radius : 0.0f);
  }
  return t;
}

}  // namespace wf
