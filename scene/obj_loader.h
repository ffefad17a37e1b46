#pragma once
// Wavefront OBJ meshes, read the way Nori's loader reads them: a vertex is a distinct
// (position, uv, normal) index triple, so normals and uvs end up per vertex; polygons are
// fan-split into triangles; an attribute that some face corners lack is dropped for the whole
// mesh. Materials (mtllib/usemtl) are ignored: BSDFs come from the scene file.
// Stricter than tinyobjloader alone, which reads a coordinate it cannot parse ("nan", "1e",
// a missing one) as 0: every coordinate of a v, vn or vt line must be a number, and every
// position, normal and uv a finite float, or the error names the line.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/transform.h"
#include "scene/scene_desc.h"

namespace wf {

/// Mesh files larger than this are refused before they are read (an OBJ of 4 GiB holds some
/// 100 million triangles). A file that does not fit in memory is refused below this size too.
inline constexpr uint64_t kMaxMeshFileBytes = uint64_t(4) << 30;

/// Reads `path` into `mesh` in world space: positions by `toWorld`, normals by its inverse
/// transpose and then normalised. Fills filename, positions, normals, uvs, indices,
/// triangleAreas and surfaceArea; leaves bsdf, emitter and where alone. Reader warnings are
/// appended to `warnings` (nothing is printed). Refuses what is not a regular file (a
/// directory, /dev/zero, a FIFO), a file above kMaxMeshFileBytes or beyond the machine's memory
/// (core/memory_budget.h), and one that grows while read. Throws wf::Error whose message is the
/// bare reason ("No such file or directory", "line 7: face 3 refers to position 9 of 4"); the
/// caller adds the scene location.
void LoadObjMesh(const std::string& path, const Transform& toWorld, MeshDesc& mesh,
                 std::vector<std::string>& warnings);

/// LoadObjMesh on OBJ text already in memory; `mesh.filename` is set to `name`.
void ParseObjMesh(std::string_view text, const std::string& name, const Transform& toWorld, MeshDesc& mesh,
                  std::vector<std::string>& warnings);

/// The area of triangle `t` of `mesh` (world space).
float TriangleArea(const MeshDesc& mesh, size_t t);

/// Recomputes triangleAreas (normalised, one entry per triangle) and surfaceArea from the
/// world-space positions and indices.
void ComputeTriangleAreas(MeshDesc& mesh);

}  // namespace wf
