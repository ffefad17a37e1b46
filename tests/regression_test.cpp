// Regression image diffs: our scenes (data/scenes) rendered at a low sample count against their
// stored 4096-spp references (data/references, tools/make_regression_refs.sh), judged by the
// statistical test of core/pixel_statistics.h.
//
// Each scene is rendered as kPasses = 16 independent passes of 4 samples: disjoint sample ranges
// of one 64-spp render, so the cost of that render, and 16 independent images whose spread
// measures the noise. Their 8x8 block means give a mean and a variance per block (15 degrees of
// freedom); the reference counts as exact (its variance is 64/4096 of that of our mean,
// neglected). Every block and channel is t-tested at a Sidak-corrected level (alpha 0.01 over
// the image) and 99% of the cells must pass. The block variance is pooled with the 3x3
// neighbouring blocks (PoolVariance): 64 samples miss the rare caustic paths of the glass
// scenes, and without the pooling cbox-spheres and glass-grid fail on each of seeds 1-8.
// Measured with it over seeds 1-8, both against the references and seed against seed: no false
// failure; a uniform brightening is caught from 2.8-3.4% (cbox), 4.4-8.0% (cbox-spheres),
// 0.7-0.9% (veach), 5.2-9.0% (glass-grid), 2.0-2.8% (microfacet-tori).
//
// Under the sobol sampler the passes of one render are parts of one scrambled sequence, not
// independent samples of the pixel mean (their spread is not their mean's error), so the 16
// renders are then 4-spp renders with seeds of their own (independent scramblings); every scene
// passes that way too.
//
// On failure the test writes <name>-ours.exr, <name>-reference.exr and <name>-heatmap.png
// (|z| per block) into its working directory and prints their paths.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <tuple>

#include "core/heatmap.h"
#include "core/image.h"
#include "core/pixel_statistics.h"
#include "kernels/renderer.h"
#include "scene/scene_loader.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

constexpr int kPasses = 16, kSppPerPass = 4, kBlock = 8, kPool = 1;
constexpr bool kLuminance = false;
constexpr PixelTestOptions kTest{0.01, 0.99};

struct Case {
  std::string scene, name;  ///< path under data/scenes, and the reference's name
  int width = 0, height = 0;
};

std::vector<Case> Cases() {
  std::vector<Case> cases;
  std::ifstream in(test::DataDir() + "/references/scenes.txt");
  std::string scene, res;
  while (in >> scene >> res) {
    Case c{scene, std::filesystem::path(scene).stem().string()};
    std::sscanf(res.c_str(), "%dx%d", &c.width, &c.height);
    cases.push_back(c);
  }
  return cases;
}

// The kPasses independent renders of one scene and seed, rendered once per test program:
// passes of one render under the independent sampler, renders of their own seeds under sobol.
const std::vector<Image>& Passes(const Case& c, uint64_t seed, SamplerType sampler = SamplerType::kIndependent) {
  static std::map<std::tuple<std::string, uint64_t, SamplerType>, std::vector<Image>> cache;
  std::vector<Image>& passes = cache[{c.scene, seed, sampler}];
  if (passes.empty()) {
    const SceneDesc scene = LoadScene(test::DataDir() + "/scenes/" + c.scene);
    const bool replicates = sampler == SamplerType::kSobol;
    for (int i = 0; i < kPasses; ++i) {
      RenderSettings s;
      s.width = c.width;
      s.height = c.height;
      s.sampler = sampler;
      s.spp = replicates ? kSppPerPass : kPasses * kSppPerPass;
      s.sampleBegin = replicates ? 0 : uint32_t(i * kSppPerPass);
      s.sampleEnd = replicates ? 0 : uint32_t((i + 1) * kSppPerPass);
      s.seed = replicates ? seed * kPasses + uint64_t(i) : seed;
      passes.push_back(RenderScene(scene, s).image);
    }
  }
  return passes;
}

const Image& Reference(const Case& c) {
  static std::map<std::string, Image> cache;
  Image& ref = cache[c.name];
  if (ref.Empty()) ref = ReadImage(test::DataDir() + "/references/" + c.name + ".exr");
  return ref;
}

PixelEstimate Estimate(const std::vector<Image>& passes) {
  return PoolVariance(EstimateFromRenders(passes, kBlock, kLuminance), kPool);
}

std::vector<Image> Transformed(std::vector<Image> passes, const std::function<void(Image*)>& change) {
  for (Image& p : passes) change(&p);
  return passes;
}

