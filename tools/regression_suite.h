#pragma once
// The regression suite's inputs and settings, in one place for regression_test and for
// calibrate_imgdiff, which measures the suite's false-alarm rate and power: our scenes
// (data/references/scenes.txt) rendered as independent passes, compared with their stored
// references (data/references/*.exr) by tools/analysis/image_comparison.h, and the scene changes the
// suite must see (data/references/changes.txt).

#include <cstdint>
#include <string>
#include <vector>

#include "core/image.h"
#include "tools/analysis/image_comparison.h"
#include "core/sampler.h"
#include "scene/scene_desc.h"

namespace wf {

/// How the suite renders and compares.
struct RegressionSettings {
  /// Independent renders per comparison (disjoint sample ranges of one render) and the samples
  /// of each: 512 spp in all, where a 2% albedo change over a tenth of the image fails for most
  /// seeds (half from 1.5%, 95% from 2.2%) and a light's 2% for all (docs/accuracy.md,
  /// calibrate_imgdiff).
  int passes = 32;
  int sppPerPass = 16;
  int block = 8;              ///< cells are block x block pixels
  int pool = 1;               ///< PoolVariance radius
  double alpha = 0.01;        ///< chance that a correct image fails
  double passFraction = 0.99; ///< per cell
  double referenceSpp = 4096; ///< the stored references' samples (SPP of tools/make_regression_refs.sh)
  /// Under kSobol the passes of one render are not independent (one scrambled sequence), so
  /// RenderPasses renders `passes` renders of sppPerPass samples with seeds of their own.
  SamplerType sampler = SamplerType::kIndependent;

  ComparisonOptions Comparison() const { return {alpha, passFraction, pool, block}; }
};

/// One scene of the suite.
struct RegressionCase {
  std::string scene;  ///< path under data/scenes
  std::string name;   ///< the reference's name: data/references/<name>.exr
  int width = 0, height = 0;
};

/// The cases of data/references/scenes.txt under `dataDir` (the project's data/). Throws
/// wf::Error naming the file and line of a malformed entry, or when the file is missing.
std::vector<RegressionCase> ReadRegressionCases(const std::string& dataDir);

/// `settings.passes` passes of `scene` at the case's resolution with `seed`: pass i holds the
/// samples [i s, (i + 1) s) of one render of passes x s spp (s = sppPerPass); under the sobol
/// sampler, pass i is a render of s spp with seed `seed * passes + i`.
std::vector<Image> RenderPasses(const SceneDesc& scene, const RegressionCase& c, uint64_t seed,
                                const RegressionSettings& settings);

/// Passes compared with a stored reference: the reference counts as one render of
/// settings.referenceSpp samples (its noise added to the passes' variance).
ImageComparison CompareWithReference(const std::vector<Image>& passes, const Image& reference,
                                     const RegressionSettings& settings);

/// Two groups of passes compared with each other.
ImageComparison CompareGroups(const std::vector<Image>& a, const std::vector<Image>& b,
                              const RegressionSettings& settings);

/// A parameter change of one mesh's BSDF or light.
struct SceneChange {
  std::string scene;     ///< as in scenes.txt
  std::string kind;      ///< "albedo", "alpha", "ior" or "radiance"
  int mesh = -1;         ///< index of the mesh in document order
  std::string what;      ///< the mesh, in words
};

/// The entries of data/references/changes.txt. Throws wf::Error on a malformed line.
std::vector<SceneChange> ReadSceneChanges(const std::string& dataDir);

/// `scene` with the change's parameter multiplied by 1 + relative (albedo: the diffuse albedo;
/// alpha: the microfacet roughness; ior: the interior IOR; radiance: the mesh's area light).
/// Throws wf::Error when the mesh does not exist or lacks that parameter.
SceneDesc ApplyChange(const SceneDesc& scene, const SceneChange& change, double relative);

}  // namespace wf
