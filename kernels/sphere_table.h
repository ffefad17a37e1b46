#pragma once
// The analytic spheres as kernels read them: per geomID whether the geometry is a sphere, and
// its centre and radius, as columns lanes index by their hit's geomID.

#include <cstdint>
#include <vector>

#include "scene/scene_desc.h"

namespace wf {

/// Per geomID (= mesh index): isSphere 1 for a sphere, 0 for a triangle mesh; centre and
/// radius (0 for triangle meshes). Empty columns when the scene has no spheres.
struct SphereTable {
  std::vector<uint32_t> isSphere;
  std::vector<float> cx, cy, cz, radius;
  size_t count = 0;  ///< spheres in the scene
};

SphereTable MakeSphereTable(const SceneDesc& scene);

}  // namespace wf
