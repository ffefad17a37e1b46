// Regression image diffs: our scenes (data/scenes) rendered at the suite's budget against their
// stored 4096-spp references (data/references, tools/make_regression_refs.sh), judged by the
// statistical comparison of tools/analysis/image_comparison.h at tools/regression_suite.h's settings.
//
// Each scene is rendered as 32 passes of 16 samples: disjoint sample ranges of one 512-spp
// render, so the cost of that render, and 32 independent images whose spread measures the noise.
// Their 8x8 block means give a mean, a variance (31 degrees of freedom) and the covariances of
// neighbouring blocks and channels; the reference counts as one render of 4096 spp (its noise,
// 1/8 of the passes' together, is added). Four checks: per block (Welch, Sidak, 99% must
// pass), the whole image and windows of blocks (combined z), zero-variance cells (rounding).
// calibrate_imgdiff measures their false alarms and power on these scenes (docs/accuracy.md).
//
// Under the sobol sampler the passes of one render are parts of one scrambled sequence, not
// independent samples of the pixel mean (their spread is not their mean's error), so the 32
// renders are then 16-spp renders with seeds of their own (independent scramblings); every
// scene passes that way too.
//
// On failure the test writes <name>-ours.exr, <name>-reference.exr and <name>-heatmap.png
// (signed z per block) into its working directory and prints their paths.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <tuple>

#include "core/error.h"
#include "core/image.h"
#include "tools/analysis/image_comparison.h"
#include "tools/analysis/pixel_statistics.h"
#include "kernels/renderer.h"
#include "scene/scene_loader.h"
#include "tests/test_paths.h"
#include "tools/regression_suite.h"

