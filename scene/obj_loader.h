#pragma once
// Wavefront OBJ meshes, read the way Nori's loader reads them: a vertex is a distinct
// (position, uv, normal) index triple, so normals and uvs end up per vertex; polygons are
// fan-split into triangles; an attribute that some face corners lack is dropped for the whole
// mesh. Materials (mtllib/usemtl) are ignored: BSDFs come from the scene file.

#include <string>
#include <vector>

#include "core/transform.h"
#include "scene/scene_desc.h"

namespace wf {

/// Reads `path` into `mesh` in world space: positions by `toWorld`, normals by its inverse
/// transpose and then normalised. Fills filename, positions, normals, uvs, indices,
/// triangleAreas and surfaceArea; leaves bsdf, emitter and where alone. Reader warnings are
/// appended to `warnings` (nothing is printed). Throws wf::Error whose message is the bare
/// reason ("No such file or directory", "face 3 refers to vertex 9 of 4"); the caller adds
/// the scene location.
void LoadObjMesh(const std::string& path, const Transform& toWorld, MeshDesc& mesh,
                 std::vector<std::string>& warnings);

/// Recomputes triangleAreas (normalised, one entry per triangle) and surfaceArea from the
/// world-space positions and indices.
void ComputeTriangleAreas(MeshDesc& mesh);

}  // namespace wf
