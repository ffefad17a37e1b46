#pragma once
// The ETH edition's analytic sphere (<mesh type="sphere">) as a MeshDesc without triangles.

#include "scene/scene_desc.h"

namespace wf {

/// Makes `mesh` the sphere of `center` and `radius` (> 0): no triangles, surface area
/// 4 pi r^2, and a one-entry "triangle" choice so light sampling's choice pass leaves the
/// sphere's samples unchanged (DiscretePdf::SampleReuse of one entry of weight 1).
void MakeSphereMesh(Vec3 center, float radius, MeshDesc& mesh);

}  // namespace wf
