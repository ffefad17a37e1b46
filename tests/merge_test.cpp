// Distributed rendering: crop windows and sample passes rendered on their own and merged give
// the image of a single run, to float rounding; through EXR files too.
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

TEST(Merge, CropsAndPassesMergeToTheSingleRun) {
  const SceneDesc scene = LoadScene(test::DataDir() + "/scenes/cbox/cbox-spheres.xml");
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
  size_t uncovered = 1;
  const Image merged = MergePartialImages(parts, 36, 28, &uncovered);
  EXPECT_EQ(uncovered, 0u);
  double worst = 0;
  for (size_t i = 0; i < merged.PixelCount() * 3; ++i) {
    const double a = merged.Data()[i], b = full.image.Data()[i];
    worst = std::max(worst, std::fabs(a - b) / std::max(1e-3, std::fabs(b)));
  }
  EXPECT_LT(worst, 1e-5);
}

TEST(Merge, RejectsPartsOutsideTheImageAndBadRanges) {
  const SceneDesc scene = LoadScene(test::DataDir() + "/scenes/cbox/cbox.xml");
  EXPECT_THROW(Part(scene, 30, 0, 40, 10, 0, 0), Error);  // crop beyond the 36 px width
  EXPECT_THROW(Part(scene, 0, 0, 0, 0, 5, 5), Error);     // empty sample range
  PartialImage p{Image(4, 4), std::vector<float>(16, 1.0f), 34, 0, "p.exr"};
  EXPECT_THROW(MergePartialImages({p}, 36, 28), Error);
}

}  // namespace
}  // namespace wf
