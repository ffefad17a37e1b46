// Nori's statistical test files and ours (data/tests/chi2test-*.xml, ttest-*.xml) through the
// library behind the `stattest` tool, so ctest and the tool agree; the ttest references of our
// files recomputed by quadrature (a stale reference fails); and the runner's handling of
// malformed files and of scene cases without an integrator.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/scene_loader.h"
#include "tests/test_paths.h"
#include "tools/stat_runner.h"

namespace wf {
namespace {

namespace fs = std::filesystem;

// Our BSDF test files: data/tests/<prefix>*.xml for the prefixes chi2test- and ttest- (the other
// files there are scene t-tests of the integrators, run by integrator_ttest_test).
std::vector<std::string> OurFiles(const std::vector<std::string>& prefixes) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(test::DataDir() + "/tests")) {
    const std::string name = e.path().filename().string();
    for (const std::string& p : prefixes)
      if (e.path().extension() == ".xml" && name.rfind(p, 0) == 0) files.push_back(name);
  }
  std::sort(files.begin(), files.end());
  return files;
}

// "ttest-roughdielectric.xml" -> "ttest_roughdielectric" for gtest's test names.
std::string TestName(const testing::TestParamInfo<std::string>& info) {
  std::string n = info.param.substr(0, info.param.size() - 4);
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

// Every file passes with Philox's points and with scrambled Sobol points. Sobol's replicate
// t-tests resolve errors of ~1e-5 where Philox's resolve ~1e-3: with `exactUnderSobol` a
// BSDF-mode ttest is held there to the quadrature's references (Nori's published microfacet
// references are off by up to 1.6e-4, e.g. 0.215733 at 45 degrees where the quadrature and the
// sobol mean both give 0.215892).
void ExpectFilePasses(const std::string& path, bool exactUnderSobol = false) {
  for (SamplerType sampler : {SamplerType::kIndependent, SamplerType::kSobol}) {
    std::ostringstream log;
    StatRunOptions o;
    o.log = &log;
    o.sampler = sampler;
    SceneFile f = LoadSceneFile(path);
    ASSERT_TRUE(f.test) << path;
    if (exactUnderSobol && sampler == SamplerType::kSobol) {
      const std::vector<double> exact = ComputeTTestReferences(*f.test);
      f.test->references.assign(exact.begin(), exact.end());
    }
    const StatFileResult r = RunStatTest(*f.test, o);
    std::printf("[%s] %s%s\n", SamplerName(sampler), log.str().c_str(), r.Summary().c_str());
    EXPECT_TRUE(r.Pass()) << SamplerName(sampler) << "\n" << log.str();
    EXPECT_GT(r.passed, 0) << path;
  }
}

TEST(StatTestFiles, NoriChi2Microfacet) {
  WF_REQUIRE_NORI();
  ExpectFilePasses(test::NoriDir() + "/scenes/pa5/tests/chi2test-microfacet.xml");
}

TEST(StatTestFiles, NoriTTestMicrofacet) {
  WF_REQUIRE_NORI();
  ExpectFilePasses(test::NoriDir() + "/scenes/pa5/tests/ttest-microfacet.xml", true);
}

// The power the sobol replicates buy: against Nori's own references the 45-degree case fails
// under sobol (its reference is 1.6e-4 low) while Philox's 100000 samples cannot tell.
TEST(StatTestFiles, SobolReplicatesResolveNoriMicrofacetReferenceError) {
  WF_REQUIRE_NORI();
  const std::string path = test::NoriDir() + "/scenes/pa5/tests/ttest-microfacet.xml";
  StatRunOptions o;
  EXPECT_TRUE(RunStatTestFile(path, o).Pass());
  o.sampler = SamplerType::kSobol;
  const StatFileResult r = RunStatTestFile(path, o);
  ASSERT_GE(r.cases.size(), 2u);
  EXPECT_NE(r.cases[1].line.find("FAIL"), std::string::npos) << r.cases[1].line;
  EXPECT_NE(r.cases[1].line.find("angle=45"), std::string::npos) << r.cases[1].line;
}

class OurStatFile : public testing::TestWithParam<std::string> {};

TEST_P(OurStatFile, Passes) { ExpectFilePasses(test::DataDir() + "/tests/" + GetParam()); }

INSTANTIATE_TEST_SUITE_P(DataTests, OurStatFile,
                         testing::ValuesIn(OurFiles({"chi2test-", "ttest-"})), TestName);

// The references written in our ttest files must be what the quadrature gives today: a change
// of a BSDF that moves its albedo makes the file stale, and this fails. 1e-5 relative covers
// the SIMD target the batch Eval dispatches to (FMA rounding); the t-tests resolve ~1e-3.
class OurTTestFile : public testing::TestWithParam<std::string> {};

TEST_P(OurTTestFile, ReferencesAreCurrent) {
  const SceneFile f = LoadSceneFile(test::DataDir() + "/tests/" + GetParam());
  ASSERT_TRUE(f.test);
  const std::vector<double> refs = ComputeTTestReferences(*f.test);
  ASSERT_EQ(refs.size(), f.test->references.size());
  for (size_t i = 0; i < refs.size(); ++i)
    EXPECT_NEAR(f.test->references[i], refs[i], 1e-5 * std::max(1.0, std::fabs(refs[i])))
        << GetParam() << " reference " << i << ": run stattest --compute-references";
}

INSTANTIATE_TEST_SUITE_P(DataTests, OurTTestFile, testing::ValuesIn(OurFiles({"ttest-"})),
                         TestName);

// Nori's published microfacet references agree with our quadrature of Eval to their precision.
TEST(StatTestFiles, QuadratureReproducesNoriMicrofacetReferences) {
  WF_REQUIRE_NORI();
  const SceneFile f = LoadSceneFile(test::NoriDir() + "/scenes/pa5/tests/ttest-microfacet.xml");
  const std::vector<double> refs = ComputeTTestReferences(*f.test);
  for (size_t i = 0; i < refs.size(); ++i)
    EXPECT_NEAR(refs[i], f.test->references[i], 5e-4) << "case " << i;
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = (fs::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(StatTestRunner, MalformedFileIsOneLineErrorWithLocation) {
  const std::string path =
      WriteTemp("wf_stattest_bad.xml",
                "<test type=\"ttest\">\n  <bsdf type=\"diffuse\">\n"
                "    <float name=\"albedo\" value=\"0.5\"/>\n  </bsdf>\n</test>\n");
  try {
    RunStatTestFile(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ":"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  const std::string scene = WriteTemp("wf_stattest_scene.xml", "<scene/>\n");
  EXPECT_THROW(RunStatTestFile(scene), Error);
}

TEST(StatTestRunner, SceneCasesSkipWithoutIntegratorAndUseTheHook) {
  WF_REQUIRE_NORI();
  const std::string file = test::NoriDir() + "/scenes/pa5/tests/test-furnace.xml";
  const StatFileResult skipped = RunStatTestFile(file);
  EXPECT_TRUE(skipped.Pass());
  EXPECT_EQ(skipped.skipped, 6);
  ASSERT_FALSE(skipped.cases.empty());
  EXPECT_NE(skipped.cases[0].line.find("SKIP"), std::string::npos);
  EXPECT_NE(skipped.cases[0].line.find("needs integrator path_ems"), std::string::npos);
  // A hook that knows the answer (2 for albedo 0.5, 5 for 0.8) passes every case.
  StatRunOptions o;
  o.estimateSceneCase = [](const SceneDesc& s, uint64_t n) -> std::optional<RunningStats> {
    RunningStats st;
    const double v = 1 / (1 - double(s.bsdfs.at(size_t(s.meshes.at(0).bsdf)).colour.r));
    for (uint64_t i = 0; i < n; ++i) st.Add(v);
    return st;
  };
  const StatFileResult hooked = RunStatTestFile(file, o);
  EXPECT_EQ(hooked.passed, 6);
  EXPECT_TRUE(hooked.Pass());
}

}  // namespace
}  // namespace wf
