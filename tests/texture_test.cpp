// Textures: the lookups (checkerboard parity at cell edges and below zero, bilinear weights,
// wrap-around, sRGB decoding of PNG texels, EXR texels as stored), surface uv, the
// texture-lookup stage's SIMD lanes against the one-lane lookup on every compiled target,
// loading errors, and the plans that include the stage.
#include <gtest/gtest.h>
#include <hwy/targets.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/image.h"
#include "core/rng.h"
#include "core/texture.h"
#include "kernels/plan.h"
#include "kernels/texture_lookup.h"
#include "kernels/texture_table.h"
#include "scene/scene_features.h"
#include "scene/scene_loader.h"
#include "scene/sphere_mesh.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

namespace fs = std::filesystem;

TextureDesc Checkerboard(Vec2 scale, Vec2 delta, Color3 a, Color3 b) {
  TextureDesc t;
  t.type = TextureType::kCheckerboard;
  t.scale = scale;
  t.offset = delta;
  t.value1 = a;
  t.value2 = b;
  return t;
}

// A w x h bitmap whose texel (x, y) is (x + 10 y, x, y) / 64 (distinct, exact in float).
TextureDesc Bitmap(int w, int h, Vec2 scale = {1, 1}, Vec2 offset = {0, 0}) {
  TextureDesc t;
  t.type = TextureType::kBitmap;
  t.width = w;
  t.height = h;
  t.scale = scale;
  t.offset = offset;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) t.texels.insert(t.texels.end(), {float(x + 10 * y) / 64, float(x) / 64, float(y) / 64});
  return t;
}

// A scene of one triangle mesh per texture (plus an untextured one), for MakeTextureTable.
SceneDesc SceneOf(const std::vector<TextureDesc>& textures) {
  SceneDesc s;
  s.textures = textures;
  for (size_t k = 0; k <= textures.size(); ++k) {
    BsdfDesc b;
    b.colour = Color3(0.25f, 0.5f, 0.125f * float(k));
    b.texture = k < textures.size() ? int(k) : -1;
    s.bsdfs.push_back(b);
    MeshDesc m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    m.uvs = {{0.1f, 0.2f}, {0.9f, 0.3f}, {0.2f, 0.8f}, {-3.5f, 7.25f}};
    m.indices = {0, 1, 2, 1, 3, 2};
    m.bsdf = int(k);
    s.meshes.push_back(m);
  }
  return s;
}

Color3 Texel(const TextureDesc& t, int x, int y) {
  const size_t i = 3 * (size_t(y) * size_t(t.width) + size_t(x));
  return {t.texels[i], t.texels[i + 1], t.texels[i + 2]};
}

void ExpectColour(Color3 got, Color3 want, float tol, const std::string& what) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], tol) << what << " channel " << c;
}

// The ETH edition's rule, in its own float arithmetic: value1 where (i + j) % 2 == 0.
Color3 EthCheckerboard(const TextureDesc& t, float u, float v) {
  const int i = int(std::floor(u / t.scale.x - t.offset.x)), j = int(std::floor(v / t.scale.y - t.offset.y));
  return (i + j) % 2 == 0 ? t.value1 : t.value2;
}

