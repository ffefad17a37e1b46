#include "scene/obj_loader.h"

#include <tiny_obj_loader.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <istream>
#include <sstream>
#include <streambuf>
#include <unordered_map>

#include "core/bounded_file.h"
#include "core/error.h"
#include "core/memory_budget.h"
#include "scene/obj_lines.h"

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

/// A read-only stream over text in memory, for tinyobjloader's istream interface.
struct MemoryStreamBuffer : std::streambuf {
  explicit MemoryStreamBuffer(std::string_view text) {
    char* p = const_cast<char*>(text.data());  // only read: the get area is never written
    setg(p, p, p + text.size());
  }
};

/// Parses the text with tinyobjloader; mtllib lines are skipped (no MaterialReader).
void ReadObj(std::string_view text, tinyobj::attrib_t& attrib, std::vector<tinyobj::shape_t>& shapes,
             std::vector<std::string>& warnings) {
  MemoryStreamBuffer buffer(text);
  std::istream in(&buffer);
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
      if (c == '\n' || c == '\r') c = ' ';  // keep the error on one line
    throw Error(reason);
  }
}

/// Every parsed coordinate finite (tinyobjloader turns "1e39" into inf and "0e999" into NaN).
void CheckFinite(const std::vector<tinyobj::real_t>& values, size_t arity, const std::vector<uint32_t>& lines,
                 const char* what) {
  for (size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw Error(fmt::format("{}{} {} is not finite as a float ({})", LinePrefix(lines, i / arity), what,
                              i / arity + 1, values[i]));
}

void CheckIndex(int index, size_t count, const char* what, size_t face, const ObjLines& lines) {
  if (index < 0 || size_t(index) >= count)
    throw Error(fmt::format("{}face {} refers to {} {} of {}", LinePrefix(lines.faces, face), face + 1, what,
                            int64_t(index) + 1, count));
}

/// The line tables, kept only where they describe tinyobjloader's tables (both counted alike;
/// an empty table names no line).
ObjLines AlignLines(ObjLines at, const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes) {
  if (at.positions.size() != attrib.vertices.size() / 3) at.positions.clear();
  if (at.normals.size() != attrib.normals.size() / 3) at.normals.clear();
  if (at.uvs.size() != attrib.texcoords.size() / 2) at.uvs.clear();
  size_t faceCount = 0;
  for (const tinyobj::shape_t& s : shapes) faceCount += s.mesh.num_face_vertices.size();
  if (at.faces.size() != faceCount) at.faces.clear();
  return at;
}

/// Fills a mesh from tinyobjloader's tables face by face: one vertex per distinct (position,
/// uv, normal) triple, in world space, each checked as it is made; polygons fan-split.
class MeshBuilder {
 public:
  MeshBuilder(const tinyobj::attrib_t& attrib, const ObjLines& at, const Transform& toWorld, bool normals, bool uvs,
              MeshDesc& mesh)
      : attrib_(attrib), at_(at), toWorld_(toWorld), normals_(normals), uvs_(uvs), mesh_(mesh) {
    mesh.positions.clear();
    mesh.normals.clear();
    mesh.uvs.clear();
    mesh.indices.clear();
  }

  /// Face `face` (0-based, counted over the whole file) of `count` >= 3 corners.
  void AddFace(const tinyobj::index_t* corners, size_t count, size_t face) {
    corners_.clear();
    for (size_t c = 0; c < count; ++c) corners_.push_back(Vertex(corners[c], face));
    // Fan split; for a quad this gives Nori's two triangles (0,1,2) and (0,2,3).
    for (size_t c = 1; c + 1 < corners_.size(); ++c) {
      mesh_.indices.insert(mesh_.indices.end(), {corners_[0], corners_[c], corners_[c + 1]});
      faceOfTriangle_.push_back(uint32_t(face));
    }
  }

  /// Finite positions can still give areas beyond float range (coordinates near 1e19 and up):
  /// light sampling divides by them, so such a mesh is refused, naming the first such face.
  void CheckAreas() const {
    if (std::isfinite(mesh_.surfaceArea)) return;
    size_t t = 0;
    while (t + 1 < mesh_.TriangleCount() && std::isfinite(TriangleArea(mesh_, t))) ++t;
    const size_t f = faceOfTriangle_[t];
    throw Error(fmt::format("{}face {}: the {} area overflows a float after the toWorld transform",
                            LinePrefix(at_.faces, f), f + 1,
                            std::isfinite(TriangleArea(mesh_, t)) ? "mesh's total" : "face's"));
  }

 private:
  uint32_t Vertex(const tinyobj::index_t& i, size_t face) {
    CheckIndex(i.vertex_index, attrib_.vertices.size() / 3, "position", face, at_);
    if (normals_) CheckIndex(i.normal_index, attrib_.normals.size() / 3, "normal", face, at_);
    if (uvs_) CheckIndex(i.texcoord_index, attrib_.texcoords.size() / 2, "texture coordinate", face, at_);
    const VertexKey key{i.vertex_index, uvs_ ? i.texcoord_index : -1, normals_ ? i.normal_index : -1};
    const auto [it, inserted] = vertexOf_.try_emplace(key, uint32_t(mesh_.positions.size()));
    if (!inserted) return it->second;
    const float* v = &attrib_.vertices[3 * size_t(key.p)];
    const Vec3 p = toWorld_.ApplyPoint({v[0], v[1], v[2]});
    if (!IsFinite(p))
      throw Error(fmt::format("{}position {} ({}, {}, {}) is not finite after the toWorld transform",
                              LinePrefix(at_.positions, size_t(key.p)), key.p + 1, v[0], v[1], v[2]));
    mesh_.positions.push_back(p);
    if (normals_) {
      const float* n = &attrib_.normals[3 * size_t(key.n)];
      const Vec3 wn = toWorld_.ApplyNormal({n[0], n[1], n[2]});
      const float len = Length(wn);
      if (!(len > 0) || !std::isfinite(len))
        throw Error(fmt::format("{}normal {} ({}, {}, {}) {}", LinePrefix(at_.normals, size_t(key.n)), key.n + 1, n[0],
                                n[1], n[2], len > 0 ? "is not finite after the toWorld transform" : "has zero length"));
      mesh_.normals.push_back(wn / len);
    }
    if (uvs_) {
      const float* t = &attrib_.texcoords[2 * size_t(key.uv)];
      mesh_.uvs.push_back({t[0], t[1]});
    }
    return it->second;
  }

  const tinyobj::attrib_t& attrib_;
  const ObjLines& at_;
  const Transform& toWorld_;
  const bool normals_, uvs_;
  MeshDesc& mesh_;
  std::unordered_map<VertexKey, uint32_t, VertexKeyHash> vertexOf_;
  std::vector<uint32_t> corners_;         // vertex ids of the current polygon
  std::vector<uint32_t> faceOfTriangle_;  // for errors: the face each triangle comes from
};

}  // namespace

