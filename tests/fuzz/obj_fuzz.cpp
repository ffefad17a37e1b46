// Fuzz harness: the OBJ loader (scene/obj_loader.h) on OBJ text in memory, as a scene's <mesh>
// reads it. The transform depends on the input's length, so that the same text is also read
// under a huge scale (overflow to infinity), a rotation and a mirror, without spending bytes.
// On success the mesh must be usable as the renderer uses it: indices in range, finite
// positions, unit normals, one area per triangle.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/memory_budget.h"
#include "tests/fuzz/fuzz_checks.h"
#include "scene/obj_loader.h"

namespace {

wf::Transform TransformFor(size_t size) {
  switch (size % 4) {
    case 1: return wf::Transform::Scale({1e30f, 1e30f, 1e30f});
    case 2: return wf::Transform::Translate({1, 2, 3}) * wf::Transform::Rotate(37, {1, 1, 0});
    case 3: return wf::Transform::Scale({-1, 1, 1});
    default: return wf::Transform();
  }
}

void CheckMesh(const wf::MeshDesc& m) {
  using wf::fuzz::Expect;
  Expect(!m.indices.empty() && m.indices.size() % 3 == 0, "the index list is not whole triangles");
  for (uint32_t i : m.indices) Expect(i < m.positions.size(), "an index is out of range");
  for (const wf::Vec3& p : m.positions) Expect(wf::IsFinite(p), "a position is not finite");
  Expect(m.normals.empty() || m.normals.size() == m.positions.size(), "normals are not per vertex");
  for (const wf::Vec3& n : m.normals) Expect(std::fabs(wf::Length(n) - 1) < 1e-3f, "a normal is not unit length");
  Expect(m.uvs.empty() || m.uvs.size() == m.positions.size(), "uvs are not per vertex");
  for (const wf::Vec2& t : m.uvs) Expect(std::isfinite(t.x) && std::isfinite(t.y), "a uv is not finite");
  Expect(m.triangleAreas.Size() == m.TriangleCount(), "not one area per triangle");
  Expect(std::isfinite(m.surfaceArea) && m.surfaceArea >= 0, "the surface area is not a finite number >= 0");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  wf::SetMemoryLimit(wf::fuzz::kFuzzMemoryLimit);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  wf::fuzz::RunLoader([&] {
    wf::MeshDesc mesh;
    std::vector<std::string> warnings;
    wf::ParseObjMesh(text, "fuzz.obj", TransformFor(size), mesh, warnings);
    CheckMesh(mesh);
  });
  return 0;
}
