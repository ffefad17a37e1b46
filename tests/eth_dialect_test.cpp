// The ETH Zurich edition of Nori (scene/dialect.h): its camera convention (no x flip), its
// scenes loading and rendering under --dialect eth, and its integrators `av` and `direct`.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "tools/analysis/pixel_statistics.h"
#include "tools/analysis/t_test.h"
#include "kernels/camera_rays.h"
#include "kernels/plan.h"
#include "kernels/renderer.h"
#include "tools/analysis/sample_statistics.h"
#include "scene/camera.h"
#include "scene/dialect.h"
#include "scene/scene_features.h"
#include "scene/scene_loader.h"
#include "tests/render_determinism.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

Image FlipLeftRight(const Image& a) {
  Image b(a.Width(), a.Height());
  for (int y = 0; y < a.Height(); ++y)
    for (int x = 0; x < a.Width(); ++x) b.Set(a.Width() - 1 - x, y, a.At(x, y));
  return b;
}

std::vector<Image> Renders(const SceneDesc& scene, uint64_t firstSeed, int count, bool flip) {
  std::vector<Image> out;
  for (int k = 0; k < count; ++k) {
    RenderSettings s;
    s.width = s.height = 32;
    s.spp = 16;
    s.seed = firstSeed + uint64_t(k);
    const Image im = RenderScene(scene, s).image;
    out.push_back(flip ? FlipLeftRight(im) : im);
  }
  return out;
}

TEST(EthDialect, CameraMirrorsFilmX) {
  CameraDesc d;
  d.toWorld = Transform::LookAt({1, 2, 3}, {0, 0, 0}, {0, 1, 0});
  d.fov = 50;
  d.width = 64;
  d.height = 48;
  const CameraModel nori = MakeCameraModel(d);
  d.flipX = false;
  const CameraModel eth = MakeCameraModel(d);
  for (float x : {0.0f, 5.5f, 32.0f, 63.25f})
    for (float y : {0.0f, 17.0f, 48.0f}) {
      const CameraRay a = GenerateCameraRay(eth, {x, y}, {0, 0});
      const CameraRay b = GenerateCameraRay(nori, {64.0f - x, y}, {0, 0});
      EXPECT_NEAR(a.direction.x, b.direction.x, 1e-6f);
      EXPECT_NEAR(a.direction.y, b.direction.y, 1e-6f);
      EXPECT_NEAR(a.direction.z, b.direction.z, 1e-6f);
      EXPECT_EQ(a.origin.x, b.origin.x);
    }
}

TEST(EthDialect, NamesAndApply) {
  EXPECT_EQ(DialectFromName("eth"), Dialect::kEth);
  EXPECT_EQ(DialectFromName("nori"), Dialect::kNori);
  EXPECT_FALSE(DialectFromName("ETH").has_value());
  SceneDesc s;
  ApplyDialect(s, Dialect::kEth);
  EXPECT_FALSE(s.camera.flipX);
  EXPECT_STREQ(DialectName(s.dialect), "eth");
}

// A scene with no dialect-specific feature: the original's render, mirrored, has the ETH
// render's expected value in every 4x4 block (Welch's test on independent renders; the
// samples differ, since the sampler is keyed by pixel). The unmirrored one must fail: the
// Cornell box's red and green walls swap sides, so the test has the power to see a flip.
TEST(EthDialect, MirroredOriginalMatchesEthStatistically) {
  SceneDesc nori = LoadScene(test::DataDir() + "/scenes/cbox/cbox.xml");
  SceneDesc eth = nori;
  ApplyDialect(eth, Dialect::kEth);
  const PixelEstimate e = PoolVariance(EstimateFromRenders(Renders(eth, 1, 8, false), 4), 1);
  const PixelEstimate mirrored = PoolVariance(EstimateFromRenders(Renders(nori, 101, 8, true), 4), 1);
  const PixelEstimate plain = PoolVariance(EstimateFromRenders(Renders(nori, 101, 8, false), 4), 1);
  const PixelTestResult same = PerPixelTest(e, mirrored, {});
  EXPECT_TRUE(same.pass) << same.passed << " of " << same.cells << ", worst z " << same.worstZ;
  const PixelTestResult flipped = PerPixelTest(e, plain, {});
  EXPECT_FALSE(flipped.pass) << flipped.passed << " of " << flipped.cells;
}

// The analytic cases of data/tests/eth-integrators.xml (derivations in the file).
TEST(EthIntegrators, AnalyticTTests) {
  const SceneFile f = LoadSceneFile(test::DataDir() + "/tests/eth-integrators.xml");
  ASSERT_TRUE(f.test.has_value());
  const TestDesc& t = *f.test;
  ASSERT_EQ(t.references.size(), t.scenes.size());
  const double alpha = SidakSignificance(t.significanceLevel, int(t.scenes.size()));
  for (size_t i = 0; i < t.scenes.size(); ++i) {
    const RunningStats st = SceneLuminanceStats(t.scenes[i], 100000, 1);
    const TTestResult r = StudentTTest(st, t.references[i], alpha);
    EXPECT_TRUE(r.pass) << "case " << i << " (" << t.scenes[i].integrator.type << "): " << r.summary;
  }
}

