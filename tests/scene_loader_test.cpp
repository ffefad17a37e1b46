// Nori XML loading: every shared scene and test file, the values of one scene, transform ops
// against hand-computed matrices, one case per error class (message names file:line:col and
// the problem), and OBJ reading (fan split, vertex unification, normals, areas).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <unistd.h>

#include "core/error.h"
#include "scene/obj_loader.h"
#include "scene/scene_loader.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFile = "t.xml";

/// "t.xml:line:col" of the first occurrence of `needle` in `text` (columns 1-based).
std::string LocOf(const std::string& text, const std::string& needle, const std::string& file = kFile) {
  const size_t pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << "test bug: '" << needle << "' not in the XML";
  const size_t lineStart = text.rfind('\n', pos == 0 ? 0 : pos - 1);
  const size_t col = (lineStart == std::string::npos || pos == 0) ? pos + 1 : pos - lineStart;
  const size_t line = size_t(std::count(text.begin(), text.begin() + long(pos), '\n')) + 1;
  return file + ":" + std::to_string(line) + ":" + std::to_string(col);
}

/// The message of the wf::Error that `f` throws (a failure if it throws nothing). Every
/// message must be one line.
std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << "multi-line error: " << m;
    return m;
  }
  ADD_FAILURE() << "no wf::Error thrown";
  return "";
}

/// A directory of its own under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("wf_scene_loader_" + std::to_string(getpid()) + "_" + std::to_string(counter_++));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string Write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  std::string Path() const { return path_.string(); }

 private:
  static inline int counter_ = 0;
  fs::path path_;
};

const std::string kQuadVertices = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
const std::string kQuadObj = kQuadVertices + "f 1 2 3 4\n";

/// A valid scene around `body` (which may add meshes, emitters, a sampler).
std::string Scene(const std::string& body, const std::string& camera = "") {
  return "<scene>\n  <integrator type=\"normals\"/>\n  <camera type=\"perspective\">\n" + camera +
         "  </camera>\n" + body + "</scene>\n";
}

SceneDesc ParseScene(const std::string& xml, const std::string& baseDir = ".") {
  SceneFile f = ParseSceneString(xml, kFile, baseDir);
  EXPECT_TRUE(f.scene.has_value());
  return f.scene ? *f.scene : SceneDesc{};
}

std::string ParseError(const std::string& xml, const std::string& baseDir = ".") {
  return ErrorOf([&] { ParseSceneString(xml, kFile, baseDir); });
}

Transform CameraTransform(const std::string& ops) {
  return ParseScene(Scene("", "<transform name=\"toWorld\">" + ops + "</transform>\n")).camera.toWorld;
}

void ExpectMatrix(const Transform& t, const Transform::Matrix& expected) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(t.matrix()[r][c], expected[r][c], 1e-6) << "at " << r << "," << c;
}

void ExpectVec(Vec3 v, Vec3 expected, float eps = 1e-5f) {
  EXPECT_NEAR(v.x, expected.x, eps);
  EXPECT_NEAR(v.y, expected.y, eps);
  EXPECT_NEAR(v.z, expected.z, eps);
}

// ---------------------------------------------------------------- shared Nori files

TEST(SharedScenes, EveryFileParsesOrNamesTheMissingAjaxMesh) {
  WF_REQUIRE_NORI();
  int files = 0, missingAjax = 0;
  for (const auto& entry : fs::recursive_directory_iterator(test::NoriDir() + "/scenes")) {
    if (entry.path().extension() != ".xml") continue;
    ++files;
    const std::string path = entry.path().string();
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("ajax.obj") != std::string::npos) {
      // The scan was never published: the error must say which mesh, where, and why.
      ++missingAjax;
      const std::string m = ErrorOf([&] { LoadSceneFile(path); });
      const std::string where = LocOf(text, "<string name=\"filename\" value=\"ajax.obj\"", path);
      EXPECT_EQ(m.rfind(where + ": cannot read mesh 'ajax.obj' (resolved to ", 0), 0u) << m;
      EXPECT_NE(m.find("ajax.obj): No such file or directory"), std::string::npos) << m;
      continue;
    }
    SCOPED_TRACE(path);
    testing::internal::CaptureStdout();
    const SceneFile f = LoadSceneFile(path);
    EXPECT_EQ(testing::internal::GetCapturedStdout(), "") << "the loader must not print";
    EXPECT_NE(f.scene.has_value(), f.test.has_value());
    if (f.scene) {
      EXPECT_EQ(f.scene->file, path);
      EXPECT_FALSE(f.scene->meshes.empty());
      for (const MeshDesc& m : f.scene->meshes) {
        EXPECT_GT(m.surfaceArea, 0) << m.filename;
        EXPECT_EQ(m.triangleAreas.Size(), m.TriangleCount());
        EXPECT_TRUE(m.normals.empty() || m.normals.size() == m.positions.size());
        EXPECT_TRUE(m.uvs.empty() || m.uvs.size() == m.positions.size());
        EXPECT_GE(m.bsdf, 0);
      }
    }
  }
  EXPECT_EQ(files, 27);
  EXPECT_EQ(missingAjax, 5);
}

