#include "scene/obj_loader.h"

#include <tiny_obj_loader.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "core/error.h"

namespace wf {
namespace {

/// One OBJ vertex: indices of position, uv and normal (-1 when absent or dropped).
struct VertexKey {
  int p, uv, n;
  bool operator==(const VertexKey& o) const { return p == o.p && uv == o.uv && n == o.n; }
};

struct VertexKeyHash {
  size_t operator()(const VertexKey& k) const {
    uint64_t h = uint64_t(uint32_t(k.p)) * 0x9E3779B97F4A7C15ull;
    h ^= (uint64_t(uint32_t(k.uv)) + 0x7F4A7C15ull + (h << 6) + (h >> 2));
    h ^= (uint64_t(uint32_t(k.n)) + 0x9E3779B9ull + (h << 6) + (h >> 2));
    return size_t(h);
  }
};

/// Splits tinyobjloader's multi-line warning text into single lines. "usemtl of an unknown
/// material" is dropped: we skip mtllib on purpose, so every usemtl would warn.
void AddWarnings(const std::string& text, std::vector<std::string>& warnings) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const bool unknownMaterial =
        line.rfind("material [", 0) == 0 && line.find("not found in .mtl") != std::string::npos;
    // "." alone: tinyobjloader writes "Degenerated face found\n." (sic).
    if (!line.empty() && line != "." && !unknownMaterial) warnings.push_back(line);
  }
}

/// Reads the file with tinyobjloader, from a stream we opened ourselves so that a missing
/// file gives the system's reason and mtllib lines are skipped (no MaterialReader).
void ReadObj(const std::string& path, tinyobj::attrib_t& attrib, std::vector<tinyobj::shape_t>& shapes,
             std::vector<std::string>& warnings) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error("Is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(errno != 0 ? std::strerror(errno) : "cannot open file");
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  // triangulate = false: we fan-split ourselves, like Nori, instead of tinyobj's ear clipping.
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, nullptr,
                                   /*triangulate=*/false);
  AddWarnings(warn, warnings);
  if (!ok || !err.empty()) {
    std::string reason = err.empty() ? "invalid OBJ file" : err;
    while (!reason.empty() && (reason.back() == '\n' || reason.back() == '\r')) reason.pop_back();
    for (char& c : reason)
      if (c == '\n') c = ' ';  // keep the error on one line
    throw Error(reason);
  }
}

void CheckIndex(int index, size_t count, const char* what, size_t face) {
  if (index < 0 || size_t(index) >= count)
    throw Error("face " + std::to_string(face + 1) + " refers to " + what + " " + std::to_string(index + 1) +
                " of " + std::to_string(count));
}

}  // namespace

void LoadObjMesh(const std::string& path, const Transform& toWorld, MeshDesc& mesh,
                 std::vector<std::string>& warnings) {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  ReadObj(path, attrib, shapes, warnings);
  const size_t positionCount = attrib.vertices.size() / 3;
  const size_t normalCount = attrib.normals.size() / 3;
  const size_t uvCount = attrib.texcoords.size() / 2;

  // An attribute is kept only if every face corner has it (Nori cannot mix either).
  bool haveNormals = normalCount > 0, haveUvs = uvCount > 0;
  for (const tinyobj::shape_t& s : shapes)
    for (const tinyobj::index_t& i : s.mesh.indices) {
      haveNormals = haveNormals && i.normal_index >= 0;
      haveUvs = haveUvs && i.texcoord_index >= 0;
    }

  mesh.filename = path;
  mesh.positions.clear();
  mesh.normals.clear();
  mesh.uvs.clear();
  mesh.indices.clear();
  std::unordered_map<VertexKey, uint32_t, VertexKeyHash> vertexOf;
  std::vector<uint32_t> corners;  // vertex ids of the current polygon
  size_t face = 0;
  for (const tinyobj::shape_t& s : shapes) {
    size_t next = 0;  // first corner of the face in s.mesh.indices
    for (unsigned char cornerCount : s.mesh.num_face_vertices) {
      if (next + cornerCount > s.mesh.indices.size())
        throw Error("inconsistent face table (a polygon with more than 255 corners?)");
      if (cornerCount < 3) {
        warnings.push_back("face " + std::to_string(face + 1) + " has fewer than 3 corners; skipped");
        next += cornerCount;
        ++face;
        continue;
      }
      corners.clear();
      for (size_t c = 0; c < cornerCount; ++c) {
        const tinyobj::index_t& i = s.mesh.indices[next + c];
        CheckIndex(i.vertex_index, positionCount, "position", face);
        if (haveNormals) CheckIndex(i.normal_index, normalCount, "normal", face);
        if (haveUvs) CheckIndex(i.texcoord_index, uvCount, "texture coordinate", face);
        const VertexKey key{i.vertex_index, haveUvs ? i.texcoord_index : -1, haveNormals ? i.normal_index : -1};
        auto [it, inserted] = vertexOf.try_emplace(key, uint32_t(mesh.positions.size()));
        if (inserted) {
          const float* v = &attrib.vertices[3 * size_t(key.p)];
          mesh.positions.push_back(toWorld.ApplyPoint({v[0], v[1], v[2]}));
          if (haveNormals) {
            const float* n = &attrib.normals[3 * size_t(key.n)];
            const Vec3 wn = toWorld.ApplyNormal({n[0], n[1], n[2]});
            const float len = Length(wn);
            if (!(len > 0) || !std::isfinite(len))
              throw Error("normal " + std::to_string(key.n + 1) + " has zero length");
            mesh.normals.push_back(wn / len);
          }
          if (haveUvs) {
            const float* t = &attrib.texcoords[2 * size_t(key.uv)];
            mesh.uvs.push_back({t[0], t[1]});
          }
        }
        corners.push_back(it->second);
      }
      // Fan split; for a quad this gives Nori's two triangles (0,1,2) and (0,2,3).
      for (size_t c = 1; c + 1 < corners.size(); ++c)
        mesh.indices.insert(mesh.indices.end(), {corners[0], corners[c], corners[c + 1]});
      next += cornerCount;
      ++face;
    }
  }
  for (const Vec3& p : mesh.positions)
    if (!IsFinite(p)) throw Error("a vertex position is not finite after the toWorld transform");
  if (mesh.indices.empty()) throw Error("the file has no faces");
  ComputeTriangleAreas(mesh);
}

void ComputeTriangleAreas(MeshDesc& mesh) {
  mesh.triangleAreas = DiscretePdf();
  mesh.triangleAreas.Reserve(mesh.TriangleCount());
  double total = 0;
  for (size_t t = 0; t < mesh.TriangleCount(); ++t) {
    const Vec3 a = mesh.positions[mesh.indices[3 * t]];
    const Vec3 b = mesh.positions[mesh.indices[3 * t + 1]];
    const Vec3 c = mesh.positions[mesh.indices[3 * t + 2]];
    const float area = 0.5f * Length(Cross(b - a, c - a));
    mesh.triangleAreas.Append(area);
    total += area;
  }
  mesh.triangleAreas.Normalize();
  mesh.surfaceArea = float(total);
}

}  // namespace wf