namespace wf {
namespace {

const RegressionSettings kSuite;

std::vector<RegressionCase> Cases() { return ReadRegressionCases(test::DataDir()); }

const SceneDesc& Scene(const RegressionCase& c) {
  static std::map<std::string, SceneDesc> cache;
  auto it = cache.find(c.scene);
  if (it == cache.end()) it = cache.emplace(c.scene, LoadScene(test::DataDir() + "/scenes/" + c.scene)).first;
  return it->second;
}

// The independent renders of one scene and seed, rendered once per test program.
const std::vector<Image>& Passes(const RegressionCase& c, uint64_t seed, SamplerType sampler = SamplerType::kIndependent) {
  static std::map<std::tuple<std::string, uint64_t, SamplerType>, std::vector<Image>> cache;
  std::vector<Image>& passes = cache[{c.scene, seed, sampler}];
  RegressionSettings settings = kSuite;
  settings.sampler = sampler;
  if (passes.empty()) passes = RenderPasses(Scene(c), c, seed, settings);
  return passes;
}

const Image& Reference(const RegressionCase& c) {
  static std::map<std::string, Image> cache;
  Image& ref = cache[c.name];
  if (ref.Empty()) ref = ReadImage(test::DataDir() + "/references/" + c.name + ".exr");
  return ref;
}

std::vector<Image> Transformed(std::vector<Image> passes, const std::function<void(Image*)>& change) {
  for (Image& p : passes) change(&p);
  return passes;
}

// Writes what a failing comparison needs to be looked at, and says where it went.
void WriteFailureImages(const RegressionCase& c, const std::vector<Image>& passes, const ImageComparison& r) {
  const std::string dir = std::filesystem::current_path().string() + "/";
  const std::string ours = dir + c.name + "-ours.exr", reference = dir + c.name + "-reference.exr",
                    heatmap = dir + c.name + "-heatmap.png";
  WriteExr(ours, EstimateFromRenders(passes).mean);
  WriteExr(reference, Reference(c));
  WritePng(heatmap, ComparisonHeatmap(r, kSuite.block, c.width, c.height));
  std::printf("  wrote %s\n  wrote %s\n  wrote %s (signed z per %dx%d block: blue darker, red brighter)\n",
              ours.c_str(), reference.c_str(), heatmap.c_str(), kSuite.block, kSuite.block);
}

ImageComparison AgainstReference(const RegressionCase& c, const std::vector<Image>& passes) {
  return CompareWithReference(passes, Reference(c), kSuite);
}

TEST(Regression, OurScenesMatchTheirReferences) {
  const std::vector<RegressionCase> cases = Cases();
  ASSERT_EQ(cases.size(), 5u);
  for (const RegressionCase& c : cases) {
    SCOPED_TRACE(c.scene);
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<Image>& passes = Passes(c, 1);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const ImageComparison r = AgainstReference(c, passes);
    std::printf("%-32s %s (%.1f s)\n", c.scene.c_str(), ComparisonSummary(r).c_str(), seconds);
    EXPECT_TRUE(r.pass) << ComparisonSummary(r);
    EXPECT_TRUE(r.imageWide.available);
    if (!r.pass) WriteFailureImages(c, passes, r);
  }
}

// The sobol sampler's renders (as independent replicates) match the same references.
TEST(Regression, SobolReplicatesMatchTheReferences) {
  for (const RegressionCase& c : Cases()) {
    SCOPED_TRACE(c.scene);
    const ImageComparison r = AgainstReference(c, Passes(c, 1, SamplerType::kSobol));
    std::printf("%-32s sobol: %s\n", c.scene.c_str(), ComparisonSummary(r).c_str());
    EXPECT_TRUE(r.pass) << ComparisonSummary(r);
  }
}

// The comparison is symmetric between two groups of our own renders.
TEST(Regression, TwoSeedsOfTheSameScenePass) {
  for (const RegressionCase& c : Cases()) {
    SCOPED_TRACE(c.scene);
    const ImageComparison r = CompareGroups(Passes(c, 1), Passes(c, 2), kSuite);
    std::printf("%-32s seed 1 vs 2: %s\n", c.scene.c_str(), ComparisonSummary(r).c_str());
    EXPECT_TRUE(r.pass) << ComparisonSummary(r);
  }
}

// A reference that differs from ours only by float rounding (a constant scaled by 1 + 2e-6, as
// Nori's float film differs from our double one on directly seen lights) passes.
TEST(Regression, ARoundingDifferenceOfTheReferencePasses) {
  for (const RegressionCase& c : Cases()) {
    SCOPED_TRACE(c.scene);
    Image ref = Reference(c);
    for (size_t i = 0; i < 3 * ref.PixelCount(); ++i) ref.Data()[i] *= float(1 + 2e-6);
    const ImageComparison r = CompareWithReference(Passes(c, 1), ref, kSuite);
    EXPECT_TRUE(r.pass) << ComparisonSummary(r);
  }
}

// The smallest uniform brightening the comparison catches on each scene (by bisection on the
// same renders); a 2% brighter image must be caught on every scene.
TEST(Regression, DetectsABrighterImage) {
  for (const RegressionCase& c : Cases()) {
    SCOPED_TRACE(c.scene);
    const std::vector<Image>& passes = Passes(c, 1);
    const auto fails = [&](double scale) {
      return !AgainstReference(c, Transformed(passes,
                                              [&](Image* im) {
                                                for (size_t i = 0; i < 3 * im->PixelCount(); ++i)
                                                  im->Data()[i] *= float(scale);
                                              }))
                  .pass;
    };
    double lo = 1.0, hi = 1.1;
    ASSERT_TRUE(fails(hi)) << "a 10% brighter image passes";
    for (int i = 0; i < 12; ++i) {
      const double mid = 0.5 * (lo + hi);
      (fails(mid) ? hi : lo) = mid;
    }
    std::printf("%-32s caught from %.2f%% brighter\n", c.scene.c_str(), 100.0 * (hi - 1.0));
    EXPECT_TRUE(fails(1.02)) << "a 2% brighter image passes";
  }
}

// Where a change is easiest to see, without being trivial: the brightest 16x16 window of the
// reference (aligned to the blocks) that holds no directly visible light (no value above 1).
std::pair<int, int> LitWindow(const Image& ref) {
  double best = -1;
  std::pair<int, int> at{0, 0};
  for (int y0 = 0; y0 + 16 <= ref.Height(); y0 += kSuite.block)
    for (int x0 = 0; x0 + 16 <= ref.Width(); x0 += kSuite.block) {
      double sum = 0, peak = 0;
      for (int y = y0; y < y0 + 16; ++y)
        for (int x = x0; x < x0 + 16; ++x) {
          sum += Luminance(ref.At(x, y));
          peak = std::max({peak, double(ref.At(x, y).r), double(ref.At(x, y).g), double(ref.At(x, y).b)});
        }
      if (peak <= 1.0 && sum > best) best = sum, at = {x0, y0};
    }
  return at;
}

// A 16x16 patch at half brightness (a lost light path, a darker material) must fail, and the
// per-block test alone must see it.
TEST(Regression, DetectsADarkPatch) {
  for (const RegressionCase& c : Cases()) {
    SCOPED_TRACE(c.scene);
    const auto [x0, y0] = LitWindow(Reference(c));
    const ImageComparison r = AgainstReference(c, Transformed(Passes(c, 1), [&, x0 = x0, y0 = y0](Image* im) {
                                                 for (int y = y0; y < y0 + 16; ++y)
                                                   for (int x = x0; x < x0 + 16; ++x)
                                                     im->Set(x, y, im->At(x, y) * 0.5f);
                                               }));
    std::printf("%-32s half-dark 16x16 patch at (%d, %d): %s\n", c.scene.c_str(), x0, y0, ComparisonSummary(r).c_str());
    EXPECT_FALSE(r.pass);
    EXPECT_FALSE(r.cells.pass);
  }
}

// The passes of a changed scene (seed 1, as the unchanged passes above: the difference is the
// change, its noise largely shared), and the fraction of pixels the change moves by more than
// half its size.
struct ChangedPasses {
  std::vector<Image> passes;
  double coverage = 0;
};

ChangedPasses RenderChanged(const RegressionCase& c, const SceneChange& change, double relative) {
  ChangedPasses out{RenderPasses(ApplyChange(Scene(c), change, relative), c, 1, kSuite), 0};
  const Image a = EstimateFromRenders(Passes(c, 1)).mean, b = EstimateFromRenders(out.passes).mean;
  size_t moved = 0;
  for (int y = 0; y < a.Height(); ++y)
    for (int x = 0; x < a.Width(); ++x)
      moved += Luminance(b.At(x, y)) > (1 + 0.5 * relative) * Luminance(a.At(x, y));
  out.coverage = double(moved) / double(a.PixelCount());
  return out;
}

const SceneChange& FindChange(const std::string& scene, const std::string& kind) {
  static const std::vector<SceneChange> changes = ReadSceneChanges(test::DataDir());
  for (const SceneChange& ch : changes)
    if (ch.scene == scene && ch.kind == kind) return ch;
  throw Error(fmt::format("changes.txt has no {} change of {}", kind, scene));
}

// One material's albedo 2% higher where that material covers a tenth of the image (the Cornell
// box's short block) must fail: no single block sees it, the windows around the block do.
TEST(Regression, DetectsATwoPercentAlbedoChangeOverATenthOfTheImage) {
  const RegressionCase c = Cases()[0];
  ASSERT_EQ(c.name, "cbox");
  const SceneChange& change = FindChange(c.scene, "albedo");
  const ChangedPasses changed = RenderChanged(c, change, 0.02);
  const ImageComparison r = AgainstReference(c, changed.passes);
  std::printf("%-32s %s +2%% (%.1f%% of the pixels): %s\n", c.scene.c_str(), change.what.c_str(),
              100 * changed.coverage, ComparisonSummary(r).c_str());
  EXPECT_NEAR(changed.coverage, 0.1, 0.03);
  EXPECT_FALSE(r.pass);
}

// A light's radiance 2% higher must fail on every scene.
TEST(Regression, DetectsATwoPercentLightChange) {
  for (const RegressionCase& c : Cases()) {
    SCOPED_TRACE(c.scene);
    const SceneChange& change = FindChange(c.scene, "radiance");
    const ImageComparison r = AgainstReference(c, RenderChanged(c, change, 0.02).passes);
    std::printf("%-32s %s +2%%: %s\n", c.scene.c_str(), change.what.c_str(), ComparisonSummary(r).c_str());
    EXPECT_FALSE(r.pass);
  }
}

// Blocks entirely on a directly seen light have no variance: every sample returns its
// radiance. A crop of veach at full size around its largest light, 8 passes of 1 spp against a
// 16-spp render of another seed: the light's blocks are judged by the rounding bound, a
// difference of 2e-6 passes, one of 1e-3 fails them as zero-variance cells (where a z-test
// would divide by zero), a third of the crop's cells: the image fails.
TEST(Regression, ZeroVarianceCellsOnALight) {
  const SceneDesc scene = LoadScene(test::DataDir() + "/scenes/veach/veach.xml");
  const auto render = [&](uint64_t seed, uint32_t begin, uint32_t end) {
    RenderSettings s;
    s.cropX0 = 152, s.cropY0 = 16, s.cropX1 = 184, s.cropY1 = 48;  // the radius-0.9 light
    s.spp = int(end), s.sampleBegin = begin, s.sampleEnd = end, s.seed = seed;
    return RenderScene(scene, s).image;
  };
  std::vector<Image> passes;
  for (uint32_t i = 0; i < 8; ++i) passes.push_back(render(1, i, i + 1));
  const Image ref = render(2, 0, 16);
  const PixelEstimate test = WithReferenceNoise(EstimateFromRenders(passes, kSuite.block), 8, 16);
  const auto compare = [&](float scale) {
    Image r = ref;
    for (size_t i = 0; i < 3 * r.PixelCount(); ++i)
      if (r.Data()[i] > 1.0f) r.Data()[i] *= scale;
    return CompareEstimates(test, ExactEstimate(r, kSuite.block), kSuite.Comparison());
  };
  const ImageComparison same = compare(float(1 + 2e-6)), off = compare(1.001f);
  std::printf("veach light crop: %s\n  x 1.001: %s\n", ComparisonSummary(same).c_str(), ComparisonSummary(off).c_str());
  EXPECT_TRUE(same.pass) << ComparisonSummary(same);
  EXPECT_GE(same.zeroVariance.count, 4 * 3);
  EXPECT_GE(off.zeroVariance.failed, 4 * 3);
  ASSERT_FALSE(off.failed.empty());
  EXPECT_NE(off.failed[0].find("zero-variance block"), std::string::npos) << off.failed[0];
  EXPECT_TRUE(std::isfinite(off.cells.worstZ));
}

}  // namespace
}  // namespace wf