TEST(SharedScenes, CornellBoxValues) {
  WF_REQUIRE_NORI();
  const SceneDesc s = LoadScene(test::NoriDir() + "/scenes/pa5/cbox/cbox_mis.xml");
  EXPECT_EQ(s.integrator.type, "path_mis");
  EXPECT_EQ(s.integrator.maxDepth, -1);
  EXPECT_TRUE(s.hasCamera);
  EXPECT_FLOAT_EQ(s.camera.fov, 27.7856f);
  EXPECT_EQ(s.camera.width, 800);
  EXPECT_EQ(s.camera.height, 600);
  EXPECT_EQ(s.camera.filter.type, FilterType::kGaussian);
  EXPECT_FLOAT_EQ(s.camera.filter.radius, 2.0f);
  EXPECT_EQ(s.sampler.sampleCount, 256);
  // scale(-1,1,1) first, then lookat: the camera sits at the lookat origin, image mirrored.
  const Transform expected = Transform::LookAt({0, 0.919769f, 5.41159f}, {0, 0.893051f, 4.41198f}, {0, 1, 0}) *
                             Transform::Scale({-1, 1, 1});
  ExpectMatrix(s.camera.toWorld, expected.matrix());
  ExpectVec(s.camera.toWorld.ApplyPoint({0, 0, 0}), {0, 0.919769f, 5.41159f});

  ASSERT_EQ(s.meshes.size(), 6u);
  const size_t triangles[] = {6, 2, 2, 1088, 1088, 2};
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(s.meshes[i].TriangleCount(), triangles[i]) << i;
  EXPECT_NEAR(s.meshes[0].surfaceArea, 11.34855f, 1e-4f);  // walls, summed by hand from the OBJ
  EXPECT_NEAR(s.meshes[5].surfaceArea, 0.47f * 0.38f, 1e-5f);
  ASSERT_EQ(s.bsdfs.size(), 6u);
  EXPECT_EQ(s.bsdfs[size_t(s.meshes[0].bsdf)].type, BsdfType::kDiffuse);
  EXPECT_FLOAT_EQ(s.bsdfs[size_t(s.meshes[0].bsdf)].colour.g, 0.71f);
  EXPECT_FLOAT_EQ(s.bsdfs[size_t(s.meshes[2].bsdf)].colour.r, 0.63f);
  EXPECT_EQ(s.bsdfs[size_t(s.meshes[3].bsdf)].type, BsdfType::kMirror);
  EXPECT_EQ(s.bsdfs[size_t(s.meshes[4].bsdf)].type, BsdfType::kDielectric);
  EXPECT_FLOAT_EQ(s.bsdfs[size_t(s.meshes[4].bsdf)].intIOR, 1.5046f);
  EXPECT_EQ(s.bsdfs[size_t(s.meshes[5].bsdf)].where.line, s.meshes[5].where.line);  // default diffuse
  ASSERT_EQ(s.emitters.size(), 1u);
  EXPECT_EQ(s.emitters[0].type, EmitterType::kArea);
  EXPECT_EQ(s.emitters[0].radiance, Color3(40, 40, 40));
  EXPECT_EQ(s.emitters[0].mesh, 5);
  EXPECT_EQ(s.meshes[5].emitter, 0);
  EXPECT_EQ(s.meshes[0].emitter, -1);
  EXPECT_EQ(s.emitters[0].where.ToString(), s.file + ":60:3");
  EXPECT_TRUE(s.warnings.empty()) << s.warnings[0];  // usemtl without mtllib is not worth a warning
}

