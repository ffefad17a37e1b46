// The sobol sampler is unbiased and better stratified, on whole renders: the mean of many seeds'
// sobol renders equals the mean of many seeds' independent renders within their noise (imgdiff's
// statistical comparison of two groups: Welch's t-test per block, the whole image and windows),
// a few percent brighter image fails the same test, and across seeds the sobol renders vary less.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "tools/analysis/image_comparison.h"
#include "tools/analysis/pixel_statistics.h"
#include "kernels/renderer.h"
#include "scene/scene_loader.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

constexpr int kSeeds = 16, kSpp = 16, kBlock = 4;
constexpr ComparisonOptions kTest{0.01, 0.99, 1, kBlock};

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
  const PixelEstimate a = EstimateFromRenders(sobol, kBlock), b = EstimateFromRenders(independent, kBlock);
  const ImageComparison same = CompareEstimates(a, b, kTest);
  EXPECT_TRUE(same.pass) << ComparisonSummary(same);
  // The test has the power to see a small bias: slightly brighter sobol renders fail it.
  std::vector<Image> brighter = sobol;
  for (Image& im : brighter)
    for (size_t i = 0; i < im.PixelCount() * 3; ++i) im.Data()[i] *= 1 + brighten;
  const ImageComparison bright = CompareEstimates(EstimateFromRenders(brighter, kBlock), b, kTest);
  EXPECT_FALSE(bright.pass) << brighten * 100 << "% brighter passed: " << ComparisonSummary(bright);
  // The stratification at work: the variance across seeds, per block, is lower under sobol.
  const double gain = MeanVariance(EstimateFromRenders(independent, kBlock)) /
                      MeanVariance(EstimateFromRenders(sobol, kBlock));
  std::printf("%s: %s; variance independent / sobol %.2f\n", scene.c_str(), ComparisonSummary(same).c_str(), gain);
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