TEST(EthIntegrators, PlansRunOnlyWhatTheSceneHas) {
  const SceneFile f = LoadSceneFile(test::DataDir() + "/tests/eth-integrators.xml");
  const SceneDesc& twoLights = f.test->scenes[1];
  const std::string direct = DescribePlan(MakePlan(twoLights.integrator, ComputeSceneFeatures(twoLights)));
  EXPECT_NE(direct.find("sample-point-light 0"), std::string::npos) << direct;
  EXPECT_NE(direct.find("sample-point-light 1"), std::string::npos) << direct;
  EXPECT_EQ(direct.find("bsdf"), std::string::npos) << direct;
  const SceneDesc& av = f.test->scenes[2];
  const std::string avPlan = DescribePlan(MakePlan(av.integrator, ComputeSceneFeatures(av)));
  EXPECT_NE(avPlan.find("sample-average-visibility"), std::string::npos) << avPlan;
  EXPECT_NEAR(av.integrator.length, 2.0f, 0);
}

// `direct` with one point light is the same estimate as `direct_ems`, which draws no random
// numbers for a single point light: equal to float rounding, pixel by pixel.
TEST(EthIntegrators, DirectEqualsDirectEmsWithOnePointLight) {
  SceneFile f = LoadSceneFile(test::DataDir() + "/tests/eth-integrators.xml");
  SceneDesc a = f.test->scenes[0];
  a.camera.toWorld = Transform::LookAt({0.3f, 1.0f, 0.2f}, {0, 0, 0}, {0, 0, 1});  // oblique: cosines vary
  SceneDesc b = a;
  b.integrator.type = "direct_ems";
  RenderSettings s;
  s.width = s.height = 16;
  s.spp = 4;
  const Image ia = RenderScene(a, s).image, ib = RenderScene(b, s).image;
  double sum = 0;
  for (size_t i = 0; i < ia.PixelCount() * 3; ++i) sum += ia.Data()[i];
  EXPECT_GT(sum / double(ia.PixelCount() * 3), 0.1);  // lit, not black
  for (size_t i = 0; i < ia.PixelCount() * 3; ++i)
    EXPECT_NEAR(ia.Data()[i], ib.Data()[i], 1e-5f * (1.0f + ib.Data()[i])) << i;
}

// av and direct give the same image bit for bit whatever the threads, stream and wavefront
// sizes (streams of 37 paths: not lane multiples).
TEST(EthIntegrators, BitwiseIdenticalForAnyThreadCountAndStreamSize) {
  const SceneFile f = LoadSceneFile(test::DataDir() + "/tests/eth-integrators.xml");
  for (size_t k : {size_t(1), size_t(3)}) {
    SceneDesc scene = f.test->scenes[k];
    scene.camera.toWorld = Transform::LookAt({0.3f, 0.6f, 0.2f}, {0, 0, 0}, {0, 0, 1});
    test::ExpectSameImageForAnyThreadsAndStreams(scene, 24, 24);
  }
}

// Every shared ETH scene that needs no feature beyond this build loads and renders (tiny, 1 spp)
// under --dialect eth with no error and no rejected sample.
TEST(EthScenes, RenderUnderTheEthDialect) {
  const std::string dir = test::EthDir();
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "ETH scenes not found at " << dir;
  const char* scenes[] = {"pa1/sphere-mesh.xml", "pa3/odyssey/odyssey_ems.xml", "pa3/odyssey/odyssey_mats.xml",
                          "pa3/odyssey/odyssey_mis.xml", "pa3/sphere/sphere_mesh_ems.xml",
                          "pa3/sphere/sphere2_mesh_ems.xml", "pa3/veach_mi/veach_mis.xml",
                          "pa4/table/table_path_mats.xml", "pa4/table/table_path_mis.xml",
                          // analytic spheres
                          "pa1/sphere-analytic.xml", "pa3/sphere/sphere_ems.xml", "pa3/sphere/sphere_mats.xml",
                          "pa3/sphere/sphere2_ems.xml", "pa3/sphere/sphere2_mats.xml",
                          "pa3/sphere/sphere_pointlights_ems.xml",
                          // checkerboard textures (on a sphere's uv and on an OBJ's)
                          "pa1/sphere-texture.xml", "pa1/mesh-texture.xml"};
  for (const char* name : scenes) {
    SCOPED_TRACE(name);
    SceneDesc scene = LoadScene(dir + "/" + name);
    ApplyDialect(scene, Dialect::kEth);
    RenderSettings s;
    s.width = 24;
    s.height = 16;
    s.spp = 1;
    const RenderResult r = RenderScene(scene, s);
    EXPECT_EQ(r.rejectedSamples, 0u);
    EXPECT_GT(r.closestRays, 0u);
  }
}

}  // namespace
}  // namespace wf