TEST(SharedScenes, TtestMicrofacet) {
  WF_REQUIRE_NORI();
  const SceneFile f = LoadSceneFile(test::NoriDir() + "/scenes/pa5/tests/ttest-microfacet.xml");
  ASSERT_TRUE(f.test);
  const TestDesc& t = *f.test;
  EXPECT_EQ(t.type, "ttest");
  EXPECT_EQ(t.angles, (std::vector<float>{0, 45, 60, 80, 85}));
  ASSERT_EQ(t.references.size(), 5u);
  EXPECT_FLOAT_EQ(t.references[4], 0.519016f);
  ASSERT_EQ(t.bsdfs.size(), 1u);
  EXPECT_EQ(t.bsdfs[0].type, BsdfType::kMicrofacet);
  EXPECT_FLOAT_EQ(t.bsdfs[0].alpha, 0.1f);
  EXPECT_FLOAT_EQ(t.bsdfs[0].intIOR, 1.5f);
  EXPECT_EQ(t.bsdfs[0].colour, Color3(0.1f, 0.2f, 0.15f));
  EXPECT_TRUE(t.scenes.empty());
  EXPECT_EQ(t.sampleCount, -1);
  EXPECT_FLOAT_EQ(t.significanceLevel, 0.01f);
}

TEST(SharedScenes, Chi2testMicrofacet) {
  WF_REQUIRE_NORI();
  const SceneFile f = LoadSceneFile(test::NoriDir() + "/scenes/pa5/tests/chi2test-microfacet.xml");
  ASSERT_TRUE(f.test);
  EXPECT_EQ(f.test->type, "chi2test");
  ASSERT_EQ(f.test->bsdfs.size(), 3u);
  EXPECT_FLOAT_EQ(f.test->bsdfs[2].alpha, 0.6f);
  EXPECT_FLOAT_EQ(f.test->bsdfs[2].extIOR, 1.3f);
  EXPECT_EQ(f.test->cosThetaResolution, 10);
  EXPECT_EQ(f.test->phiResolution, 20);
  EXPECT_EQ(f.test->testCount, 5);
}

TEST(SharedScenes, TestDirectHasFifteenScenes) {
  WF_REQUIRE_NORI();
  const std::string path = test::NoriDir() + "/scenes/pa5/tests/test-direct.xml";
  const SceneFile f = LoadSceneFile(path);
  ASSERT_TRUE(f.test);
  ASSERT_EQ(f.test->scenes.size(), 15u);
  EXPECT_EQ(f.test->references.size(), 15u);
  EXPECT_EQ(f.test->scenes[0].integrator.type, "path_ems");
  EXPECT_EQ(f.test->scenes[14].integrator.type, "path_mis");
  for (const SceneDesc& s : f.test->scenes) {
    EXPECT_EQ(s.file, path);
    EXPECT_EQ(s.meshes.size(), 2u);
    EXPECT_EQ(s.emitters.size(), 1u);
    EXPECT_FLOAT_EQ(s.camera.fov, 1e-6f);
    EXPECT_EQ(s.sampler.sampleCount, 1);  // no <sampler>: Nori's default
  }
  EXPECT_EQ(ErrorOf([&] { LoadScene(path); }).find(path + ":3:1: expected a <scene> file"), 0u);
}

// ---------------------------------------------------------------- transforms

TEST(Transforms, TranslateThenScaleLeftMultiplies) {
  // p' = S * (T * p): the translation is scaled too.
  const Transform t = CameraTransform("<translate value=\"1,2,3\"/><scale value=\"2 2 2\"/>");
  ExpectMatrix(t, {{{2, 0, 0, 2}, {0, 2, 0, 4}, {0, 0, 2, 6}, {0, 0, 0, 1}}});
}

TEST(Transforms, LookAtColumns) {
  // dir = (0,0,-1); left = up x dir = (-1,0,0); up' = dir x left = (0,1,0).
  const Transform t = CameraTransform("<lookat origin=\"1,2,3\" target=\"1,2,2\" up=\"0,1,0\"/>");
  ExpectMatrix(t, {{{-1, 0, 0, 1}, {0, 1, 0, 2}, {0, 0, -1, 3}, {0, 0, 0, 1}}});
}

