// Second stage of loading: the object tree (xml_tree) to SceneDesc / TestDesc tables, with the
// rules that need plugin types (area emitters only in meshes, point emitters only in scenes),
// counts (one camera, one integrator) and mesh files.

#include <filesystem>

#include "core/bounded_file.h"
#include "core/bsdf.h"
#include "core/error.h"
#include "scene/obj_loader.h"
#include "scene/plugin_registry.h"
#include "scene/scene_loader.h"
#include "scene/sphere_mesh.h"
#include "scene/texture_plugins.h"
#include "scene/xml_tree.h"

namespace wf {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const SourceLocation& where, const std::string& message) {
  throw Error(where.ToString() + ": " + message);
}

/// Remembers the first object of a kind so that a second one is reported with both places.
void CheckSingle(const XmlObject*& first, const XmlObject& obj, const std::string& container) {
  if (first)
    Fail(obj.where, container + " can have only one <" + ObjectTagName(obj.tag) + "> (the first is at " +
                        first->where.ToString() + ")");
  first = &obj;
}

class SceneBuilder {
 public:
  SceneBuilder(std::string file, std::string baseDir) : file_(std::move(file)), baseDir_(std::move(baseDir)) {}

  SceneDesc BuildScene(XmlObject& obj);
  TestDesc BuildTest(XmlObject& obj);

 private:
  void AddMesh(XmlObject& obj, SceneDesc& scene);
  void AddTextures(XmlObject& bsdfObj, BsdfDesc& bsdf, SceneDesc& scene);
  void LoadMeshFile(const MeshProperties& props, MeshDesc& mesh, std::vector<std::string>& warnings);
  CameraDesc BuildCamera(XmlObject& obj);

  std::string file_;
  std::string baseDir_;
};

SceneDesc SceneBuilder::BuildScene(XmlObject& obj) {
  obj.props.CheckAllUsed();  // a scene reads no properties
  SceneDesc scene;
  scene.file = file_;
  const XmlObject *integrator = nullptr, *camera = nullptr, *sampler = nullptr;
  for (XmlObject& child : obj.children) {
    switch (child.tag) {
      case ObjectTag::kIntegrator:
        CheckSingle(integrator, child, "a scene");
        scene.integrator = MakeIntegrator(child);
        break;
      case ObjectTag::kCamera:
        CheckSingle(camera, child, "a scene");
        scene.camera = BuildCamera(child);
        break;
      case ObjectTag::kSampler:
        CheckSingle(sampler, child, "a scene");
        scene.sampler = MakeSampler(child);
        break;
      case ObjectTag::kMesh: AddMesh(child, scene); break;
      case ObjectTag::kEmitter: {
        EmitterDesc e = MakeEmitter(child);
        if (e.type == EmitterType::kArea)
          Fail(child.where, "an area emitter must be inside a <mesh> (it emits from the mesh's surface)");
        scene.emitters.push_back(e);
        break;
      }
      default: Fail(child.where, std::string("<") + ObjectTagName(child.tag) + "> cannot appear inside <scene>");
    }
  }
  if (!integrator) Fail(obj.where, "no integrator was specified (add an <integrator> to the scene)");
  if (!camera) Fail(obj.where, "no camera was specified (add a <camera> to the scene)");
  scene.hasCamera = true;
  return scene;
}

CameraDesc SceneBuilder::BuildCamera(XmlObject& obj) {
  CameraDesc camera = MakeCamera(obj);
  const XmlObject* filter = nullptr;
  for (XmlObject& child : obj.children) {
    CheckSingle(filter, child, "a camera");  // xml_tree admits only <rfilter> here
    camera.filter = MakeFilter(child);
  }
  return camera;
}

void SceneBuilder::AddMesh(XmlObject& obj, SceneDesc& scene) {
  const MeshProperties props = MakeMeshProperties(obj);
  MeshDesc mesh;
  mesh.where = obj.where;

  // The children first: their errors need no file I/O.
  const XmlObject *bsdfObj = nullptr, *emitterObj = nullptr;
  BsdfDesc bsdf;  // Nori gives every mesh without a BSDF a default diffuse one
  bsdf.where = obj.where;
  EmitterDesc emitter;
  for (XmlObject& child : obj.children) {
    if (child.tag == ObjectTag::kBsdf) {
      CheckSingle(bsdfObj, child, "a mesh");
      bsdf = MakeBsdf(child);
      AddTextures(child, bsdf, scene);
    } else {  // xml_tree admits only <bsdf> and <emitter> here
      CheckSingle(emitterObj, child, "a mesh");
      emitter = MakeEmitter(child);
      if (emitter.type != EmitterType::kArea)
        Fail(child.where, "a " + child.type + " emitter cannot be inside a <mesh>; put it directly in <scene>");
    }
  }

  if (props.sphere) MakeSphereMesh(props.center, props.radius, mesh);
  else LoadMeshFile(props, mesh, scene.warnings);
  if (bsdf.texture >= 0 && !mesh.sphere && mesh.uvs.empty())
    Fail(scene.textures[size_t(bsdf.texture)].where,
         "the texture needs texture coordinates, but mesh '" + props.filename + "' has none (no 'vt' in " +
             mesh.filename + ")");
  mesh.bsdf = int(scene.bsdfs.size());
  scene.bsdfs.push_back(bsdf);
  if (emitterObj) {
    if (!(mesh.surfaceArea > 0))
      Fail(emitterObj->where, "area emitter on mesh '" + (props.sphere ? "sphere" : props.filename) + "', which has zero surface area");
    emitter.mesh = int(scene.meshes.size());
    mesh.emitter = int(scene.emitters.size());
    scene.emitters.push_back(emitter);
  }
  scene.meshes.push_back(std::move(mesh));
}

