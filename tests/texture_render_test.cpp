// Textures in renders: the textured-plane t-test with every reference recomputed here from the
// loaded scene (checkerboards in closed form, the bitmap by Gauss-Legendre quadrature of its
// bilinear pieces; derivation in data/tests/make_texture_tests.py), and bitwise determinism of
// a textured scene over thread counts, stream and wavefront sizes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "kernels/camera_rays.h"
#include "kernels/renderer.h"
#include "scene/camera.h"
#include "scene/scene_loader.h"
#include "tests/render_determinism.h"
#include "tests/test_paths.h"
#include "tools/analysis/sample_statistics.h"
#include "tools/analysis/t_test.h"

namespace wf {
namespace {

// A floor at y = 0 seen straight down from C, H above it, with a point light at C: a film point
// maps uniformly to (a, b) = (x - C.x, z - C.z) / H over a rectangle, and L = albedo / pi * I
// cos^3 / H^2 with cos = (1 + a^2 + b^2)^-1/2.
struct PlaneSetup {
  double cx = 0, cz = 0, h = 0, intensity = 0;
  double a0 = 0, a1 = 0, b0 = 0, b1 = 0;  ///< the film's rectangle in (a, b)
  double alphaU = 0, betaU = 0, alphaV = 0, betaV = 0;  ///< u = alphaU x + betaU, v = alphaV z + betaV
  double U(double a) const { return alphaU * (cx + h * a) + betaU; }
  double V(double b) const { return alphaV * (cz + h * b) + betaV; }
  double AOfU(double u) const { return ((u - betaU) / alphaU - cx) / h; }
  double BOfV(double v) const { return ((v - betaV) / alphaV - cz) / h; }
};

PlaneSetup PlaneOf(const SceneDesc& s) {
  PlaneSetup p;
  EXPECT_EQ(s.emitters.size(), 1u);
  EXPECT_EQ(s.meshes.size(), 1u);
  const EmitterDesc& e = s.emitters[0];
  const CameraModel cam = MakeCameraModel(s.camera);
  const Vec3 origin = s.camera.toWorld.ApplyPoint(Vec3());
  EXPECT_NEAR(Length(origin - e.position), 0.0, 1e-6);
  p.cx = e.position.x, p.cz = e.position.z, p.h = e.position.y, p.intensity = e.power.r / (4 * M_PI);
  // The film's corners through the camera model (whatever its orientation).
  p.a0 = p.b0 = 1e30, p.a1 = p.b1 = -1e30;
  for (float fx : {0.0f, float(cam.width)})
    for (float fy : {0.0f, float(cam.height)}) {
      const Vec3 d = GenerateCameraRay(cam, {fx, fy}, {0.5f, 0.5f}).direction;
      const double a = double(d.x) / -d.y, b = double(d.z) / -d.y;
      p.a0 = std::min(p.a0, a), p.a1 = std::max(p.a1, a), p.b0 = std::min(p.b0, b), p.b1 = std::max(p.b1, b);
    }
  // The floor's uv, affine in x and z (checked at every vertex).
  const MeshDesc& m = s.meshes[0];
  p.alphaU = (m.uvs[2].x - m.uvs[0].x) / double(m.positions[2].x - m.positions[0].x);
  p.betaU = m.uvs[0].x - p.alphaU * m.positions[0].x;
  p.alphaV = (m.uvs[2].y - m.uvs[0].y) / double(m.positions[2].z - m.positions[0].z);
  p.betaV = m.uvs[0].y - p.alphaV * m.positions[0].z;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_EQ(m.positions[i].y, 0.0f);
    EXPECT_NEAR(m.uvs[i].x, p.alphaU * m.positions[i].x + p.betaU, 1e-6);
    EXPECT_NEAR(m.uvs[i].y, p.alphaV * m.positions[i].z + p.betaV, 1e-6);
  }
  return p;
}

double Lum(Color3 c) { return 0.212671 * c.r + 0.715160 * c.g + 0.072169 * c.b; }

// Integral of (1 + a^2 + b^2)^-3/2 over a rectangle: the solid angle it subtends at distance 1.
double SolidAngle(double a0, double a1, double b0, double b1) {
  auto f = [](double a, double b) { return std::atan(a * b / std::sqrt(1 + a * a + b * b)); };
  return f(a1, b1) - f(a0, b1) - f(a1, b0) + f(a0, b0);
}

// The pieces of [lo, hi] between the points k * period + first (k integer).
std::vector<double> Breaks(double lo, double hi, double first, double period) {
  std::set<double> points{lo, hi};
  const double p = std::fabs(period);
  for (double k = std::floor((lo - first) / p) - 1; first + k * p <= hi; ++k)
    if (first + k * p > lo) points.insert(first + k * p);
  return {points.begin(), points.end()};
}

double CheckerboardMean(const PlaneSetup& p, const TextureDesc& t) {
  // Cell edges at u = scale (i + delta): constant colour in between.
  const std::vector<double> as = Breaks(p.a0, p.a1, p.AOfU(t.scale.x * t.offset.x), t.scale.x / (p.alphaU * p.h));
  const std::vector<double> bs = Breaks(p.b0, p.b1, p.BOfV(t.scale.y * t.offset.y), t.scale.y / (p.alphaV * p.h));
  double sum = 0;
  for (size_t i = 0; i + 1 < as.size(); ++i)
    for (size_t j = 0; j + 1 < bs.size(); ++j) {
      const double am = 0.5 * (as[i] + as[i + 1]), bm = 0.5 * (bs[j] + bs[j + 1]);
      const long ci = long(std::floor(p.U(am) / t.scale.x - t.offset.x)), cj = long(std::floor(p.V(bm) / t.scale.y - t.offset.y));
      const double lum = (ci + cj) % 2 == 0 ? Lum(t.value1) : Lum(t.value2);
      sum += lum * SolidAngle(as[i], as[i + 1], bs[j], bs[j + 1]);
    }
  return p.intensity / (M_PI * p.h * p.h * (p.a1 - p.a0) * (p.b1 - p.b0)) * sum;
}

// Gauss-Legendre nodes and weights on [-1, 1].
std::vector<std::pair<double, double>> GaussLegendre(int n) {
  std::vector<std::pair<double, double>> nodes;
  for (int k = 1; k <= n; ++k) {
    double x = std::cos(M_PI * (k - 0.25) / (n + 0.5)), dp = 1;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int j = 2; j <= n; ++j) std::tie(p0, p1) = std::pair(p1, ((2 * j - 1) * x * p1 - (j - 1) * p0) / j);
      dp = n * (x * p1 - p0) / (x * x - 1);
      x -= p1 / dp;
    }
    nodes.push_back({x, 2 / ((1 - x * x) * dp * dp)});
  }
  return nodes;
}