TEST(TextureLookup, CheckerboardParityAtCellEdgesAndBelowZero) {
  const Color3 a(0.1f, 0.2f, 0.3f), b(0.9f, 0.8f, 0.7f);
  for (const TextureDesc& tex : {Checkerboard({0.25f, 0.5f}, {0.5f, 0}, a, b),
                                 Checkerboard({0.1f, 0.2f}, {0.5f, 0.5f}, a, b), Checkerboard({1, 1}, {0, 0}, a, b)}) {
    const TextureTable t = MakeTextureTable(SceneOf({tex}));
    // Cell edges exactly, a float either side of them, and negative cells (odd negative sums
    // are odd: C++'s % gives -1 there).
    for (int i = -9; i <= 9; ++i)
      for (int j = -9; j <= 9; ++j) {
        const float u0 = tex.scale.x * (float(i) + tex.offset.x), v0 = tex.scale.y * (float(j) + tex.offset.y);
        for (float u : {u0, std::nextafter(u0, -1e9f), std::nextafter(u0, 1e9f)})
          for (float v : {v0, std::nextafter(v0, -1e9f), std::nextafter(v0, 1e9f)}) {
            const Color3 got = LookupTexture(t, 0, u, v), want = EthCheckerboard(tex, u, v);
            ASSERT_TRUE(got.r == want.r && got.g == want.g && got.b == want.b) << "u " << u << " v " << v;
          }
      }
  }
  // Binary cell sizes: the edge itself belongs to the cell above it.
  const TextureTable t = MakeTextureTable(SceneOf({Checkerboard({0.25f, 0.5f}, {0, 0}, a, b)}));
  EXPECT_EQ(LookupTexture(t, 0, 0.25f, 0.0f).r, b.r);                           // i = 1, j = 0
  EXPECT_EQ(LookupTexture(t, 0, std::nextafter(0.25f, 0.0f), 0.0f).r, a.r);     // i = 0
  EXPECT_EQ(LookupTexture(t, 0, -0.25f, -0.5f).r, a.r);                         // i = -1, j = -1
  EXPECT_EQ(LookupTexture(t, 0, -0.0001f, 0.0f).r, b.r);                        // i = -1, j = 0
  // Beyond 2^24 cells every float is an even number of cells; NaN lands in cell (0, 0).
  EXPECT_EQ(LookupTexture(t, 0, 1e30f, 0.0f).r, a.r);
  EXPECT_EQ(LookupTexture(t, 0, std::numeric_limits<float>::quiet_NaN(), 0.0f).r, a.r);
}

TEST(TextureLookup, BilinearWeightsAndWrapAround) {
  const TextureDesc tex = Bitmap(4, 3);
  const TextureTable t = MakeTextureTable(SceneOf({tex}));
  const int w = 4, h = 3;
  // Texel centres give the texel: s = (x + 0.5) / w, t = 1 - (y + 0.5) / h (row 0 on top).
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float u = (float(x) + 0.5f) / w, v = 1 - (float(y) + 0.5f) / h;
      ExpectColour(LookupTexture(t, 0, u, v), Texel(tex, x, y), 1e-6f, "centre");
    }
  // Anywhere: the bilinear blend of the four texels around, in double, indices wrapped.
  SequenceRng rng(11);
  for (int k = 0; k < 2000; ++k) {
    const float u = 6 * rng.Next() - 3, v = 6 * rng.Next() - 3;
    const double s = double(u) - std::floor(double(u)), tt = double(v) - std::floor(double(v));
    const double x = s * w - 0.5, y = (1 - tt) * h - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y), fx = x - x0, fy = y - y0;
    auto at = [&](double xi, double yi) {
      return Texel(tex, int((int(xi) % w + w) % w), int((int(yi) % h + h) % h));
    };
    const Color3 c00 = at(x0, y0), c10 = at(x0 + 1, y0), c01 = at(x0, y0 + 1), c11 = at(x0 + 1, y0 + 1);
    for (int c = 0; c < 3; ++c) {
      const double value = (1 - fy) * ((1 - fx) * c00[c] + fx * c10[c]) + fy * ((1 - fx) * c01[c] + fx * c11[c]);
      EXPECT_NEAR(LookupTexture(t, 0, u, v)[c], value, 2e-6) << "u " << u << " v " << v;
    }
  }
  // The left edge (s = 0) is halfway between the last column and the first.
  const Color3 edge = LookupTexture(t, 0, 0.0f, 1 - 0.5f / h);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(edge[c], 0.5f * (Texel(tex, 3, 0)[c] + Texel(tex, 0, 0)[c]), 1e-6f);
  // Whole periods of (s, t) change nothing beyond rounding; uvScale and uvOffset move them.
  ExpectColour(LookupTexture(t, 0, 0.3f + 5, 0.6f - 7), LookupTexture(t, 0, 0.3f, 0.6f), 1e-5f, "period");
  const TextureTable scaled = MakeTextureTable(SceneOf({Bitmap(4, 3, {0.5f, 0.25f}, {0.125f, 0.5f})}));
  ExpectColour(LookupTexture(scaled, 0, 0.5f * (0.3f + 0.125f), 0.25f * (0.6f + 0.5f)), LookupTexture(t, 0, 0.3f, 0.6f),
               1e-5f, "uvScale, uvOffset");
}

