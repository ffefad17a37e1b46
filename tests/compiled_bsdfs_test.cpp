// The reduced-build check (scene/compiled_bsdfs.h) without a reduced build: the set of compiled
// types is injected, so the error a diffuse-only build gives is tested in the full build, and
// the full build itself must accept every type and every shared scene's BSDFs.

#include <gtest/gtest.h>

#include <iterator>
#include <string>

#include "core/error.h"
#include "scene/compiled_bsdfs.h"
#include "scene/scene_loader.h"

namespace wf {
namespace {

constexpr BsdfType kAll[] = {BsdfType::kDiffuse, BsdfType::kMirror, BsdfType::kDielectric, BsdfType::kMicrofacet,
                             BsdfType::kRoughDielectric};

BsdfTypeSet Only(BsdfType t) {
  BsdfTypeSet s{};
  s[size_t(t)] = true;
  return s;
}

/// The message of the wf::Error CheckBsdfCompiled throws, or "" when it accepts.
std::string CheckMessage(BsdfType type, const BsdfTypeSet& compiled) {
  const SourceLocation where{"scene.xml", 12, 5};
  try {
    CheckBsdfCompiled(type, compiled, where);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(CompiledBsdfs, ListIsCMakeSpelling) {
  EXPECT_EQ(BsdfTypeList(Only(BsdfType::kDiffuse)), "diffuse");
  BsdfTypeSet two = Only(BsdfType::kMirror);
  two[size_t(BsdfType::kRoughDielectric)] = true;
  EXPECT_EQ(BsdfTypeList(two), "mirror;roughdielectric");
  EXPECT_EQ(BsdfTypeList(BsdfTypeSet{}), "");
}

TEST(CompiledBsdfs, LeftOutTypeIsOneLineErrorNamingFileLineAndBuild) {
  const BsdfTypeSet diffuseOnly = Only(BsdfType::kDiffuse);
  EXPECT_EQ(CheckMessage(BsdfType::kDielectric, diffuseOnly),
            "scene.xml:12:5: bsdf \"dielectric\" is not compiled into this build (WF_BSDF_TYPES=diffuse)");
  EXPECT_EQ(CheckMessage(BsdfType::kDiffuse, diffuseOnly), "");
  // Every type is rejected by a set without it, and accepted by a set of only itself.
  for (BsdfType t : kAll) {
    BsdfTypeSet others{};
    others.fill(true);
    others[size_t(t)] = false;
    const std::string m = CheckMessage(t, others);
    EXPECT_NE(m.find(std::string("\"") + BsdfTypeName(t) + "\" is not compiled"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(CheckMessage(t, Only(t)), "") << BsdfTypeName(t);
  }
}

TEST(CompiledBsdfs, FullBuildHasEveryTypeAndLoadsThem) {
  // Tests are built only with all five types (CMakeLists.txt); this catches a macro gone wrong.
  for (BsdfType t : kAll) EXPECT_TRUE(CompiledBsdfTypes()[size_t(t)]) << BsdfTypeName(t);
  std::string xml = "<test type=\"chi2test\">\n";
  for (BsdfType t : kAll) xml += std::string("  <bsdf type=\"") + BsdfTypeName(t) + "\"/>\n";
  const SceneFile f = ParseSceneString(xml + "</test>\n", "t.xml", ".");
  ASSERT_TRUE(f.test);
  ASSERT_EQ(f.test->bsdfs.size(), std::size(kAll));
  for (size_t i = 0; i < std::size(kAll); ++i) EXPECT_EQ(f.test->bsdfs[i].type, kAll[i]);
}

}  // namespace
}  // namespace wf