void LoadObjMesh(const std::string& path, const Transform& toWorld, MeshDesc& mesh,
                 std::vector<std::string>& warnings) {
  CheckRegularFile(path);
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(path, ec);
  // tinyobjloader's tables and ours take up to about three times the text (a face line of ~20
  // bytes becomes three 12-byte index triples), on top of the text itself.
  if (!ec) CheckFitsInMemory(fmt::format("reading it ({})", FormatBytes(size)), 4 * size);
  ParseObjMesh(ReadBoundedFile(path, kMaxMeshFileBytes), path, toWorld, mesh, warnings);
}

void ParseObjMesh(std::string_view text, const std::string& name, const Transform& toWorld, MeshDesc& mesh,
                  std::vector<std::string>& warnings) {
  const ObjLines lines = ScanObjLines(text);
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  ReadObj(text, attrib, shapes, warnings);
  const ObjLines at = AlignLines(lines, attrib, shapes);
  CheckFinite(attrib.vertices, 3, at.positions, "position");
  CheckFinite(attrib.normals, 3, at.normals, "normal");
  CheckFinite(attrib.texcoords, 2, at.uvs, "texture coordinate");

  // An attribute is kept only if every face corner has it (Nori cannot mix either).
  bool haveNormals = !attrib.normals.empty(), haveUvs = !attrib.texcoords.empty();
  for (const tinyobj::shape_t& s : shapes)
    for (const tinyobj::index_t& i : s.mesh.indices) {
      haveNormals = haveNormals && i.normal_index >= 0;
      haveUvs = haveUvs && i.texcoord_index >= 0;
    }

  mesh.filename = name;
  MeshBuilder builder(attrib, at, toWorld, haveNormals, haveUvs, mesh);
  size_t face = 0;
  for (const tinyobj::shape_t& s : shapes) {
    size_t next = 0;  // first corner of the face in s.mesh.indices
    for (unsigned char cornerCount : s.mesh.num_face_vertices) {
      if (next + cornerCount > s.mesh.indices.size())
        throw Error(LinePrefix(at.faces, face) + "inconsistent face table (a polygon with more than 255 corners?)");
      if (cornerCount < 3)
        warnings.push_back(LinePrefix(at.faces, face) + "face " + std::to_string(face + 1) +
                           " has fewer than 3 corners; skipped");
      else
        builder.AddFace(&s.mesh.indices[next], cornerCount, face);
      next += cornerCount;
      ++face;
    }
  }
  if (mesh.indices.empty()) throw Error("the file has no faces");
  ComputeTriangleAreas(mesh);
  builder.CheckAreas();
}

float TriangleArea(const MeshDesc& mesh, size_t t) {
  const Vec3 a = mesh.positions[mesh.indices[3 * t]];
  const Vec3 b = mesh.positions[mesh.indices[3 * t + 1]];
  const Vec3 c = mesh.positions[mesh.indices[3 * t + 2]];
  return 0.5f * Length(Cross(b - a, c - a));
}

void ComputeTriangleAreas(MeshDesc& mesh) {
  mesh.triangleAreas = DiscretePdf();
  mesh.triangleAreas.Reserve(mesh.TriangleCount());
  double total = 0;
  for (size_t t = 0; t < mesh.TriangleCount(); ++t) {
    const float area = TriangleArea(mesh, t);
    mesh.triangleAreas.Append(area);
    total += area;
  }
  mesh.triangleAreas.Normalize();
  mesh.surfaceArea = float(total);
}

}  // namespace wf