TEST(Transforms, MatrixIsRowMajor) {
  const Transform t = CameraTransform("<matrix value=\"1 0 0 5, 0 1 0 6, 0 0 1 7, 0 0 0 1\"/>");
  ExpectVec(t.ApplyPoint({0, 0, 0}), {5, 6, 7});
}

TEST(Transforms, RotateNinetyAboutZMapsXToY) {
  const Transform t = CameraTransform("<rotate angle=\"90\" axis=\"0,0,1\"/>");
  ExpectVec(t.ApplyVector({1, 0, 0}), {0, 1, 0});
  // Then a translation applies after the rotation.
  const Transform u = CameraTransform("<rotate angle=\"90\" axis=\"0,0,1\"/><translate value=\"1,0,0\"/>");
  ExpectVec(u.ApplyPoint({1, 0, 0}), {1, 1, 0});
}

TEST(Transforms, SingularAndDegenerateAreErrors) {
  std::string xml = Scene("", "<transform name=\"toWorld\"><scale value=\"1,0,1\"/></transform>\n");
  EXPECT_NE(ParseError(xml).find(LocOf(xml, "<transform") + ": the transform is singular"), std::string::npos);
  xml = Scene("", "<transform name=\"toWorld\"><lookat origin=\"1,1,1\" target=\"1,1,1\" up=\"0,1,0\"/></transform>");
  EXPECT_EQ(ParseError(xml).rfind(LocOf(xml, "<lookat") + ": degenerate lookat", 0), 0u);
  xml = Scene("", "<transform name=\"toWorld\"><float name=\"x\" value=\"1\"/></transform>");
  EXPECT_EQ(ParseError(xml).rfind(LocOf(xml, "<float") + ": <float> cannot appear inside <transform>", 0), 0u);
}

// ---------------------------------------------------------------- errors, one per class

/// Expects the message to start with the location of `needle` in `xml` and contain `words`.
void ExpectErrorAt(const std::string& xml, const std::string& needle, std::initializer_list<const char*> words,
                   const std::string& baseDir = ".") {
  const std::string m = ParseError(xml, baseDir);
  EXPECT_EQ(m.rfind(LocOf(xml, needle) + ": ", 0), 0u) << m;
  for (const char* w : words) EXPECT_NE(m.find(w), std::string::npos) << "'" << w << "' not in: " << m;
}

TEST(Errors, WrongPropertyType) {
  const std::string xml = Scene("", "    <float name=\"width\" value=\"800\"/>\n");
  ExpectErrorAt(xml, "<float name=\"width\"", {"'width'", "wrong type", "expected <integer>", "got <float>"});
}

TEST(Errors, UnknownAttribute) {
  const std::string xml = Scene("", "    <float name=\"fov\" value=\"30\" units=\"deg\"/>\n");
  ExpectErrorAt(xml, "units=", {"unexpected attribute 'units' in <float>"});
}

/// A chi2test around `bsdfs`: BSDFs without a mesh file to load.
std::string Chi2(const std::string& bsdfs) { return "<test type=\"chi2test\">\n" + bsdfs + "</test>\n"; }

TEST(Errors, UnknownPlugin) {
  const std::string xml = Chi2("  <bsdf type=\"plastic\"/>\n");
  ExpectErrorAt(xml, "<bsdf", {"unknown bsdf type 'plastic'", "diffuse", "roughdielectric"});
  const std::string integrator = "<scene>\n  <integrator type=\"bdpt\"/>\n</scene>";
  ExpectErrorAt(integrator, "<integrator", {"unknown integrator type 'bdpt'", "av", "direct"});
  // The ETH edition's av takes a required length.
  const std::string av = "<scene>\n  <integrator type=\"av\"/>\n</scene>";
  ExpectErrorAt(av, "<integrator", {"'length'", "required"});
}

// <sampler type="sobol"> takes sampleCount as independent does; other names are refused with
// the list of known ones.
TEST(Samplers, IndependentAndSobol) {
  const std::string count = "<integer name=\"sampleCount\" value=\"8\"/>";
  const SceneDesc a = ParseScene(Scene("<sampler type=\"independent\">" + count + "</sampler>\n"));
  EXPECT_EQ(a.sampler.type, SamplerType::kIndependent);
  EXPECT_EQ(a.sampler.sampleCount, 8);
  const SceneDesc b = ParseScene(Scene("<sampler type=\"sobol\">" + count + "</sampler>\n"));
  EXPECT_EQ(b.sampler.type, SamplerType::kSobol);
  EXPECT_EQ(b.sampler.sampleCount, 8);
  EXPECT_EQ(ParseScene(Scene("")).sampler.type, SamplerType::kIndependent);
  ExpectErrorAt(Scene("<sampler type=\"halton\"/>\n"), "<sampler", {"unknown sampler type 'halton'", "sobol"});
}

