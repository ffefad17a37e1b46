#pragma once
// The parsed scene: plain tables of meshes, BSDF and emitter parameters, camera, filter,
// sampler and integrator settings. No Embree, no XML: the loader fills it, the renderer reads it.
// Everything is in world space after loading (mesh toWorld applied).

#include <cstdint>
#include <string>
#include <vector>

#include "core/bsdf_types.h"
#include "core/discrete_pdf.h"
#include "core/filter_desc.h"
#include "core/sampler.h"
#include "core/source_location.h"
#include "core/transform.h"
#include "core/vec.h"
#include "scene/texture_desc.h"

namespace wf {

enum class EmitterType : uint8_t { kArea, kPoint };

/// The edition of Nori a scene file is read as (scene/dialect.h): the original, or ETH Zurich's.
enum class Dialect : uint8_t { kNori, kEth };

/// An emitter: an area light attached to one mesh (emits on the side its interpolated normal
/// faces), or a point light (power in watts, radiant intensity power / 4pi).
struct EmitterDesc {
  EmitterType type = EmitterType::kArea;
  Color3 radiance;  ///< area: emitted radiance
  Vec3 position;    ///< point
  Color3 power;     ///< point
  int mesh = -1;    ///< area: index into SceneDesc::meshes
  SourceLocation where;
};

/// A triangle mesh in world space. `normals` and `uvs` are per vertex and may be empty.
/// An analytic sphere (`sphere`, scene/sphere_mesh.h) has no triangles: its centre and radius.
struct MeshDesc {
  std::string filename;           ///< as resolved on disk
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;      ///< normalised after the normal transform
  std::vector<Vec2> uvs;
  std::vector<uint32_t> indices;  ///< 3 per triangle (quads and polygons are fan-split)
  int bsdf = -1;                  ///< index into SceneDesc::bsdfs (Nori's default diffuse if none given)
  int emitter = -1;               ///< index into SceneDesc::emitters, or -1
  DiscretePdf triangleAreas;      ///< normalised, by triangle area: uniform-by-area sampling
  float surfaceArea = 0;          ///< sum of the triangle areas (a sphere's: 4 pi r^2)
  bool sphere = false;            ///< an analytic sphere: center, radius; no triangles
  Vec3 center;
  float radius = 0;
  SourceLocation where;
  size_t TriangleCount() const { return indices.size() / 3; }
};

/// Perspective camera with an optional thin lens (apertureRadius > 0). `fov` is horizontal, in
/// degrees.
struct CameraDesc {
  Transform toWorld;
  float fov = 30.0f;
  int width = 1280, height = 720;
  float nearClip = 1e-4f, farClip = 1e4f;
  float apertureRadius = 0.0f;
  float focalDistance = 10.0f;
  /// Nori's film-to-camera map flips x; the ETH edition's does not (scene/dialect.h).
  bool flipX = true;
  FilterDesc filter;
  SourceLocation where;
};

/// <sampler type="independent|sobol">: Nori's independent sampler or Owen-scrambled Sobol
/// (core/sampler.h).
struct SamplerDesc {
  int sampleCount = 1;  ///< samples per pixel
  SamplerType type = SamplerType::kIndependent;
};

/// The integrator by its Nori name, with the parameters any of them take.
struct IntegratorDesc {
  std::string type;          ///< "normals", "ao", "simple", "whitted", "path_mis", ...
  Vec3 position;             ///< simple: point light position
  Color3 energy;             ///< simple: point light energy
  float length = 0;          ///< av: the distance within which a blocker counts
  int maxDepth = -1;         ///< path tracers: bounce cap (-1: unlimited, russian roulette only)
  bool russianRoulette = true;  ///< path tracers: roulette from depth 3 (false needs maxDepth)
  SourceLocation where;
};

/// A whole scene as written in one <scene> element.
struct SceneDesc {
  std::string file;  ///< the XML file it came from
  Dialect dialect = Dialect::kNori;  ///< set by ApplyDialect (scene/dialect.h)
  IntegratorDesc integrator;
  CameraDesc camera;
  SamplerDesc sampler;
  std::vector<MeshDesc> meshes;
  std::vector<BsdfDesc> bsdfs;
  std::vector<EmitterDesc> emitters;
  std::vector<TextureDesc> textures;  ///< by BsdfDesc::texture
  bool hasCamera = false;
  /// Non-fatal problems met while loading (e.g. OBJ reader warnings), each one line starting
  /// with "file:line:col: ". The loader never prints; a tool may show these.
  std::vector<std::string> warnings;
};

/// A statistical test file (<test type="ttest"> or "chi2test"), parsed now, run by stattest.
/// Parameters as Nori names them; defaults are Nori's.
struct TestDesc {
  std::string type;                 ///< "ttest" or "chi2test"
  std::string file;
  float significanceLevel = 0.01f;
  std::vector<float> angles;        ///< ttest, BSDF mode: incident angles in degrees
  std::vector<float> references;    ///< ttest: expected means, one per case
  int sampleCount = -1;             ///< -1: Nori's default for the test type
  int cosThetaResolution = 10;      ///< chi2test
  int phiResolution = 20;           ///< chi2test
  float minExpFrequency = 5.0f;     ///< chi2test
  int testCount = 5;                ///< chi2test: random incident directions per BSDF
  std::vector<BsdfDesc> bsdfs;
  std::vector<SceneDesc> scenes;
  SourceLocation where;
};

}  // namespace wf
