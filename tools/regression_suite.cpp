#include "tools/regression_suite.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "tools/analysis/pixel_statistics.h"
#include "kernels/renderer.h"

namespace wf {
namespace {

// The non-blank, non-comment lines of a data file, with their line numbers.
std::vector<std::pair<int, std::string>> DataLines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("{}: cannot be read", path));
  std::vector<std::pair<int, std::string>> lines;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const size_t first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line[first] != '#') lines.emplace_back(n, line);
  }
  return lines;
}

}  // namespace

std::vector<RegressionCase> ReadRegressionCases(const std::string& dataDir) {
  const std::string path = dataDir + "/references/scenes.txt";
  std::vector<RegressionCase> cases;
  for (const auto& [n, line] : DataLines(path)) {
    std::istringstream in(line);
    RegressionCase c;
    std::string res;
    char x = 0, tail = 0;
    if (!(in >> c.scene >> res) || std::sscanf(res.c_str(), "%d%c%d%c", &c.width, &x, &c.height, &tail) != 3 ||
        x != 'x' || c.width <= 0 || c.height <= 0)
      throw Error(fmt::format("{}:{}: expected 'scene.xml WIDTHxHEIGHT'", path, n));
    c.name = std::filesystem::path(c.scene).stem().string();
    cases.push_back(c);
  }
  return cases;
}

std::vector<Image> RenderPasses(const SceneDesc& scene, const RegressionCase& c, uint64_t seed,
                                const RegressionSettings& settings) {
  std::vector<Image> passes;
  for (int i = 0; i < settings.passes; ++i) {
    const bool replicates = settings.sampler == SamplerType::kSobol;
    RenderSettings s;
    s.width = c.width;
    s.height = c.height;
    s.sampler = settings.sampler;
    s.spp = replicates ? settings.sppPerPass : settings.passes * settings.sppPerPass;
    s.sampleBegin = replicates ? 0 : uint32_t(i * settings.sppPerPass);
    s.sampleEnd = replicates ? 0 : uint32_t((i + 1) * settings.sppPerPass);
    s.seed = replicates ? seed * uint64_t(settings.passes) + uint64_t(i) : seed;
    passes.push_back(RenderScene(scene, s).image);
  }
  return passes;
}

ImageComparison CompareWithReference(const std::vector<Image>& passes, const Image& reference,
                                     const RegressionSettings& settings) {
  const PixelEstimate test =
      WithReferenceNoise(EstimateFromRenders(passes, settings.block), double(passes.size()) * settings.sppPerPass,
                         settings.referenceSpp);
  return CompareEstimates(test, ExactEstimate(reference, settings.block), settings.Comparison());
}

ImageComparison CompareGroups(const std::vector<Image>& a, const std::vector<Image>& b,
                              const RegressionSettings& settings) {
  return CompareEstimates(EstimateFromRenders(a, settings.block), EstimateFromRenders(b, settings.block),
                          settings.Comparison());
}

std::vector<SceneChange> ReadSceneChanges(const std::string& dataDir) {
  const std::string path = dataDir + "/references/changes.txt";
  std::vector<SceneChange> changes;
  for (const auto& [n, line] : DataLines(path)) {
    std::istringstream in(line);
    SceneChange c;
    if (!(in >> c.scene >> c.kind >> c.mesh) ||
        (c.kind != "albedo" && c.kind != "alpha" && c.kind != "ior" && c.kind != "radiance"))
      throw Error(fmt::format("{}:{}: expected 'scene.xml albedo|alpha|ior|radiance MESH what'", path, n));
    std::getline(in >> std::ws, c.what);
    changes.push_back(c);
  }
  return changes;
}

SceneDesc ApplyChange(const SceneDesc& scene, const SceneChange& change, double relative) {
  SceneDesc s = scene;
  const auto fail = [&](const std::string& why) {
    return Error(fmt::format("{}: mesh {} ({}): {}", change.scene, change.mesh, change.what, why));
  };
  if (change.mesh < 0 || size_t(change.mesh) >= s.meshes.size()) throw fail("no such mesh");
  const MeshDesc& mesh = s.meshes[size_t(change.mesh)];
  const float f = float(1.0 + relative);
  if (change.kind == "radiance") {
    if (mesh.emitter < 0) throw fail("not an emitter");
    s.emitters[size_t(mesh.emitter)].radiance = s.emitters[size_t(mesh.emitter)].radiance * f;
    return s;
  }
  if (mesh.bsdf < 0) throw fail("has no BSDF of its own");
  BsdfDesc& b = s.bsdfs[size_t(mesh.bsdf)];
  if (change.kind == "albedo" && b.type == BsdfType::kDiffuse) b.colour = b.colour * f;
  else if (change.kind == "alpha" && (b.type == BsdfType::kMicrofacet || b.type == BsdfType::kRoughDielectric))
    b.alpha *= f;
  else if (change.kind == "ior" && b.type != BsdfType::kDiffuse && b.type != BsdfType::kMirror)
    b.intIOR *= f;
  else
    throw fail(fmt::format("a {} BSDF has no {}", BsdfTypeName(b.type), change.kind));
  return s;
}

}  // namespace wf