TEST(TextureLookup, SurfaceUvInterpolatesVertexUvOrTakesTheSpheresUv) {
  SceneDesc s = SceneOf({Checkerboard({1, 1}, {0, 0}, Color3(0), Color3(1))});
  MeshDesc sphere;
  MakeSphereMesh({0, 0, 0}, 1, sphere);
  sphere.bsdf = 0;
  s.meshes.push_back(sphere);
  const TextureTable t = MakeTextureTable(s);
  // Triangle 1 of mesh 0 has vertices 1, 3, 2: uv (0.9, 0.3), (-3.5, 7.25), (0.2, 0.8).
  const Vec2 uv = SurfaceUv(t, 0, 1, 0.25f, 0.5f);
  EXPECT_NEAR(uv.x, 0.25 * 0.9 + 0.25 * -3.5 + 0.5 * 0.2, 1e-6);
  EXPECT_NEAR(uv.y, 0.25 * 0.3 + 0.25 * 7.25 + 0.5 * 0.8, 1e-6);
  const Vec2 hit = SurfaceUv(t, 2, 0, 0.625f, 0.375f);  // the sphere: the hit's own u, v
  EXPECT_EQ(hit.x, 0.625f);
  EXPECT_EQ(hit.y, 0.375f);
  // The untextured mesh reads its BSDF's constant colour.
  const Color3 c = SurfaceColour(t, 1, 0, 0.2f, 0.2f);
  EXPECT_EQ(c.r, 0.25f);
  EXPECT_EQ(c.b, 0.125f);
}

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("wf_texture_test_" + name + "_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string BitmapScene(const std::string& file, const std::string& extra = "") {
  return "<scene><integrator type=\"direct\"/><camera type=\"perspective\"/>"
         "<mesh type=\"sphere\"><bsdf type=\"diffuse\"><texture type=\"bitmap\" name=\"albedo\">"
         "<string name=\"filename\" value=\"" + file + "\"/>" + extra + "</texture></bsdf></mesh></scene>";
}

TEST(TextureFiles, PngTexelsAreSrgbDecodedAndExrTexelsLinear) {
  const fs::path dir = TempDir("files");
  // Every byte value once: a 16 x 16 grey PNG (WritePng encodes linear values to sRGB bytes).
  Image image(16, 16);
  for (int i = 0; i < 256; ++i) {
    const float linear = SrgbToLinear(float(i) / 255);
    image.Set(i % 16, i / 16, Color3(linear, linear, linear));
  }
  WritePng((dir / "grey.png").string(), image);
  const SceneDesc png = ParseSceneString(BitmapScene("grey.png"), "s.xml", dir.string()).scene.value();
  ASSERT_EQ(png.textures.size(), 1u);
  const TextureDesc& t = png.textures[0];
  ASSERT_EQ(t.width, 16);
  for (int i = 0; i < 256; ++i) {
    const double e = i / 255.0, want = e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
    EXPECT_NEAR(t.texels[3 * size_t(i)], want, 1e-6) << "byte " << i;
  }
  // EXR: linear, as stored; a texel outside [0, 1] is refused (a reflectance).
  Image exr(2, 1);
  exr.Set(0, 0, Color3(0.3f, 0.7f, 1e-3f));
  exr.Set(1, 0, Color3(1.0f, 0.0f, 0.5f));
  WriteExr((dir / "linear.exr").string(), exr);
  const SceneDesc e = ParseSceneString(BitmapScene("linear.exr"), "s.xml", dir.string()).scene.value();
  EXPECT_EQ(e.textures[0].texels, std::vector<float>({0.3f, 0.7f, 1e-3f, 1.0f, 0.0f, 0.5f}));
  exr.Set(1, 0, Color3(2.0f, 0.0f, 0.5f));
  WriteExr((dir / "bright.exr").string(), exr);
  try {
    ParseSceneString(BitmapScene("bright.exr"), "s.xml", dir.string());
    ADD_FAILURE() << "a texel of 2 was accepted";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("texel (1, 0) has 2 outside [0, 1]"), std::string::npos) << err.what();
  }
  fs::remove_all(dir);
}