TEST(Errors, UnknownProperty) {
  const std::string xml = Scene("", "    <float name=\"fvo\" value=\"30\"/>\n");
  ExpectErrorAt(xml, "<float name=\"fvo\"", {"unknown property 'fvo' for camera 'perspective'"});
  // maxDepth is a path tracer parameter only.
  const std::string whitted = "<scene>\n<integrator type=\"whitted\">\n<integer name=\"maxDepth\" value=\"3\"/>"
                              "\n</integrator>\n</scene>";
  ExpectErrorAt(whitted, "<integer", {"unknown property 'maxDepth' for integrator 'whitted'"});
}

TEST(Errors, MissingRequired) {
  std::string xml = Scene("", "    <float name=\"fov\"/>\n");
  ExpectErrorAt(xml, "<float", {"missing attribute 'value' in <float>"});
  xml = Scene("  <mesh type=\"obj\">\n    <bsdf/>\n  </mesh>\n");
  ExpectErrorAt(xml, "<bsdf", {"missing attribute 'type' in <bsdf>"});
  xml = Scene("  <mesh type=\"obj\"/>\n");
  ExpectErrorAt(xml, "<mesh", {"mesh 'obj' requires", "'filename'"});
  xml = "<scene>\n  <camera type=\"perspective\"/>\n</scene>\n";
  ExpectErrorAt(xml, "<scene", {"no integrator was specified"});
  xml = "<scene>\n  <integrator type=\"normals\"/>\n</scene>\n";
  ExpectErrorAt(xml, "<scene", {"no camera was specified"});
  xml = "<scene>\n<integrator type=\"simple\"><point name=\"position\" value=\"0,0,0\"/></integrator>\n</scene>";
  ExpectErrorAt(xml, "<integrator", {"requires", "'energy'"});
}

TEST(Errors, UnparseableNumber) {
  const std::string xml = Scene("", "    <float name=\"fov\" value=\"1.5x\"/>\n");
  ExpectErrorAt(xml, "value=\"1.5x\"", {"cannot parse '1.5x' as a number"});
}

TEST(Errors, NonFiniteNumber) {
  std::string xml = Scene("", "    <float name=\"fov\" value=\"nan\"/>\n");
  ExpectErrorAt(xml, "value=\"nan\"", {"'nan' is not a finite number"});
  xml = Scene("", "    <float name=\"fov\" value=\"-inf\"/>\n");
  ExpectErrorAt(xml, "value=\"-inf\"", {"'-inf' is not a finite number"});
  xml = Scene("", "    <float name=\"fov\" value=\"1e999\"/>\n");
  ExpectErrorAt(xml, "value=\"1e999\"", {"not a finite number"});
}

TEST(Errors, IntegerGivenAsFloat) {
  const std::string xml = Scene("", "    <integer name=\"width\" value=\"3.0\"/>\n");
  ExpectErrorAt(xml, "value=\"3.0\"", {"cannot parse '3.0' as an integer"});
}

TEST(Errors, VectorsAndBooleans) {
  std::string xml = Scene("  <emitter type=\"point\">\n    <point name=\"position\" value=\"1, 2\"/>\n  </emitter>\n");
  ExpectErrorAt(xml, "value=\"1, 2\"", {"expected 3 numbers, got 2"});
  xml = Scene("", "    <boolean name=\"x\" value=\"yes\"/>\n");
  ExpectErrorAt(xml, "value=\"yes\"", {"cannot parse 'yes' as a boolean"});
}

