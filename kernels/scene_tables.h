#pragma once
// Flat, read-only views of the scene that kernels index by Embree's geomID and primID.
// Built once per render from the SceneDesc; kernels receive this, never the whole scene.

#include <array>
#include <cstdint>
#include <vector>

#include "core/texture.h"
#include "kernels/sphere_table.h"
#include "scene/scene_desc.h"

namespace wf {

/// One mesh as kernels see it (geomID = index in SceneTables::meshes).
struct MeshView {
  const Vec3* positions = nullptr;
  const Vec3* normals = nullptr;  ///< null when the mesh has no vertex normals
  const uint32_t* indices = nullptr;
  uint32_t triangleCount = 0;
  int bsdf = -1;     ///< index into SceneTables::bsdfs
  int emitter = -1;  ///< index into SceneTables::emitters, or -1
};

/// One emitter as the light-sampling and emitter-hit kernels see it.
struct EmitterView {
  EmitterType type = EmitterType::kArea;
  Color3 radiance;                        ///< area: emitted radiance (on the side its normal faces)
  int mesh = -1;                          ///< area: the emitting mesh
  const DiscretePdf* triangles = nullptr; ///< area: triangle choice by area
  float area = 0;                         ///< area: total surface area
  Vec3 position;                          ///< point
  Color3 intensity;                       ///< point: power / (4 pi), W/sr
};

/// Bits of LightTable::flags (and of the light-sampling lanes' flags, kernels/sample_lights.h).
inline constexpr uint32_t kLightActive = 1u;   ///< the entry samples a light (lanes only)
inline constexpr uint32_t kLightPoint = 2u;    ///< a point light at p0
inline constexpr uint32_t kLightNormals = 4u;  ///< the triangle has vertex normals n0..n2
inline constexpr uint32_t kLightSphere = 8u;   ///< a sphere: centre p0, radius p1.x (kernels/sphere_lanes.h)

/// What light sampling gathers on SIMD lanes, laid out for gathers: one record per emissive
/// triangle (and one per point light), a few values per emitter, and the area lights'
/// triangle-choice tables. Built once per render; light sampling's lanes pick a record per
/// entry from it and gather the record.
struct LightTable {
  /// Floats per record: the vertices p0, p1, p2 (x, y, z each), then the vertex normals n0, n1,
  /// n2 (zeros when the mesh has none); a point light's record holds its position as p0.
  static constexpr size_t kRecordFloats = 18;
  std::vector<float> records;    ///< kRecordFloats per record; at least one (zeros)
  std::vector<uint32_t> first;   ///< per emitter: its first record
  std::vector<uint32_t> flags;   ///< per emitter: kLightPoint / kLightNormals / kLightSphere bits
  std::vector<float> le[3];      ///< per emitter: area radiance or point intensity
  std::vector<float> area;       ///< per emitter: area lights' total area
  /// The area lights' triangle choice (DiscretePdf), concatenated for gathers: per emitter its
  /// triangle count, the offsets of its cdf (count + 1 values) and guide table, the guide's
  /// cell count and last cell (kNoGuide where the table has none; 0 for non-area emitters).
  static constexpr uint32_t kNoGuide = 0xFFFFFFFFu;
  std::vector<float> cdf;
  std::vector<uint32_t> guide;
  std::vector<uint32_t> triangles, cdfFirst, guideFirst, guideLastCell;
  std::vector<float> guideScale;
  /// Whether an emitter is a sphere (kLightSphere: its record holds the centre as p0 and the
  /// radius as p1.x; kernels/sphere_lanes.h samples it).
  bool sphereLights = false;
};

/// Every triangle of every mesh as one record, so hit resolution reads a hit's triangle with
/// one load instead of through its mesh's index buffer (a dependent fetch per hit, the biggest
/// cost of resolving hits on small scenes): the vertices p0, p1, p2 (x, y, z each), then, for
/// meshes with vertex normals, the normals n0, n1, n2. 36 bytes per triangle, 72 with normals.
struct TriangleRecords {
  /// Mesh g's triangle t starts at float first[g] + t * stride[g] (stride 9, or 18 with normals).
  std::vector<float> floats;  ///< followed by 16 zeros: a 16-float load from any record is inside
  std::vector<uint32_t> first, stride;
};

/// Everything kernels read about the scene.
struct SceneTables {
  std::vector<MeshView> meshes;
  TriangleRecords triangles;  ///< by geomID, as meshes (a sphere's record: 9 zeros)
  SphereTable spheres;        ///< by geomID (kernels/sphere_table.h)
  TextureTable textures;      ///< empty unless the scene has textures (kernels/texture_table.h)
  std::vector<BsdfDesc> bsdfs;
  std::vector<EmitterView> emitters;
  /// BsdfType of each mesh's BSDF (by geomID), 32-bit: classify-hits gathers it on lanes.
  std::vector<uint32_t> meshBsdfType;
  /// Each mesh's index into bsdfs (by geomID), and per BSDF the parameters its kernel reads
  /// (colour: the albedo, or kd for microfacet), as columns the BSDF kernels gather on lanes.
  std::vector<uint32_t> meshBsdf;
  /// Each mesh's index into emitters (by geomID), kNoEmitter for meshes that emit nothing: for
  /// lanes (emitter-hits).
  static constexpr uint32_t kNoEmitter = 0xFFFFFFFFu;
  std::vector<uint32_t> meshEmitter;
  /// Per mesh 1 when its BSDF is delta (no light sampling at its hits), else 0: for lanes.
  std::vector<uint32_t> meshDelta;
  std::vector<float> bsdfColour[3], bsdfAlpha, bsdfIntIOR, bsdfExtIOR;
  /// Lights are picked uniformly (Nori): probability 1 / emitters.size().
  float emitterPickPdf = 0;
  LightTable lights;
  /// > 0: rays leave surfaces offset by this fixed distance along the normal instead of by the
  /// hit point's error bound (an accuracy-versus-time knob, `render --fixed-offset`).
  float fixedRayOffset = 0;
};

/// Views into `scene` (which must outlive the tables).
SceneTables MakeSceneTables(const SceneDesc& scene);

}  // namespace wf