std::string ErrorOf(const std::string& xml, const std::string& dir = ".") {
  try {
    ParseSceneString(xml, "s.xml", dir);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(TextureLoading, ErrorsNameTheFileTheLineAndTheProblem) {
  const std::string head = "<scene><integrator type=\"direct\"/><camera type=\"perspective\"/>";
  const std::string checker = "<texture type=\"checkerboard_color\" name=\"albedo\"/>";
  // A mesh without uv under a texture: the OBJ file is named.
  const std::string noUv = ErrorOf(head + "<mesh type=\"obj\"><string name=\"filename\" value=\"meshes/floor_big.obj\"/>"
                                          "<bsdf type=\"diffuse\">" + checker + "</bsdf></mesh></scene>",
                                   test::DataDir() + "/tests");
  EXPECT_NE(noUv.find("s.xml:1:"), std::string::npos) << noUv;
  EXPECT_NE(noUv.find("has none (no 'vt' in"), std::string::npos) << noUv;
  EXPECT_NE(noUv.find("floor_big.obj"), std::string::npos) << noUv;
  auto sphere = [&](const std::string& bsdf) { return head + "<mesh type=\"sphere\">" + bsdf + "</mesh></scene>"; };
  EXPECT_NE(ErrorOf(sphere("<bsdf type=\"mirror\">" + checker + "</bsdf>")).find("bsdf 'mirror' has no colour to texture"),
            std::string::npos);
  EXPECT_NE(ErrorOf(sphere("<bsdf type=\"microfacet\">" + checker + "</bsdf>")).find("can texture 'kd', not 'albedo'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(sphere("<bsdf type=\"diffuse\"><color name=\"albedo\" value=\"0.5, 0.5, 0.5\"/>" + checker + "</bsdf>"))
                .find("given both as a value"),
            std::string::npos);
  EXPECT_NE(ErrorOf(sphere("<bsdf type=\"diffuse\"><texture type=\"marble\" name=\"albedo\"/></bsdf>"))
                .find("unknown texture type 'marble' (known: checkerboard_color, checkerboard_float, bitmap)"),
            std::string::npos);
  EXPECT_NE(ErrorOf(sphere("<bsdf type=\"diffuse\"><texture type=\"checkerboard_color\" name=\"albedo\">"
                           "<color name=\"value1\" value=\"1.5, 0, 0\"/></texture></bsdf>"))
                .find("property 'value1' of texture 'checkerboard_color' must have components in [0, 1]"),
            std::string::npos);
  EXPECT_NE(ErrorOf(sphere("<bsdf type=\"diffuse\"><texture type=\"checkerboard_color\" name=\"albedo\">"
                           "<vector name=\"scale\" value=\"0, 1\"/></texture></bsdf>"))
                .find("must be finite and non-zero"),
            std::string::npos);
  EXPECT_NE(ErrorOf(sphere("<bsdf type=\"diffuse\"><texture type=\"checkerboard_color\" name=\"albedo\">"
                           "<float name=\"wobble\" value=\"1\"/></texture></bsdf>"))
                .find("unknown property 'wobble'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(sphere("<bsdf type=\"diffuse\"><texture type=\"checkerboard_color\"/></bsdf>"))
                .find("missing attribute 'name' in <texture>"),
            std::string::npos);
  EXPECT_NE(ErrorOf(sphere("<bsdf type=\"diffuse\">" + checker + checker + "</bsdf>")).find("only one <texture>"),
            std::string::npos);
  const std::string missing = ErrorOf(head + "<mesh type=\"sphere\"><bsdf type=\"diffuse\"><texture type=\"bitmap\" "
                                             "name=\"albedo\"><string name=\"filename\" value=\"nothere.png\"/>"
                                             "</texture></bsdf></mesh></scene>");
  EXPECT_NE(missing.find("cannot read texture 'nothere.png'"), std::string::npos) << missing;
  // 2D points are texture parameters only; a 3D one still needs 3 numbers.
  EXPECT_NE(ErrorOf(head + "<mesh type=\"sphere\"><point name=\"center\" value=\"1, 2\"/></mesh></scene>")
                .find("property 'center' of mesh 'sphere': expected 3 numbers, got 2 in '1, 2'"),
            std::string::npos);
}