TEST(Values, AcceptedNumberForms) {
  // Exponents, a leading '+', commas and/or spaces between components.
  const std::string xml = Scene("  <emitter type=\"point\">\n    <point name=\"position\" value=\"1,2 3\"/>\n"
                                "    <color name=\"power\" value=\" 1e-6 , 0.5 0.25 \"/>\n  </emitter>\n");
  const SceneDesc s = ParseScene(xml);
  ASSERT_EQ(s.emitters.size(), 1u);
  EXPECT_EQ(s.emitters[0].type, EmitterType::kPoint);
  ExpectVec(s.emitters[0].position, {1, 2, 3});
  EXPECT_EQ(s.emitters[0].power, Color3(1e-6f, 0.5f, 0.25f));
  EXPECT_FLOAT_EQ(ParseScene(Scene("", "<float name=\"fov\" value=\"+1e-6\"/>")).camera.fov, 1e-6f);
}

TEST(Errors, OutOfRangeValues) {
  std::string xml = Chi2("  <bsdf type=\"microfacet\">\n    <float name=\"alpha\" value=\"-0.1\"/>\n  </bsdf>\n");
  ExpectErrorAt(xml, "<float name=\"alpha\"", {"'alpha' of bsdf 'microfacet' must be > 0"});
  xml = Chi2("  <bsdf type=\"diffuse\">\n    <color name=\"albedo\" value=\"1.2 0.5 0.5\"/>\n  </bsdf>\n");
  ExpectErrorAt(xml, "<color", {"'albedo'", "[0, 1]"});
  xml = "<scene>\n<integrator type=\"path_mis\"><integer name=\"maxDepth\" value=\"0\"/></integrator>\n</scene>";
  ExpectErrorAt(xml, "<integer", {"'maxDepth'", "must be >= 1"});
}

TEST(Errors, DuplicateProperty) {
  const std::string xml = Scene("", "    <float name=\"fov\" value=\"30\"/>\n    <float name=\"fov\" value=\"40\"/>\n");
  const std::string m = ParseError(xml);
  EXPECT_EQ(m, "t.xml:5:5: property 'fov' is given twice (first at t.xml:4:5)");
}

TEST(Errors, DuplicateObjects) {
  std::string xml = Scene("  <camera type=\"perspective\"/>\n");
  ExpectErrorAt(xml, "<camera type=\"perspective\"/>", {"only one <camera>", "t.xml:3:3"});
  xml = Scene("  <mesh type=\"obj\">\n    <string name=\"filename\" value=\"m.obj\"/>\n"
              "    <bsdf type=\"diffuse\"/>\n    <bsdf type=\"mirror\"/>\n  </mesh>\n");
  ExpectErrorAt(xml, "<bsdf type=\"mirror\"", {"a mesh can have only one <bsdf>"});
}

TEST(Errors, MalformedXml) {
  const std::string xml = "<scene>\n  <camera type=\"perspective\">\n</scene>\n";
  const std::string m = ParseError(xml);
  EXPECT_EQ(m.rfind("t.xml:3:", 0), 0u) << m;
  EXPECT_NE(m.find("malformed XML: "), std::string::npos) << m;
  EXPECT_NE(ParseError("").find("malformed XML"), std::string::npos);
  EXPECT_NE(ParseError("<scene attr=>").find("t.xml:1:"), std::string::npos);
}

TEST(Errors, MisplacedElements) {
  std::string xml = "<float name=\"fov\" value=\"1\"/>";
  ExpectErrorAt(xml, "<float", {"root element must be <scene> or <test>"});
  xml = Scene("", "    <translate value=\"1,2,3\"/>\n");
  ExpectErrorAt(xml, "<translate", {"<translate> must be inside a <transform>"});
  xml = Scene("  <mesh type=\"obj\">\n    <camera type=\"perspective\"/>\n  </mesh>\n");
  ExpectErrorAt(xml, "<camera type=\"perspective\"/>", {"<camera> cannot appear inside <mesh>"});
  xml = Scene("  <sphere radius=\"1\"/>\n");
  ExpectErrorAt(xml, "<sphere", {"unknown tag <sphere>"});
  xml = Scene("  stray words\n");
  ExpectErrorAt(xml, "stray", {"unexpected text 'stray words' in <scene>"});
}

