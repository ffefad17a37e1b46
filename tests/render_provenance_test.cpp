// Render provenance (core/render_provenance.h): the wf.* attributes read back from EXR headers,
// and which pairs of renders share random numbers.
#include "core/render_provenance.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "core/error.h"
#include "core/image.h"

namespace wf {
namespace {

namespace fs = std::filesystem;

class RenderProvenanceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wf_provenance_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::map<std::string, std::string>& attributes) {
    const std::string path = (dir_ / name).string();
    WriteExr(path, Image(2, 2, Color3(0.5f)), attributes);
    return path;
  }
  fs::path dir_;
};

RenderProvenance Render(const std::string& path, uint64_t seed, uint32_t begin, uint32_t end) {
  RenderProvenance p;
  p.path = path;
  p.seed = seed;
  p.samples = std::make_pair(begin, end);
  return p;
}

TEST_F(RenderProvenanceTest, ReadsWhatRenderWrites) {
  const std::string path = Write("a.exr", {{"wf.seed", "18446744073709551615"},
                                           {"wf.samples", "12 20"},
                                           {"wf.integrator", "path_mis"},
                                           {"wf.scene", "/x/cbox.xml"},
                                           {"wf.sampler", "sobol"},
                                           {"other", "kept out"}});
  const RenderProvenance p = ReadRenderProvenance(path);
  ASSERT_TRUE(p.seed.has_value());
  EXPECT_EQ(*p.seed, 18446744073709551615ull);
  EXPECT_EQ(p.SamplesPerPixel(), 8u);
  EXPECT_EQ(p.samples->first, 12u);
  EXPECT_EQ(p.integrator, "path_mis");
  EXPECT_EQ(p.scene, "/x/cbox.xml");
  EXPECT_EQ(p.sampler, "sobol");
  EXPECT_EQ(p.attributes.count("other"), 0u);
  EXPECT_EQ(p.attributes.at("wf.samples"), "12 20");
  // Nothing recorded: a PNG, or an EXR of another program.
  const RenderProvenance none = ReadRenderProvenance(Write("b.exr", {}));
  EXPECT_FALSE(none.seed.has_value());
  EXPECT_EQ(none.SamplesPerPixel(), 0u);
  EXPECT_FALSE(ReadRenderProvenance((dir_ / "c.png").string()).seed.has_value());
}

TEST_F(RenderProvenanceTest, MalformedAttributesNameTheFile) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"wf.seed", "12x"}, {"wf.seed", ""}, {"wf.seed", "-3"}, {"wf.seed", "18446744073709551616"}, {"wf.samples", "5"}, {"wf.samples", "9 3"}};
  for (const auto& [name, value] : bad) {
    const std::string path = Write("bad.exr", {{name, value}});
    try {
      ReadRenderProvenance(path);
      ADD_FAILURE() << name << "='" << value << "' accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("bad.exr"), std::string::npos) << e.what();
    }
  }
}

TEST(RenderProvenance, SharedRandomNumbersNeedTheSameSeedAndOverlappingSamples) {
  const RenderProvenance a = Render("a", 0, 0, 64), b = Render("b", 0, 32, 96), c = Render("c", 0, 64, 128),
                         d = Render("d", 1, 0, 64);
  EXPECT_NE(SharedRandomNumbers(a, b).find("share seed 0"), std::string::npos);
  EXPECT_EQ(SharedRandomNumbers(a, c), "");  // disjoint passes of one render
  EXPECT_EQ(SharedRandomNumbers(a, d), "");  // another seed
  RenderProvenance merged = a;               // merge records the seed, not the range
  merged.samples.reset();
  EXPECT_NE(SharedRandomNumbers(merged, c), "");
  RenderProvenance unknown;  // no seed recorded: assumed independent
  EXPECT_EQ(SharedRandomNumbers(unknown, a), "");
  const std::vector<std::string> within = DependentWithinGroup({a, b, c, d});
  EXPECT_EQ(within.size(), 2u);  // a-b and b-c
  EXPECT_EQ(DependentAcrossGroups({a, c}, {d}).size(), 0u);
  EXPECT_EQ(DependentAcrossGroups({a, c}, {b}).size(), 2u);
}

// The hook for quasi-Monte Carlo samplers: their passes are not independent draws.
TEST(RenderProvenance, OnlyIndependentSamplersGiveIndependentPasses) {
  EXPECT_TRUE(SamplerGivesIndependentPasses(""));
  EXPECT_TRUE(SamplerGivesIndependentPasses("independent"));
  EXPECT_FALSE(SamplerGivesIndependentPasses("sobol"));
  RenderProvenance a = Render("a", 0, 0, 4), b = Render("b", 0, 4, 8);
  a.sampler = b.sampler = "sobol";
  EXPECT_EQ(DependentWithinGroup({a, b}).size(), 2u);
  EXPECT_TRUE(DependentWithinGroup({a}).empty());
}

}  // namespace
}  // namespace wf
