#include "scene/sphere_mesh.h"

#include "core/vec.h"

namespace wf {

void MakeSphereMesh(Vec3 center, float radius, MeshDesc& mesh) {
  mesh.sphere = true;
  mesh.center = center;
  mesh.radius = radius;
  mesh.filename.clear();
  mesh.surfaceArea = 4.0f * kPi * radius * radius;
  mesh.triangleAreas = DiscretePdf();
  mesh.triangleAreas.Append(1.0f);
  mesh.triangleAreas.Normalize();
}

}  // namespace wf
