// Hit resolution on lanes (triangle records, per-mesh columns from registers or gathered)
// against the scalar formulas through each mesh's index buffer, bit for bit: scenes of 3 and
// of 20 meshes (the per-mesh columns' two paths), meshes with and without vertex normals,
// degenerate triangles, misses (left untouched) and a partial last vector.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>

#include "kernels/intersect.h"
#include "kernels/ray_offset.h"
#include "kernels/resolve_hits.h"
#include "kernels/scene_tables.h"

namespace wf {
namespace {

struct Expected {
  Vec3 p, ng, ns;
  float err;
};

// The scalar formulas (as tests/reference_path_tracer.cpp resolves its hits).
Expected Resolve(const MeshDesc& m, uint32_t prim, float u, float v, Vec3 dir) {
  const uint32_t* tri = m.indices.data() + 3 * size_t(prim);
  const Vec3 p0 = m.positions[tri[0]], p1 = m.positions[tri[1]], p2 = m.positions[tri[2]];
  const float b1 = u, b2 = v, b0 = 1 - b1 - b2;
  Expected e;
  e.p = p0 * b0 + p1 * b1 + p2 * b2;
  const Vec3 n = Cross(p1 - p0, p2 - p0);
  e.ng = Length(n) > 0 ? Normalize(n) : -dir;
  e.ns = e.ng;
  if (!m.normals.empty()) {
    const Vec3 s = m.normals[tri[0]] * b0 + m.normals[tri[1]] * b1 + m.normals[tri[2]] * b2;
    if (Length(s) > 0) e.ns = Normalize(s);
  }
  e.err = HitPointError(p0, p1, p2, b0, b1, b2, e.ng);
  return e;
}

SceneDesc RandomMeshes(int meshes, std::mt19937& rng) {
  std::uniform_real_distribution<float> x(-3.0f, 3.0f), unit(-1.0f, 1.0f);
  SceneDesc scene;
  scene.bsdfs.push_back(BsdfDesc{});
  for (int g = 0; g < meshes; ++g) {
    MeshDesc m;
    m.bsdf = 0;
    const int vertices = 6 + 3 * g % 7;
    for (int k = 0; k < vertices; ++k) m.positions.push_back({x(rng), x(rng), x(rng)});
    if (g % 3 != 1)  // two in three meshes have vertex normals
      for (int k = 0; k < vertices; ++k) m.normals.push_back(Normalize(Vec3{unit(rng), unit(rng), unit(rng)}));
    for (int t = 0; t < 2 * vertices; ++t)
      for (int c = 0; c < 3; ++c) m.indices.push_back(uint32_t(rng() % uint32_t(vertices)));
    // A degenerate triangle (a repeated vertex): its geometric normal is the ray's reverse.
    m.indices.insert(m.indices.end(), {0u, 0u, 1u});
    scene.meshes.push_back(std::move(m));
  }
  return scene;
}

bool Same(float a, float b) { return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b); }

void Check(int meshes, size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  const SceneDesc scene = RandomMeshes(meshes, rng);
  const SceneTables tables = MakeSceneTables(scene);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f), unit(-1.0f, 1.0f);
  RayQueue q;
  q.Reserve(n);
  q.size = n;
  for (size_t i = 0; i < n; ++i) {
    const bool miss = i % 7 == 3;
    const uint32_t g = uint32_t(rng() % uint32_t(meshes));
    q.geomId[i] = miss ? RayTracer::kInvalidId : g;
    q.primId[i] = uint32_t(rng() % uint32_t(scene.meshes[g].TriangleCount()));
    float u = u01(rng), v = u01(rng);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    q.u[i] = u;
    q.v[i] = v;
    const Vec3 d = Normalize(Vec3{unit(rng), unit(rng), unit(rng)});
    q.dirX[i] = d.x, q.dirY[i] = d.y, q.dirZ[i] = d.z;
    for (auto* c : {&q.orgX, &q.orgY, &q.orgZ, &q.ngX, &q.ngY, &q.ngZ, &q.nsX, &q.nsY, &q.nsZ, &q.pError})
      (*c)[i] = -7.0f;  // what a miss keeps
  }
  ResolveHits(tables, &q);
  for (size_t i = 0; i < n; ++i) {
    SCOPED_TRACE("meshes " + std::to_string(meshes) + " entry " + std::to_string(i));
    if (q.geomId[i] == RayTracer::kInvalidId) {
      for (auto* c : {&q.orgX, &q.orgY, &q.orgZ, &q.ngX, &q.ngY, &q.ngZ, &q.nsX, &q.nsY, &q.nsZ, &q.pError})
        ASSERT_EQ((*c)[i], -7.0f);
      continue;
    }
    const Vec3 dir{q.dirX[i], q.dirY[i], q.dirZ[i]};
    const Expected e = Resolve(scene.meshes[q.geomId[i]], q.primId[i], q.u[i], q.v[i], dir);
    ASSERT_TRUE(Same(q.orgX[i], e.p.x) && Same(q.orgY[i], e.p.y) && Same(q.orgZ[i], e.p.z));
    ASSERT_TRUE(Same(q.ngX[i], e.ng.x) && Same(q.ngY[i], e.ng.y) && Same(q.ngZ[i], e.ng.z));
    ASSERT_TRUE(Same(q.nsX[i], e.ns.x) && Same(q.nsY[i], e.ns.y) && Same(q.nsZ[i], e.ns.z));
    ASSERT_TRUE(Same(q.pError[i], e.err));
  }
}

TEST(ResolveHits, FewMeshesFromRegisters) { Check(3, 1000, 1); }
TEST(ResolveHits, ManyMeshesGathered) { Check(20, 1003, 2); }
TEST(ResolveHits, OneMeshPartialVector) { Check(1, 37, 3); }

}  // namespace
}  // namespace wf