// A <texture> fills the BSDF's colour slot (diffuse albedo, microfacet kd) in place of a constant.
void SceneBuilder::AddTextures(XmlObject& bsdfObj, BsdfDesc& bsdf, SceneDesc& scene) {
  const XmlObject* first = nullptr;
  for (XmlObject& child : bsdfObj.children) {  // xml_tree admits only <texture> here
    CheckSingle(first, child, "a bsdf");
    const char* slot = nullptr;
    for (const BsdfParam& param : BsdfParamsOf(bsdf.type))
      if (param.slot == BsdfSlot::kColour) slot = param.name;
    if (!slot) Fail(child.where, "bsdf '" + bsdfObj.type + "' has no colour to texture");
    if (child.name != slot)
      Fail(child.where, "bsdf '" + bsdfObj.type + "' can texture '" + slot + "', not '" + child.name + "'");
    if (bsdfObj.props.Has(slot))
      Fail(child.where, std::string("'") + slot + "' is given both as a value (at " +
                            bsdfObj.props.Where(slot).ToString() + ") and as a texture");
    bsdf.texture = int(scene.textures.size());
    scene.textures.push_back(MakeTexture(child, baseDir_));
  }
}

void SceneBuilder::LoadMeshFile(const MeshProperties& props, MeshDesc& mesh, std::vector<std::string>& warnings) {
  fs::path path(props.filename);
  if (path.is_relative()) path = fs::path(baseDir_) / path;
  std::error_code ec;
  fs::path resolved = fs::absolute(path, ec);
  resolved = (ec ? path : resolved).lexically_normal();
  std::vector<std::string> meshWarnings;
  try {
    LoadObjMesh(resolved.string(), props.toWorld, mesh, meshWarnings);
  } catch (const Error& e) {
    Fail(props.filenameWhere, "cannot read mesh '" + props.filename + "' (resolved to " + resolved.string() +
                                  "): " + e.what());
  }
  for (const std::string& w : meshWarnings)
    warnings.push_back(props.filenameWhere.ToString() + ": mesh '" + props.filename + "': " + w);
}

TestDesc SceneBuilder::BuildTest(XmlObject& obj) {
  TestDesc test = MakeTest(obj);
  test.file = file_;
  for (XmlObject& child : obj.children) {
    if (child.tag == ObjectTag::kBsdf) {
      if (!child.children.empty()) Fail(child.children[0].where, "a test's bsdf cannot be textured");
      test.bsdfs.push_back(MakeBsdf(child));
    } else {  // xml_tree admits only <bsdf> and <scene> here
      if (test.type != "ttest") Fail(child.where, "a " + test.type + " cannot contain <scene> (only <bsdf>)");
      test.scenes.push_back(BuildScene(child));
    }
  }
  if (test.type == "ttest") {
    const size_t cases = test.bsdfs.size() * test.angles.size() + test.scenes.size();
    if (cases == 0) Fail(obj.where, "the ttest has no cases (add <bsdf> with angles, or <scene>)");
    if (test.references.size() != cases)
      Fail(obj.props.Where("references"),
           "the ttest has " + std::to_string(test.references.size()) + " references but " + std::to_string(cases) +
               " cases (" + std::to_string(test.bsdfs.size()) + " bsdfs x " + std::to_string(test.angles.size()) +
               " angles + " + std::to_string(test.scenes.size()) + " scenes)");
  } else if (test.bsdfs.empty()) {
    Fail(obj.where, "the chi2test has no <bsdf> to test");
  }
  return test;
}

std::string ReadTextFile(const std::string& path) {
  try {
    return ReadBoundedFile(path, kMaxSceneFileBytes);
  } catch (const Error& e) {
    throw Error(path + ": cannot read scene file: " + e.what());
  }
}

}  // namespace

SceneFile ParseSceneString(const std::string& xml, const std::string& fileName, const std::string& baseDir) {
  XmlObject root = ParseXmlTree(xml, fileName);
  SceneBuilder builder(fileName, baseDir.empty() ? "." : baseDir);
  SceneFile result;
  if (root.tag == ObjectTag::kScene)
    result.scene = builder.BuildScene(root);
  else
    result.test = builder.BuildTest(root);
  return result;
}

SceneFile LoadSceneFile(const std::string& path) {
  const std::string text = ReadTextFile(path);
  const std::string dir = fs::path(path).parent_path().string();
  return ParseSceneString(text, path, dir.empty() ? "." : dir);
}

SceneDesc LoadScene(const std::string& path) {
  SceneFile file = LoadSceneFile(path);
  if (!file.scene)
    Fail(file.test->where, "expected a <scene> file, but this is a <test type=\"" + file.test->type + "\">");
  return std::move(*file.scene);
}

}  // namespace wf
