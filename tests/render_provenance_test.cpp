// Render provenance (tools/analysis/render_provenance.h): partial headers read back from EXRs, which pairs
// of images are one render twice (refused), and which share random numbers (warned about).
#include "tools/analysis/render_provenance.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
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

// A 4x4 render's header: seed, sampler, scene hash, samples [s0, s1) of every pixel.
PartialHeader Header(const std::string& seed, uint32_t s0, uint32_t s1, const std::string& sampler = "independent",
                     const std::string& sceneHash = "h1") {
  PartialHeader h;
  h.identity = {sceneHash, "nori", sampler, "path_mis", seed, "4 4", "error bound"};
  h.x1 = h.y1 = 4;
  const uint64_t n = 16ull * (s1 - s0);
  h.record = {SampleBlock{0, 0, 4, 4, s0, s1, n, n}};
  return h;
}

RenderProvenance Render(const std::string& path, const PartialHeader& h) { return {path, h}; }

TEST_F(RenderProvenanceTest, ReadsWhatRenderWrites) {
  const RenderProvenance p = ReadRenderProvenance(Write("a.exr", PartialHeaderAttributes(Header("7", 12, 20))));
  ASSERT_TRUE(p.header.has_value());
  EXPECT_EQ(p.header->identity.seed, "7");
  EXPECT_DOUBLE_EQ(p.SamplesPerPixel(), 8.0);
  // Nothing recorded: an EXR of another program, a PNG.
  const RenderProvenance none = ReadRenderProvenance(Write("b.exr", {{"wf.meanRenders", "8"}}));
  EXPECT_FALSE(none.header.has_value());
  EXPECT_EQ(none.SamplesPerPixel(), 0.0);
  EXPECT_FALSE(ReadRenderProvenance((dir_ / "c.png").string()).header.has_value());
}

// Half of a 4x4 window done: the samples per pixel are the average over the window.
TEST(RenderProvenance, SamplesPerPixelAveragesTheRecord) {
  PartialHeader h = Header("1", 0, 8);
  h.record = {SampleBlock{0, 0, 4, 2, 0, 8, 64, 64}, SampleBlock{0, 2, 4, 4, 0, 8, 0, 64}};
  EXPECT_DOUBLE_EQ(Render("a", h).SamplesPerPixel(), 4.0);
}

TEST_F(RenderProvenanceTest, MalformedHeadersNameTheFile) {
  std::map<std::string, std::string> bad = PartialHeaderAttributes(Header("1", 0, 4));
  bad["wf.record"] = "0 0 4 4 9 3 1 1";
  try {
    ReadRenderProvenance(Write("bad.exr", bad));
    ADD_FAILURE() << "a malformed record accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.exr"), std::string::npos) << e.what();
  }
}

TEST(RenderProvenance, OneRenderTwiceIsRefused) {
  const RenderProvenance a = Render("a", Header("0", 0, 64)), b = Render("b", Header("0", 32, 96)),
                         c = Render("c", Header("0", 64, 128)), d = Render("d", Header("1", 0, 64));
  EXPECT_NE(SameRender(a, b).find("a and b hold the same samples"), std::string::npos);
  EXPECT_EQ(SameRender(a, c), "");  // disjoint passes of one render
  EXPECT_EQ(SameRender(a, d), "");  // another seed
  EXPECT_THROW(CheckNoRenderTwice({a, c, d, b}), Error);
  EXPECT_NO_THROW(CheckNoRenderTwice({a, c, d}));
  // Under sobol, disjoint passes of one render are parts of one sequence.
  const RenderProvenance q1 = Render("q1", Header("5", 0, 4, "sobol")), q2 = Render("q2", Header("5", 4, 8, "sobol")),
                         q3 = Render("q3", Header("6", 4, 8, "sobol"));
  EXPECT_NE(SameRender(q1, q2).find("passes of one sobol render"), std::string::npos);
  EXPECT_EQ(SameRender(q1, q3), "");  // renders of their own seeds
  EXPECT_EQ(SameRender(RenderProvenance{"x", {}}, a), "");  // nothing recorded: assumed independent
}

TEST(RenderProvenance, SharedRandomNumbersNeedTheSameSeedSamplerAndSamples) {
  // Other scenes (their content hashes differ), so these are not one render.
  const RenderProvenance a = Render("a", Header("0", 0, 64, "independent", "s1")),
                         b = Render("b", Header("0", 32, 96, "independent", "s2")),
                         c = Render("c", Header("0", 64, 128, "independent", "s3")),
                         d = Render("d", Header("1", 0, 64, "independent", "s4")),
                         e = Render("e", Header("0", 0, 64, "sobol", "s5"));
  EXPECT_NE(SharedRandomNumbers(a, b).find("share seed 0 (samples [0, 64), samples [32, 96), both path_mis)"),
            std::string::npos)
      << SharedRandomNumbers(a, b);
  EXPECT_EQ(SharedRandomNumbers(a, c), "");  // disjoint samples
  EXPECT_EQ(SharedRandomNumbers(a, d), "");  // another seed
  EXPECT_EQ(SharedRandomNumbers(a, e), "");  // another sampler's numbers
  EXPECT_EQ(SharedRandomNumbers(RenderProvenance{"x", {}}, a), "");
  EXPECT_EQ(DependentWithinGroup({a, b, c, d}).size(), 2u);  // a-b and b-c
  EXPECT_EQ(DependentAcrossGroups({a, c}, {d}).size(), 0u);
  EXPECT_EQ(DependentAcrossGroups({a, c}, {b}).size(), 2u);
}

// The hook for quasi-Monte Carlo samplers: their passes are not independent draws.
TEST(RenderProvenance, OnlyIndependentSamplersGiveIndependentPasses) {
  EXPECT_TRUE(SamplerGivesIndependentPasses(""));
  EXPECT_TRUE(SamplerGivesIndependentPasses("independent"));
  EXPECT_FALSE(SamplerGivesIndependentPasses("sobol"));
  // Two scenes' sobol renders of one seed draw from one scrambled sequence, even disjoint.
  const RenderProvenance q1 = Render("q1", Header("5", 0, 4, "sobol", "s1")),
                         q2 = Render("q2", Header("5", 4, 8, "sobol", "s2"));
  EXPECT_NE(SharedRandomNumbers(q1, q2), "");
}

}  // namespace
}  // namespace wf
