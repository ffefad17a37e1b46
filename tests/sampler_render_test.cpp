// The sobol sampler is unbiased and better stratified, on whole renders: the mean of many seeds'
// sobol renders equals the mean of many seeds' independent renders within their noise (Welch's
// t-test per block, as imgdiff's statistical mode), a few percent brighter image fails the same test,
// and across seeds the sobol renders vary less.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "core/pixel_statistics.h"
#include "kernels/renderer.h"
#include "scene/scene_loader.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

constexpr int kSeeds = 16, kSpp = 16, kBlock = 4;
constexpr PixelTestOptions kTest{0.01, 0.99};

// kSeeds renders with seeds 1.. (independent randomisations under either sampler).
std::vector<Image> Renders(const std::string& scene, int w, int h, SamplerType sampler) {
  const SceneDesc desc = LoadScene(test::DataDir() + "/scenes/" + scene);
  std::vector<Image> out;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    RenderSettings s;
    s.width = w;
    s.height = h;
    s.spp = kSpp;
    s.seed = uint64_t(seed);
    s.sampler = sampler;
    out.push_back(RenderScene(desc, s).image);
  }
  return out;
}

// Mean over cells and channels of a variance image.
double MeanVariance(const PixelEstimate& e) {
  double sum = 0;
  for (size_t i = 0; i < e.variance.PixelCount() * 3; ++i) sum += e.variance.Data()[i];
  return sum / double(e.variance.PixelCount() * 3);
}

// `brighten`: a bias the test must see (the regression suite's smallest caught ones: heavy
// tails through glass need more).
void ExpectSameMean(const std::string& scene, int w, int h, double minVarianceGain, float brighten) {
  SCOPED_TRACE(scene);
  const std::vector<Image> sobol = Renders(scene, w, h, SamplerType::kSobol);
  const std::vector<Image> independent = Renders(scene, w, h, SamplerType::kIndependent);
  // Pooled as the regression suite does: heavy tails (caustics) otherwise reject correct cells.
  const PixelEstimate a = PoolVariance(EstimateFromRenders(sobol, kBlock), 1);
  const PixelEstimate b = PoolVariance(EstimateFromRenders(independent, kBlock), 1);
  const PixelTestResult same = PerPixelTest(a, b, kTest);
  EXPECT_TRUE(same.pass) << same.passed << " of " << same.cells << " cells, worst z " << same.worstZ;
  // The test has the power to see a small bias: slightly brighter sobol renders fail it.
  std::vector<Image> brighter = sobol;
  for (Image& im : brighter)
    for (size_t i = 0; i < im.PixelCount() * 3; ++i) im.Data()[i] *= 1 + brighten;
  const PixelTestResult bright = PerPixelTest(PoolVariance(EstimateFromRenders(brighter, kBlock), 1), b, kTest);
  EXPECT_FALSE(bright.pass) << brighten * 100 << "% brighter passed: " << bright.passed << " of " << bright.cells;
  // The stratification at work: the variance across seeds, per block, is lower under sobol.
  const double gain = MeanVariance(EstimateFromRenders(independent, kBlock)) /
                      MeanVariance(EstimateFromRenders(sobol, kBlock));
  std::printf("%s: %d of %d cells agree, worst z %+.2f; variance independent / sobol %.2f\n", scene.c_str(),
              same.passed, same.cells, same.worstZ, gain);
  EXPECT_GT(gain, minVarianceGain);
}

TEST(SamplerRender, SobolMeanOverSeedsEqualsIndependentOnTheCornellBox) {
  ExpectSameMean("cbox/cbox.xml", 48, 48, 1.2, 0.03f);
}

TEST(SamplerRender, SobolMeanOverSeedsEqualsIndependentWithGlassAndGlossy) {
  ExpectSameMean("cbox/cbox-spheres.xml", 48, 48, 1.0, 0.08f);
  ExpectSameMean("microfacet/microfacet-tori.xml", 64, 36, 1.0, 0.05f);
}

}  // namespace
}  // namespace wf