// Writes what a failing comparison needs to be looked at, and says where it went.
void WriteFailureImages(const Case& c, const std::vector<Image>& passes, const Image& ref, const PixelTestResult& r) {
  const std::string dir = std::filesystem::current_path().string() + "/";
  const std::string ours = dir + c.name + "-ours.exr", reference = dir + c.name + "-reference.exr",
                    heatmap = dir + c.name + "-heatmap.png";
  WriteExr(ours, EstimateFromRenders(passes).mean);
  WriteExr(reference, ref);
  HeatmapScale scale;
  scale.high = 2 * r.criticalZ;
  scale.ticks = {0, r.criticalZ, 2 * r.criticalZ};
  const std::vector<float> z = ExpandBlocks(r.absZ, kBlock, ref.Width(), ref.Height());
  WritePng(heatmap,
           RenderHeatmap(z, ref.Width(), ref.Height(), scale, Colormap::kViridis, HeatmapMagnification(ref.Height())));
  std::printf("  wrote %s\n  wrote %s\n  wrote %s (|z| per %dx%d block; failing above the middle tick)\n", ours.c_str(),
              reference.c_str(), heatmap.c_str(), kBlock, kBlock);
}

PixelTestResult AgainstReference(const Case& c, const std::vector<Image>& passes) {
  return PerPixelTest(Estimate(passes), ExactEstimate(Reference(c), kBlock, kLuminance), kTest);
}

std::string Summary(const PixelTestResult& r) {
  return fmt::format("{} of {} cells pass ({:.1f}%), mean z {:+.2f}, worst block ({}, {}) z {:+.2f}", r.passed, r.cells,
                     100.0 * r.passFraction, r.meanZ, r.worstX, r.worstY, r.worstZ);
}

TEST(Regression, OurScenesMatchTheirReferences) {
  const std::vector<Case> cases = Cases();
  ASSERT_EQ(cases.size(), 5u);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.scene);
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<Image>& passes = Passes(c, 1);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const PixelTestResult r = AgainstReference(c, passes);
    std::printf("%-32s %s (%.1f s)\n", c.scene.c_str(), Summary(r).c_str(), seconds);
    EXPECT_TRUE(r.pass) << Summary(r);
    if (!r.pass) WriteFailureImages(c, passes, Reference(c), r);
  }
}

// The sobol sampler's renders (as independent replicates) match the same references.
TEST(Regression, SobolReplicatesMatchTheReferences) {
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.scene);
    const PixelTestResult r = AgainstReference(c, Passes(c, 1, SamplerType::kSobol));
    std::printf("%-32s sobol: %s\n", c.scene.c_str(), Summary(r).c_str());
    EXPECT_TRUE(r.pass) << Summary(r);
  }
}

// The test is symmetric between two groups of our own renders: Welch's t-test per block.
TEST(Regression, TwoSeedsOfTheSameScenePass) {
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.scene);
    const PixelTestResult r = PerPixelTest(Estimate(Passes(c, 1)), Estimate(Passes(c, 2)), kTest);
    std::printf("%-32s seed 1 vs 2: %s\n", c.scene.c_str(), Summary(r).c_str());
    EXPECT_TRUE(r.pass) << Summary(r);
  }
}

// The smallest uniform brightening the test catches on each scene (by bisection on the same
// renders); a 5% change must be caught on the diffuse Cornell box.
TEST(Regression, DetectsABrighterImage) {
  for (const Case& c : Cases()) {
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
    double lo = 1.0, hi = 1.5;
    ASSERT_TRUE(fails(hi)) << "a 50% brighter image passes";
    for (int i = 0; i < 12; ++i) {
      const double mid = 0.5 * (lo + hi);
      (fails(mid) ? hi : lo) = mid;
    }
    std::printf("%-32s caught from %.1f%% brighter\n", c.scene.c_str(), 100.0 * (hi - 1.0));
    if (c.name == "cbox") {
      EXPECT_TRUE(fails(1.05)) << "5% brighter Cornell box passes";
    }
    EXPECT_LT(hi, 1.12) << "a uniform change of 12% goes unnoticed";
  }
}

// Where a change is easiest to see, without being trivial: the brightest 16x16 window of the
// reference (aligned to the blocks) that holds no directly visible light (no value above 1).
std::pair<int, int> LitWindow(const Image& ref) {
  double best = -1;
  std::pair<int, int> at{0, 0};
  for (int y0 = 0; y0 + 16 <= ref.Height(); y0 += kBlock)
    for (int x0 = 0; x0 + 16 <= ref.Width(); x0 += kBlock) {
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

// A 16x16 patch at half brightness (a lost light path, a darker material) must fail.
TEST(Regression, DetectsADarkPatch) {
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.scene);
    const auto [x0, y0] = LitWindow(Reference(c));
    const PixelTestResult r = AgainstReference(c, Transformed(Passes(c, 1), [&, x0 = x0, y0 = y0](Image* im) {
                                                 for (int y = y0; y < y0 + 16; ++y)
                                                   for (int x = x0; x < x0 + 16; ++x)
                                                     im->Set(x, y, im->At(x, y) * 0.5f);
                                               }));
    std::printf("%-32s half-dark 16x16 patch at (%d, %d): %s\n", c.scene.c_str(), x0, y0, Summary(r).c_str());
    EXPECT_FALSE(r.pass) << "a patch at half brightness goes unnoticed";
  }
}

}  // namespace
}  // namespace wf
