#include "kernels/scene_tables.h"

#include <fmt/format.h>

#include <cstdint>

#include "core/error.h"
#include "kernels/texture_table.h"

namespace wf {

namespace {

LightTable MakeLightTable(const SceneTables& t) {
  LightTable lt;
  auto record = [&lt]() { return lt.records.insert(lt.records.end(), LightTable::kRecordFloats, 0.0f); };
  for (const EmitterView& em : t.emitters) {
    lt.first.push_back(uint32_t(lt.records.size() / LightTable::kRecordFloats));
    uint32_t flags = 0;
    if (em.type == EmitterType::kPoint) {
      flags = kLightPoint;
      auto r = record();
      for (int c = 0; c < 3; ++c) r[c] = em.position[c];
      for (int c = 0; c < 3; ++c) lt.le[c].push_back(em.intensity[c]);
    } else if (!t.spheres.isSphere.empty() && t.spheres.isSphere[size_t(em.mesh)]) {
      flags = kLightSphere;
      lt.sphereLights = true;
      auto r = record();
      const size_t g = size_t(em.mesh);
      r[0] = t.spheres.cx[g], r[1] = t.spheres.cy[g], r[2] = t.spheres.cz[g], r[3] = t.spheres.radius[g];
      for (int c = 0; c < 3; ++c) lt.le[c].push_back(em.radiance[c]);
    } else {
      const MeshView& m = t.meshes[size_t(em.mesh)];
      if (m.normals) flags = kLightNormals;
      for (uint32_t tri = 0; tri < m.triangleCount; ++tri) {
        auto r = record();
        for (int v = 0; v < 3; ++v) {
          const uint32_t idx = m.indices[3 * tri + uint32_t(v)];
          for (int c = 0; c < 3; ++c) {
            r[3 * v + c] = m.positions[idx][c];
            if (m.normals) r[9 + 3 * v + c] = m.normals[idx][c];
          }
        }
      }
      for (int c = 0; c < 3; ++c) lt.le[c].push_back(em.radiance[c]);
    }
    lt.flags.push_back(flags);
    lt.area.push_back(em.area);
    const DiscretePdf* pdf = em.type == EmitterType::kArea ? em.triangles : nullptr;
    lt.triangles.push_back(pdf ? uint32_t(pdf->Size()) : 0u);
    lt.cdfFirst.push_back(uint32_t(lt.cdf.size()));
    lt.guideFirst.push_back(uint32_t(lt.guide.size()));
    lt.guideScale.push_back(pdf ? pdf->GuideScale() : 0.0f);
    lt.guideLastCell.push_back(!pdf                       ? 0u
                               : pdf->Guide().size() >= 2 ? uint32_t(pdf->Guide().size() - 2)
                               : pdf->Size() > DiscretePdf::kCountBelow ? LightTable::kNoGuide
                                                                         : 0u);
    if (pdf) {
      lt.cdf.insert(lt.cdf.end(), pdf->Cdf().begin(), pdf->Cdf().end());
      lt.guide.insert(lt.guide.end(), pdf->Guide().begin(), pdf->Guide().end());
    }
  }
  // Gathers of lanes that choose no triangle still read entry 0; a vector load of a small
  // cdf may read 16 values from its first.
  lt.cdf.resize(lt.cdf.size() + 16, 0.0f);
  lt.guide.resize(lt.guide.size() + 2, 0u);  // a lane without a guide still reads two entries
  // Lanes that sample nothing still gather record 0 and emitter 0.
  if (lt.records.empty()) record();
  if (lt.first.empty()) {
    lt.first.push_back(0);
    lt.flags.push_back(0);
    for (auto& c : lt.le) c.push_back(0.0f);
    lt.area.push_back(0.0f);
    for (auto* v : {&lt.triangles, &lt.cdfFirst, &lt.guideFirst, &lt.guideLastCell}) v->push_back(0);
    lt.guideScale.push_back(0.0f);
  }
  return lt;
}

TriangleRecords MakeTriangleRecords(const SceneDesc& scene) {
  TriangleRecords r;
  size_t total = 16;
  for (const MeshDesc& m : scene.meshes) total += m.sphere ? 9 : m.TriangleCount() * (m.normals.empty() ? 9 : 18);
  // Lanes address records with 32-bit offsets.
  if (total > size_t(UINT32_MAX))
    throw Error(fmt::format("{}: {} floats of triangle records exceed hit resolution's 32-bit offsets", scene.file,
                            total));
  r.floats.reserve(total);
  for (const MeshDesc& m : scene.meshes) {
    r.first.push_back(uint32_t(r.floats.size()));
    r.stride.push_back(m.normals.empty() ? 9u : 18u);
    if (m.sphere) r.floats.insert(r.floats.end(), 9, 0.0f);  // read, never used (resolve-sphere-hits)
    for (size_t tri = 0; tri < m.TriangleCount(); ++tri) {
      for (int v = 0; v < 3; ++v)
        for (int c = 0; c < 3; ++c) r.floats.push_back(m.positions[m.indices[3 * tri + size_t(v)]][c]);
      if (!m.normals.empty())
        for (int v = 0; v < 3; ++v)
          for (int c = 0; c < 3; ++c) r.floats.push_back(m.normals[m.indices[3 * tri + size_t(v)]][c]);
    }
  }
  r.floats.resize(total, 0.0f);
  if (r.first.empty()) {  // lanes of misses still read mesh 0's entries
    r.first.push_back(0);
    r.stride.push_back(9);
  }
  return r;
}

}  // namespace

SceneTables MakeSceneTables(const SceneDesc& scene) {
  SceneTables t;
  t.meshes.reserve(scene.meshes.size());
  for (const MeshDesc& m : scene.meshes) {
    MeshView v;
    v.positions = m.positions.data();
    v.normals = m.normals.empty() ? nullptr : m.normals.data();
    v.indices = m.indices.data();
    v.triangleCount = uint32_t(m.TriangleCount());
    v.bsdf = m.bsdf;
    v.emitter = m.emitter;
    t.meshes.push_back(v);
  }
  t.triangles = MakeTriangleRecords(scene);
  t.spheres = MakeSphereTable(scene);
  t.bsdfs = scene.bsdfs;
  for (const MeshView& v : t.meshes) {
    t.meshBsdfType.push_back(uint32_t(t.bsdfs[size_t(v.bsdf)].type));
    t.meshBsdf.push_back(uint32_t(v.bsdf));
    t.meshDelta.push_back(IsDeltaBsdf(t.bsdfs[size_t(v.bsdf)].type) ? 1u : 0u);
    t.meshEmitter.push_back(v.emitter >= 0 ? uint32_t(v.emitter) : SceneTables::kNoEmitter);
  }
  for (const BsdfDesc& b : t.bsdfs) {
    for (int k = 0; k < 3; ++k) t.bsdfColour[k].push_back(b.colour[k]);
    t.bsdfAlpha.push_back(b.alpha);
    t.bsdfIntIOR.push_back(b.intIOR);
    t.bsdfExtIOR.push_back(b.extIOR);
  }
  for (const EmitterDesc& e : scene.emitters) {
    EmitterView v;
    v.type = e.type;
    v.radiance = e.radiance;
    v.mesh = e.mesh;
    if (e.type == EmitterType::kArea) {
      const MeshDesc& m = scene.meshes[size_t(e.mesh)];
      v.triangles = &m.triangleAreas;
      v.area = m.surfaceArea;
    }
    v.position = e.position;
    v.intensity = e.power * kInvFourPi;
    t.emitters.push_back(v);
  }
  t.emitterPickPdf = t.emitters.empty() ? 0.0f : 1.0f / float(t.emitters.size());
  t.lights = MakeLightTable(t);
  if (!scene.textures.empty()) t.textures = MakeTextureTable(scene);
  return t;
}

}  // namespace wf