TEST(Errors, EmitterPlacement) {
  std::string xml = Scene("  <emitter type=\"area\">\n    <color name=\"radiance\" value=\"1,1,1\"/>\n  </emitter>\n");
  ExpectErrorAt(xml, "<emitter", {"area emitter must be inside a <mesh>"});
  TempDir dir;
  dir.Write("quad.obj", kQuadObj);
  xml = Scene("  <mesh type=\"obj\">\n    <string name=\"filename\" value=\"quad.obj\"/>\n"
              "    <emitter type=\"point\">\n      <point name=\"position\" value=\"0,0,0\"/>\n"
              "      <color name=\"power\" value=\"1,1,1\"/>\n    </emitter>\n  </mesh>\n");
  ExpectErrorAt(xml, "<emitter", {"point emitter cannot be inside a <mesh>"}, dir.Path());
  // An area light needs area to emit from.
  dir.Write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  xml = Scene("  <mesh type=\"obj\">\n    <string name=\"filename\" value=\"flat.obj\"/>\n"
              "    <emitter type=\"area\">\n      <color name=\"radiance\" value=\"1,1,1\"/>\n"
              "    </emitter>\n  </mesh>\n");
  ExpectErrorAt(xml, "<emitter", {"zero surface area"}, dir.Path());
}

TEST(Errors, MissingMesh) {
  TempDir dir;
  const std::string xml = Scene("  <mesh type=\"obj\">\n    <string name=\"filename\" value=\"meshes/x.obj\"/>\n  </mesh>\n");
  const std::string resolved = (fs::path(dir.Path()) / "meshes/x.obj").lexically_normal().string();
  ExpectErrorAt(xml, "<string",
                {("cannot read mesh 'meshes/x.obj' (resolved to " + resolved + "): No such file or directory").c_str()},
                dir.Path());
}

TEST(Errors, TestFiles) {
  std::string xml = "<test type=\"ttest\">\n  <string name=\"references\" value=\"1 2\"/>\n"
                    "  <string name=\"angles\" value=\"0\"/>\n  <bsdf type=\"diffuse\"/>\n</test>\n";
  ExpectErrorAt(xml, "<string name=\"references\"", {"2 references but 1 cases"});
  xml = "<test type=\"chi2test\">\n  <scene/>\n</test>\n";
  ExpectErrorAt(xml, "<scene", {"chi2test cannot contain <scene>"});
  xml = "<test type=\"ftest\"/>";
  ExpectErrorAt(xml, "<test", {"unknown test type 'ftest'"});
}

TEST(Errors, SceneFileMissing) {
  const std::string m = ErrorOf([] { LoadSceneFile("/nonexistent/dir/scene.xml"); });
  EXPECT_EQ(m, "/nonexistent/dir/scene.xml: cannot read scene file: No such file or directory");
}

// ---------------------------------------------------------------- OBJ meshes

MeshDesc LoadObjText(const std::string& text, const Transform& toWorld = Transform()) {
  TempDir dir;
  const std::string path = dir.Write("m.obj", text);
  MeshDesc mesh;
  std::vector<std::string> warnings;
  LoadObjMesh(path, toWorld, mesh, warnings);
  return mesh;
}

TEST(ObjLoader, QuadIsSplitIntoTwoTriangles) {
  const MeshDesc m = LoadObjText(kQuadObj);
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_TRUE(m.normals.empty());
  EXPECT_TRUE(m.uvs.empty());
  EXPECT_FLOAT_EQ(m.surfaceArea, 1.0f);
  EXPECT_FLOAT_EQ(m.triangleAreas.Pmf(0), 0.5f);
}

TEST(ObjLoader, PolygonFanAndAreaDistribution) {
  // Pentagon 1..5 gives the fan (0,1,2) (0,2,3) (0,3,4); areas 0.5, 0.75, 0.25.
  const MeshDesc m = LoadObjText("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.5 2 0\nv 0 1 0\nf 1 2 3 4 5\n");
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
  EXPECT_FLOAT_EQ(m.surfaceArea, 1.5f);
  EXPECT_NEAR(m.triangleAreas.Pmf(0), 0.5f / 1.5f, 1e-6f);
  EXPECT_NEAR(m.triangleAreas.Pmf(1), 0.75f / 1.5f, 1e-6f);
  EXPECT_NEAR(m.triangleAreas.Pmf(2), 0.25f / 1.5f, 1e-6f);
}

