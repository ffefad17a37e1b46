// Fuzz harness: the XML scene loader (scene/scene_loader.h) on scene text in memory, as render,
// stattest and convergence read scene files. Mesh filenames resolve against a small folder the
// harness writes once (tools/fuzz.sh points the seed scenes' meshes at its files), so that the
// fuzzer reaches past mesh loading. A loaded scene then goes through what render does before
// it renders: features, plan, warnings and the memory check.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/memory_budget.h"
#include "tests/fuzz/fuzz_checks.h"
#include "kernels/render_memory.h"
#include "kernels/renderer.h"
#include "scene/scene_features.h"
#include "scene/scene_loader.h"
#include "scene/scene_warnings.h"

namespace {

namespace fs = std::filesystem;

// The meshes a fuzzed scene can name: a quad, a triangle with normals and uvs, a sliver of
// zero area, one that fails to load, and one below a subfolder.
const char* const kMeshFiles[][2] = {
    {"m.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"},
    {"n.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1\n"},
    {"flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"},
    {"bad.obj", "v 0 0 0\nf 1 2 3\n"},
    {"meshes/m.obj", "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nf 1 2 3 4\n"},
};

std::string gMeshDir;

void RemoveMeshDir() {
  std::error_code ec;
  fs::remove_all(gMeshDir, ec);
}

// What render checks of a loaded scene before rendering it.
void CheckScene(const wf::SceneDesc& scene) {
  using wf::fuzz::Expect;
  for (const wf::MeshDesc& m : scene.meshes) {
    Expect(m.bsdf >= 0 && size_t(m.bsdf) < scene.bsdfs.size(), "a mesh's BSDF index is out of range");
    Expect(m.emitter < int(scene.emitters.size()), "a mesh's emitter index is out of range");
  }
  for (const wf::EmitterDesc& e : scene.emitters)
    Expect(e.type != wf::EmitterType::kArea || (e.mesh >= 0 && size_t(e.mesh) < scene.meshes.size()),
           "an area emitter's mesh index is out of range");
  wf::ComputeSceneFeatures(scene);
  wf::SceneWarnings(scene);
  wf::DescribeScenePlan(scene);
  wf::CheckRenderFits(scene, wf::RenderSettings());
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  wf::SetMemoryLimit(wf::fuzz::kFuzzMemoryLimit);
  gMeshDir = (fs::temp_directory_path() / ("wf-fuzz-meshes-" + std::to_string(getpid()))).string();
  for (const auto& [name, text] : kMeshFiles) {
    const fs::path path = fs::path(gMeshDir) / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
  }
  std::atexit(RemoveMeshDir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  wf::fuzz::RunLoader([&] {
    const wf::SceneFile file = wf::ParseSceneString(xml, "fuzz.xml", gMeshDir);
    if (file.scene) CheckScene(*file.scene);
    if (file.test)
      for (const wf::SceneDesc& scene : file.test->scenes) CheckScene(scene);
  });
  return 0;
}