double BitmapMean(const PlaneSetup& p, const TextureDesc& t) {
  const int w = t.width, h = t.height;
  auto lumAt = [&](long x, long y) {
    const size_t i = 3 * (size_t((y % h + h) % h) * size_t(w) + size_t((x % w + w) % w));
    return Lum({t.texels[i], t.texels[i + 1], t.texels[i + 2]});
  };
  // The bilinear texture in double: texel centres at s = (x + 0.5) / w, t = 1 - (y + 0.5) / h.
  auto lum = [&](double u, double v) {
    const double s = u / t.scale.x - t.offset.x, tt = v / t.scale.y - t.offset.y;
    const double x = (s - std::floor(s)) * w - 0.5, y = (1 - (tt - std::floor(tt))) * h - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y), fx = x - x0, fy = y - y0;
    const long ix = long(x0), iy = long(y0);
    return (1 - fy) * ((1 - fx) * lumAt(ix, iy) + fx * lumAt(ix + 1, iy)) +
           fy * ((1 - fx) * lumAt(ix, iy + 1) + fx * lumAt(ix + 1, iy + 1));
  };
  // Bilinear between texel centres: pieces at every centre, u = scale (s + offset).
  const std::vector<double> as =
      Breaks(p.a0, p.a1, p.AOfU(t.scale.x * (0.5 / w + t.offset.x)), t.scale.x / (w * p.alphaU * p.h));
  const std::vector<double> bs =
      Breaks(p.b0, p.b1, p.BOfV(t.scale.y * (0.5 / h + t.offset.y)), t.scale.y / (h * p.alphaV * p.h));
  const auto gl = GaussLegendre(24);
  double sum = 0;
  for (size_t i = 0; i + 1 < as.size(); ++i)
    for (size_t j = 0; j + 1 < bs.size(); ++j) {
      const double ha = 0.5 * (as[i + 1] - as[i]), hb = 0.5 * (bs[j + 1] - bs[j]);
      for (auto [xa, wa] : gl)
        for (auto [xb, wb] : gl) {
          const double a = as[i] + ha * (1 + xa), b = bs[j] + hb * (1 + xb);
          sum += wa * wb * ha * hb * lum(p.U(a), p.V(b)) * std::pow(1 + a * a + b * b, -1.5);
        }
    }
  return p.intensity / (M_PI * p.h * p.h * (p.a1 - p.a0) * (p.b1 - p.b0)) * sum;
}

TEST(TexturedPlane, ReferencesRecomputedAndTTestsPass) {
  const SceneFile f = LoadSceneFile(test::DataDir() + "/tests/textured-plane.xml");
  ASSERT_TRUE(f.test.has_value());
  const TestDesc& t = *f.test;
  ASSERT_EQ(t.references.size(), t.scenes.size());
  const double alpha = SidakSignificance(t.significanceLevel, int(t.scenes.size()));
  for (size_t i = 0; i < t.scenes.size(); ++i) {
    const SceneDesc& s = t.scenes[i];
    SCOPED_TRACE("case " + std::to_string(i) + " (" + s.integrator.type + ")");
    ASSERT_EQ(s.textures.size(), 1u);
    const TextureDesc& tex = s.textures[0];
    const PlaneSetup p = PlaneOf(s);
    const double ref = tex.type == TextureType::kBitmap ? BitmapMean(p, tex) : CheckerboardMean(p, tex);
    EXPECT_NEAR(t.references[i], ref, 2e-6 * ref);
    for (SamplerType sampler : {SamplerType::kIndependent, SamplerType::kSobol}) {
      const TTestResult r = StudentTTest(SceneLuminanceEstimates(s, 100000, 1, sampler), ref, alpha);
      EXPECT_TRUE(r.pass) << SamplerName(sampler) << ": " << r.summary;
    }
  }
}

TEST(TexturedRenders, BitwiseIdenticalForAnyThreadCountAndStreamSize) {
  const SceneDesc scene = LoadScene(test::DataDir() + "/scenes/textured/textured.xml");
  test::ExpectSameImageForAnyThreadsAndStreams(scene, 24, 18);
}

}  // namespace
}  // namespace wf