TEST(ObjLoader, NormalsAndUvsPerUnifiedVertex) {
  const MeshDesc m = LoadObjText(kQuadVertices +
                                 "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 2\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n");
  ASSERT_EQ(m.positions.size(), 4u);  // corners 1 and 3 are shared by both faces
  ASSERT_EQ(m.normals.size(), 4u);
  ASSERT_EQ(m.uvs.size(), 4u);
  ExpectVec(m.normals[0], {0, 0, 1});  // normalised
  EXPECT_FLOAT_EQ(m.uvs[2].x, 1);
  EXPECT_FLOAT_EQ(m.uvs[2].y, 1);
  // The same position with two normals is two vertices.
  const MeshDesc split = LoadObjText(kQuadVertices +
                                     "vn 0 0 1\nvn 0 1 0\nf 1//1 2//1 3//1\nf 1//2 3//2 4//2\n");
  EXPECT_EQ(split.positions.size(), 6u);
  EXPECT_EQ(split.normals.size(), 6u);
}

TEST(ObjLoader, PartialNormalsAreDropped) {
  const MeshDesc m = LoadObjText(kQuadVertices + "vn 0 0 1\nf 1//1 2//1 3//1\nf 1 3 4\n");
  EXPECT_TRUE(m.normals.empty());
  EXPECT_EQ(m.positions.size(), 4u);
}

TEST(ObjLoader, ToWorldAppliesToPositionsAndNormals) {
  // Scale x by 2 then translate: areas double, normals take the inverse transpose.
  const Transform toWorld = Transform::Translate({0, 0, 5}) * Transform::Scale({2, 1, 1});
  const MeshDesc m = LoadObjText("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1 1 0\nf 1//1 2//1 3//1\n", toWorld);
  ExpectVec(m.positions[1], {2, 0, 5});
  EXPECT_FLOAT_EQ(m.surfaceArea, 1.0f);
  ExpectVec(m.normals[0], Normalize(Vec3(0.5f, 1, 0)));
  // A mirror (negative scale) flips the normal with the geometry.
  const MeshDesc mirrored = LoadObjText("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n",
                                        Transform::Scale({1, 1, -1}));
  ExpectVec(mirrored.normals[0], {0, 0, -1});
}

TEST(ObjLoader, MeshFileInSceneUsesToWorldAndBaseDir) {
  TempDir dir;
  dir.Write("meshes/quad.obj", kQuadObj);
  const std::string xml = Scene("  <mesh type=\"obj\">\n    <string name=\"filename\" value=\"meshes/quad.obj\"/>\n"
                                "    <transform name=\"toWorld\"><scale value=\"3,2,1\"/></transform>\n"
                                "    <emitter type=\"area\"><color name=\"radiance\" value=\"2,2,2\"/></emitter>\n"
                                "  </mesh>\n");
  const SceneDesc s = ParseScene(xml, dir.Path());
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_FLOAT_EQ(s.meshes[0].surfaceArea, 6.0f);
  EXPECT_EQ(s.meshes[0].filename, (fs::path(dir.Path()) / "meshes/quad.obj").string());
  EXPECT_EQ(s.meshes[0].emitter, 0);
  EXPECT_EQ(s.emitters[0].mesh, 0);
  EXPECT_EQ(s.bsdfs.size(), 1u);  // Nori's default diffuse
  EXPECT_EQ(s.bsdfs[0].type, BsdfType::kDiffuse);
}

TEST(ObjLoader, WarningsAreCollectedNotPrinted) {
  TempDir dir;
  const std::string path = dir.Write("m.obj", kQuadVertices + "f 1 2\nf 1 2 3\n");
  MeshDesc mesh;
  std::vector<std::string> warnings;
  testing::internal::CaptureStdout();
  LoadObjMesh(path, Transform(), mesh, warnings);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(mesh.TriangleCount(), 1u);
  // tinyobjloader drops the two-corner face itself and says so.
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "Degenerated face found");
}

TEST(ObjLoader, ErrorsAreBareReasons) {
  MeshDesc mesh;
  std::vector<std::string> warnings;
  EXPECT_EQ(ErrorOf([&] { LoadObjMesh("/nonexistent/m.obj", Transform(), mesh, warnings); }),
            "No such file or directory");
  EXPECT_NE(ErrorOf([] { LoadObjText("v 0 0 0\nf 1 2 3\n"); }).find("refers to position 2 of 1"), std::string::npos);
  EXPECT_NE(ErrorOf([] { LoadObjText("v 0 0 0\n"); }).find("no faces"), std::string::npos);
}

}  // namespace
}  // namespace wf
