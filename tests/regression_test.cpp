// Regression image diffs: our scenes rendered at low spp against stored high-spp references
// (data/references, made by tools/make_regression_refs.sh). Noise-aware: the blurred (8x8)
// difference to the reference must be of the size of the blurred difference between two of our
// own renders with different seeds (the noise floor); a real change makes it much larger.
// On failure the images are written to the test's working directory.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/image.h"
#include "core/image_metrics.h"
#include "kernels/renderer.h"
#include "scene/scene_loader.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

struct Case {
  std::string scene;
  int width, height;
};

std::vector<Case> Cases() {
  std::vector<Case> cases;
  std::ifstream in(test::DataDir() + "/references/scenes.txt");
  std::string scene, res;
  while (in >> scene >> res) {
    Case c{scene, 0, 0};
    std::sscanf(res.c_str(), "%dx%d", &c.width, &c.height);
    cases.push_back(c);
  }
  return cases;
}

Image Render(const SceneDesc& scene, const Case& c, uint64_t seed) {
  RenderSettings s;
  s.width = c.width;
  s.height = c.height;
  s.spp = 64;
  s.seed = seed;
  return RenderScene(scene, s).image;
}

TEST(Regression, OurScenesMatchTheirReferences) {
  const std::vector<Case> cases = Cases();
  ASSERT_EQ(cases.size(), 5u);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.scene);
    const SceneDesc scene = LoadScene(test::DataDir() + "/scenes/" + c.scene);
    const std::string name = c.scene.substr(c.scene.find('/') + 1, c.scene.size() - c.scene.find('/') - 5);
    const Image ref = ReadImage(test::DataDir() + "/references/" + name + ".exr");
    const Image a = Render(scene, c, 1), b = Render(scene, c, 2);
    const double toRef = BlurredMeanAbsDifference(a, ref, 8);
    const double noise = BlurredMeanAbsDifference(a, b, 8);
    const double meanRatio = MeanValue(a) / MeanValue(ref);
    std::printf("%-32s blurred |ours - ref| %.5f, noise floor %.5f, mean ratio %.4f\n", c.scene.c_str(), toRef, noise,
                meanRatio);
    // a - ref holds one render's noise, a - b two: an unbiased render gives toRef ~ 0.7 noise.
    const bool ok = toRef < 1.2 * noise + 1e-4 && std::fabs(meanRatio - 1) < 0.03;
    EXPECT_TRUE(ok) << "blurred |ours - reference| " << toRef << ", noise floor " << noise << ", mean ratio "
                    << meanRatio;
    if (!ok) {
      WriteExr(name + "-ours.exr", a);
      WriteExr(name + "-reference.exr", ref);
      std::printf("wrote %s-ours.exr and %s-reference.exr\n", name.c_str(), name.c_str());
    }
  }
}

}  // namespace
}  // namespace wf
