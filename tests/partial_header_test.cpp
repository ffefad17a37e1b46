// The header of partial renders: identity comparisons name the field and both values, the
// attributes round trip through an EXR, damaged or foreign headers are refused, and the scene
// content hash is the same for a copy elsewhere and different after an edit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/image.h"
#include "core/partial_header.h"
#include "scene/scene_hash.h"
#include "scene/scene_loader.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

namespace fs = std::filesystem;

PartialHeader Example() {
  PartialHeader h;
  h.scene = "/somewhere/cbox.xml";
  h.identity = {"0123456789abcdef", "nori", "independent", "path_mis", "7", "36 28", "error bound"};
  h.x0 = 4, h.y0 = 2, h.x1 = 20, h.y1 = 28;
  h.record = {{4, 2, 20, 28, 0, 8, 100, 4000}};
  return h;
}

TEST(PartialHeader, IdentityDifferenceNamesFieldAndValues) {
  RenderIdentity a = Example().identity, b = a;
  EXPECT_FALSE(CompareIdentities(a, b));
  b.seed = std::to_string(8);  // (a literal here trips a GCC 12 -Wrestrict false positive)
  auto m = CompareIdentities(a, b);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->field, "seed");
  EXPECT_EQ(m->first, "7");
  EXPECT_EQ(m->second, "8");
  b = a;
  b.fullSize = "72 56";
  EXPECT_EQ(CompareIdentities(a, b)->field, "image size");
  b = a;
  b.sampler = "sobol";  // passes of a sobol and an independent render are not one render
  EXPECT_EQ(CompareIdentities(a, b)->field, "sampler");
}

TEST(PartialHeader, RoundTripsThroughAnExr) {
  const std::string path = (fs::temp_directory_path() / "wf_partial_header.exr").string();
  const PartialHeader h = Example();
  const Image image(16, 26, Color3(0.5f));
  const std::vector<float> w(image.PixelCount(), 2.0f);
  WriteExr(path, image, PartialHeaderAttributes(h), &w);
  const PartialHeader back = ReadPartialHeader(path);
  EXPECT_EQ(back.scene, h.scene);
  EXPECT_FALSE(CompareIdentities(back.identity, h.identity));
  EXPECT_EQ(back.x0, 4);
  EXPECT_EQ(back.y1, 28);
  EXPECT_EQ(back.record, h.record);
  fs::remove(path);
}

TEST(PartialHeader, RefusesForeignAndDamagedHeaders) {
  std::map<std::string, std::string> a = PartialHeaderAttributes(Example());
  EXPECT_NO_THROW(ParsePartialHeader(a, "x.exr"));
  auto missing = a;
  missing.erase("wf.sceneHash");
  EXPECT_THROW(ParsePartialHeader(missing, "x.exr"), Error);
  auto before = a;  // from before the dialects: the original's
  before.erase("wf.dialect");
  EXPECT_EQ(ParsePartialHeader(before, "x.exr").identity.dialect, "nori");
  before.erase("wf.sampler");  // and from before the samplers: independent
  EXPECT_EQ(ParsePartialHeader(before, "x.exr").identity.sampler, "independent");
  for (const char* bad : {"0 0 10", "5 0 5 10", "-1 0 4 4"}) {
    auto damaged = a;
    damaged["wf.crop"] = bad;
    EXPECT_THROW(ParsePartialHeader(damaged, "x.exr"), Error) << bad;
  }
  auto damaged = a;
  damaged["wf.record"] = "0 0 10 10 0 8 9";
  try {
    ParsePartialHeader(damaged, "x.exr");
    FAIL() << "a damaged record was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.exr: unreadable wf.record"), std::string::npos) << e.what();
  }
}

TEST(SceneHash, ACopyElsewhereHashesAlikeAnEditDoesNot) {
  const fs::path from = fs::path(test::DataDir()) / "scenes/cbox";
  const fs::path to = fs::temp_directory_path() / "wf_scene_hash_copy";
  fs::remove_all(to);
  fs::copy(from, to, fs::copy_options::recursive);
  const std::string original = SceneContentHash(LoadScene((from / "cbox.xml").string()));
  EXPECT_EQ(original.size(), 16u);
  EXPECT_EQ(SceneContentHash(LoadScene((to / "cbox.xml").string())), original);
  // One more line in one mesh (a comment: the scene is the same, its files are not).
  const fs::path mesh = to / "meshes/floor.obj";
  std::ofstream(mesh, std::ios::app) << "# edited\n";
  EXPECT_NE(SceneContentHash(LoadScene((to / "cbox.xml").string())), original);
  fs::remove_all(to);
}

}  // namespace
}  // namespace wf