TEST(TexturePlans, TextureLookupOnlyInTexturedScenesThatReadColours) {
  const SceneDesc textured = LoadScene(test::DataDir() + "/scenes/textured/textured.xml");
  const SceneFeatures f = ComputeSceneFeatures(textured);
  const Plan p = MakePlan(textured.integrator, f);
  EXPECT_TRUE(p.mode.textures);
  const std::string d = DescribePlan(p);
  EXPECT_NE(d.find("resolve-hits\n    texture-lookup\n"), std::string::npos) << d;
  IntegratorDesc direct;
  direct.type = "direct";
  EXPECT_NE(DescribePlan(MakePlan(direct, f)).find("resolve-hits\n    texture-lookup\n    sample-point-light"),
            std::string::npos);
  IntegratorDesc ao;
  ao.type = "ao";
  const std::string a = DescribePlan(MakePlan(ao, f));
  EXPECT_NE(a.find("skipped: texture-lookup: the 'ao' integrator reads no BSDF colour"), std::string::npos) << a;
  for (const char* scene : {"cbox/cbox.xml", "cbox/cbox-analytic-spheres.xml", "veach/veach.xml"}) {
    const SceneDesc s = LoadScene(test::DataDir() + "/scenes/" + scene);
    const Plan q = MakePlan(s.integrator, ComputeSceneFeatures(s));
    EXPECT_FALSE(q.mode.textures) << scene;
    EXPECT_EQ(DescribePlan(q).find("texture"), std::string::npos) << scene;
  }
}

// The stage's lanes against SurfaceColour (one lane) on every compiled target, bit for bit:
// all four uv sources and texture kinds, random and hard uv (cell edges, NaN, huge), misses.
TEST(TextureLanes, LookupEqualsOneLaneBitForBitOnEveryTarget) {
  SceneDesc s = SceneOf({Checkerboard({0.1f, 0.2f}, {0.5f, -0.25f}, Color3(0.1f, 0.2f, 0.3f), Color3(0.7f, 0.6f, 0.5f)),
                         Bitmap(5, 3, {0.3f, 0.7f}, {0.2f, 0.1f}), Bitmap(1, 1)});
  s.meshes[1].uvs.clear();  // a textured mesh without uv: loading refuses it; the table reads zeros
  MeshDesc sphere;
  MakeSphereMesh({0, 0, 0}, 1, sphere);
  sphere.bsdf = 1;
  s.meshes.push_back(sphere);
  const TextureTable t = MakeTextureTable(s);
  const uint32_t meshes = uint32_t(s.meshes.size());
  const size_t n = 997;
  RayQueue q;
  q.Reserve(n);
  SequenceRng rng(3);
  const float hard[] = {0.0f, 1.0f, -1.0f, 0.05f, 0.3f, 1e30f, -1e30f, std::numeric_limits<float>::quiet_NaN(),
                        std::numeric_limits<float>::infinity()};
  for (size_t i = 0; i < n; ++i) {
    q.geomId[i] = i % 17 == 5 ? RayTracer::kInvalidId : uint32_t(i % meshes);
    q.primId[i] = uint32_t(i / 3 % 2);
    q.u[i] = i % 7 == 0 ? hard[i / 7 % 9] : 4 * rng.Next() - 2;
    q.v[i] = i % 11 == 0 ? hard[i / 11 % 9] : 4 * rng.Next() - 2;
  }
  q.size = n;
  for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    LookupTextures(t, &q);
    for (size_t i = 0; i < n; ++i) {
      if (q.geomId[i] == RayTracer::kInvalidId) continue;
      const Color3 one = SurfaceColour(t, q.geomId[i], q.primId[i], q.u[i], q.v[i]);
      const float lanes[] = {q.colourR[i], q.colourG[i], q.colourB[i]}, want[] = {one.r, one.g, one.b};
      ASSERT_EQ(std::memcmp(lanes, want, sizeof(want)), 0)
          << hwy::TargetName(target) << " entry " << i << " mesh " << q.geomId[i] << " uv " << q.u[i] << ", " << q.v[i];
    }
  }
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace
}  // namespace wf
