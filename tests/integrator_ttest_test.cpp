// Scene-mode t-tests of the integrators: Nori's own test files and ours (data/tests), each case
// a whole scene whose mean luminance is known. Sidak-corrected over the cases of a file.
#include <gtest/gtest.h>

#include <string>

#include "tools/analysis/t_test.h"
#include "tools/analysis/sample_statistics.h"
#include "scene/scene_loader.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

// Every case with both samplers: independent per-sample values, and sobol replicates.
void RunSceneTTests(const std::string& path) {
  const SceneFile f = LoadSceneFile(path);
  ASSERT_TRUE(f.test.has_value()) << path << " is not a test file";
  const TestDesc& t = *f.test;
  ASSERT_FALSE(t.scenes.empty());
  ASSERT_GE(t.references.size(), t.scenes.size());
  const double alpha = SidakSignificance(t.significanceLevel, int(t.scenes.size()));
  const size_t first = t.references.size() - t.scenes.size();  // BSDF cases come first
  const uint64_t samples = t.sampleCount > 0 ? uint64_t(t.sampleCount) : 100000;
  for (SamplerType sampler : {SamplerType::kIndependent, SamplerType::kSobol})
    for (size_t i = 0; i < t.scenes.size(); ++i) {
      const RunningStats st = SceneLuminanceEstimates(t.scenes[i], samples, 1, sampler);
      const TTestResult r = StudentTTest(st, t.references[first + i], alpha);
      EXPECT_TRUE(r.pass) << path << " case " << i << " (" << t.scenes[i].integrator.type << ", "
                          << SamplerName(sampler) << "): " << r.summary;
    }
}

TEST(IntegratorTTest, NoriWhittedMeshLights) {
  WF_REQUIRE_NORI();
  RunSceneTTests(test::NoriDir() + "/scenes/pa4/tests/test-mesh.xml");
}
TEST(IntegratorTTest, NoriWhittedFurnace) {
  WF_REQUIRE_NORI();
  RunSceneTTests(test::NoriDir() + "/scenes/pa4/tests/test-mesh-furnace.xml");
}
TEST(IntegratorTTest, NoriPathTracersDirect) {
  WF_REQUIRE_NORI();
  RunSceneTTests(test::NoriDir() + "/scenes/pa5/tests/test-direct.xml");
}
TEST(IntegratorTTest, NoriPathTracersFurnace) {
  WF_REQUIRE_NORI();
  RunSceneTTests(test::NoriDir() + "/scenes/pa5/tests/test-furnace.xml");
}
TEST(IntegratorTTest, FurnaceWithMirrorAndGlassObjects) {
  RunSceneTTests(test::DataDir() + "/tests/furnace-objects.xml");
}
TEST(IntegratorTTest, PolygonLightsAllIntegrators) {
  RunSceneTTests(test::DataDir() + "/tests/polygon-lights.xml");
}

}  // namespace
}  // namespace wf
