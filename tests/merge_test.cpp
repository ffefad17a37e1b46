// Distributed rendering: crop windows and sample passes rendered on their own and merged give
// the image of a single run, to float rounding; through EXR files too. Merged images merge
// again, and a render stopped mid-pass and resumed equals the uninterrupted one.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/image.h"
#include "core/image_merge.h"
#include "kernels/renderer.h"
#include "scene/scene_loader.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

RenderResult Part(const SceneDesc& scene, int x0, int y0, int x1, int y1, uint32_t s0, uint32_t s1) {
  RenderSettings s;
  s.width = 36;
  s.height = 28;
  s.spp = 8;
  s.seed = 9;
  s.cropX0 = x0;
  s.cropY0 = y0;
  s.cropX1 = x1;
  s.cropY1 = y1;
  s.sampleBegin = s0;
  s.sampleEnd = s1;
  return RenderScene(scene, s);
}

// The largest |a - b| / max(|b|, 1e-3) over every channel of two same-sized images.
double WorstRelativeError(const Image& a, const Image& b) {
  EXPECT_EQ(a.Width(), b.Width());
  EXPECT_EQ(a.Height(), b.Height());
  double worst = 0;
  for (size_t i = 0; i < a.PixelCount() * 3; ++i) {
    const double x = a.Data()[i], y = b.Data()[i];
    worst = std::max(worst, std::fabs(x - y) / std::max(1e-3, std::fabs(y)));
  }
  return worst;
}

void ExpectCropsAndPassesMerge(SamplerType sampler) {
  SceneDesc scene = LoadScene(test::DataDir() + "/scenes/cbox/cbox-spheres.xml");
  scene.sampler.type = sampler;
  const RenderResult full = Part(scene, 0, 0, 0, 0, 0, 0);
  std::vector<PartialImage> parts;
  const auto dir = std::filesystem::temp_directory_path();
  int k = 0;
  for (auto [y0, y1] : {std::pair{0, 11}, std::pair{11, 28}})
    for (auto [x0, x1] : {std::pair{0, 20}, std::pair{20, 36}})
      for (auto [s0, s1] : {std::pair{0u, 3u}, std::pair{3u, 8u}}) {
        const RenderResult r = Part(scene, x0, y0, x1, y1, s0, s1);
        // Round trip through an EXR with the weight channel, as the tools do.
        const std::string path = (dir / ("wf_merge_part_" + std::to_string(k++) + ".exr")).string();
        WriteExr(path, r.image, {}, &r.weights);
        parts.push_back({ReadImage(path), ReadExrWeights(path), r.cropX0, r.cropY0, path});
        std::filesystem::remove(path);
      }
  const MergedImage merged = MergePartialImages(parts, 0, 0, 36, 28);
  EXPECT_EQ(merged.uncovered, 0u);
  EXPECT_LT(WorstRelativeError(merged.image, full.image), 1e-5);
}

// Both samplers key every number by pixel and sample index, so crops and passes are the
// single run's pixels and samples.
TEST(Merge, CropsAndPassesMergeToTheSingleRun) {
  for (SamplerType sampler : {SamplerType::kIndependent, SamplerType::kSobol}) {
    SCOPED_TRACE(SamplerName(sampler));
    ExpectCropsAndPassesMerge(sampler);
  }
}

TEST(Merge, MergedImagesKeepWeightsAndMergeAgain) {
  // Four passes merged two by two, then the two merges merged: the single run again.
  const SceneDesc scene = LoadScene(test::DataDir() + "/scenes/cbox/cbox.xml");
  const RenderResult full = Part(scene, 0, 0, 0, 0, 0, 0);
  std::vector<PartialImage> halves;
  for (uint32_t s0 : {0u, 4u}) {
    const RenderResult a = Part(scene, 0, 0, 0, 0, s0, s0 + 1), b = Part(scene, 0, 0, 0, 0, s0 + 1, s0 + 4);
    MergedImage m = MergePartialImages({{a.image, a.weights, 0, 0, "a"}, {b.image, b.weights, 0, 0, "b"}}, 0, 0, 36, 28);
    halves.push_back({std::move(m.image), std::move(m.weights), 0, 0, "half"});
  }
  const MergedImage again = MergePartialImages(halves, 0, 0, 36, 28);
  EXPECT_LT(WorstRelativeError(again.image, full.image), 1e-5);
  for (size_t i = 0; i < again.weights.size(); ++i)
    ASSERT_NEAR(again.weights[i], full.weights[i], 1e-5 * full.weights[i]) << "pixel " << i;
}

void ExpectResumedRenderEqualsWhole(SamplerType sampler) {
  // A crop stopped after 3 wavefronts (mid-pass), resumed at the samples it holds, and the two
  // runs merged over the crop's window, as render --resume does.
  SceneDesc scene = LoadScene(test::DataDir() + "/scenes/cbox/cbox-spheres.xml");
  scene.sampler.type = sampler;
  const RenderResult whole = Part(scene, 5, 3, 30, 20, 0, 8);
  RenderSettings s;
  s.width = 36, s.height = 28, s.spp = 8, s.seed = 9;
  s.cropX0 = 5, s.cropY0 = 3, s.cropX1 = 30, s.cropY1 = 20;
  s.wavefrontSize = 333;  // not a pass's size: the stop falls inside a pass
  int asked = 0;
  s.shouldStop = [&] { return ++asked > 2; };
  const RenderResult first = RenderScene(scene, s);
  ASSERT_TRUE(first.stoppedEarly);
  EXPECT_EQ(first.samples, 3u * 333u);
  s.shouldStop = nullptr;
  s.firstSample = first.samples;
  s.wavefrontSize = 1000;
  const RenderResult rest = RenderScene(scene, s);
  EXPECT_EQ(rest.firstSample, first.samples);
  EXPECT_EQ(first.samples + rest.samples, whole.samples);
  const MergedImage merged = MergePartialImages(
      {{first.image, first.weights, 5, 3, "first"}, {rest.image, rest.weights, 5, 3, "rest"}}, 5, 3, 25, 17);
  EXPECT_EQ(merged.uncovered, 0u);
  EXPECT_LT(WorstRelativeError(merged.image, whole.image), 1e-5);
  // Nothing left to render is an error, not an empty image.
  s.firstSample = whole.samples;
  EXPECT_THROW(RenderScene(scene, s), Error);
}

// Under both samplers.
TEST(Merge, AResumedRenderEqualsTheUninterruptedOne) {
  for (SamplerType sampler : {SamplerType::kIndependent, SamplerType::kSobol}) {
    SCOPED_TRACE(SamplerName(sampler));
    ExpectResumedRenderEqualsWhole(sampler);
  }
}

TEST(Merge, RejectsPartsOutsideTheImageAndBadRanges) {
  const SceneDesc scene = LoadScene(test::DataDir() + "/scenes/cbox/cbox.xml");
  EXPECT_THROW(Part(scene, 30, 0, 40, 10, 0, 0), Error);  // crop beyond the 36 px width
  EXPECT_THROW(Part(scene, 0, 0, 0, 0, 5, 5), Error);     // empty sample range
  PartialImage p{Image(4, 4), std::vector<float>(16, 1.0f), 34, 0, "p.exr"};
  EXPECT_THROW(MergePartialImages({p}, 0, 0, 36, 28), Error);
  p.x0 = 2;  // inside the image, but left of a window starting at x = 4
  EXPECT_THROW(MergePartialImages({p}, 4, 0, 20, 28), Error);
}

}  // namespace
}  // namespace wf
