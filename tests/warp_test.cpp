// Sample warps: chi-square goodness of fit, pdf normalisation, hard-case inputs, and the SIMD
// batch (every compiled Highway target) against the one-lane scalar API.

#include <gtest/gtest.h>
#include <hwy/highway.h>
#include <hwy/targets.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "tools/analysis/chi2_test.h"
#include "core/discrete_pdf.h"
#include "core/warp.h"
#include "core/warp_simd.h"

namespace wf {
namespace {

// All chi-square tests of this file share one Sidak-corrected significance level.
constexpr int kChi2TestCount = 14;  // 13 of Chi2Cases() + discrete strips
constexpr float kOneMinusEps = 0x1.fffffep-1f;

/// One warp as the tests see it: planar warps return z = 0.
struct WarpCase {
  std::string name;
  WarpType type;
  float param;
  bool planar;
  std::function<Vec3(Vec2)> sample;
  std::function<float(Vec3)> pdf;
  PlaneBounds bounds;       // planar only
  double cosThetaMin = -1;  // chi-square grid zoom for peaked lobes
};

// Names instead of byte dumps in gtest's and ctest's test names.
void PrintTo(const WarpCase& w, std::ostream* os) { *os << w.name; }

WarpCase Plane(const char* name, WarpType type, Vec2 (*s)(Vec2), float (*p)(Vec2), PlaneBounds b) {
  return {name,
          type,
          0,
          true,
          [s](Vec2 u) {
            const Vec2 q = s(u);
            return Vec3(q.x, q.y, 0);
          },
          [p](Vec3 v) {
            return p(Vec2{v.x, v.y});
          },
          b};
}
WarpCase Sphere(const char* name, WarpType type, Vec3 (*s)(Vec2), float (*p)(Vec3)) {
  return {name, type, 0, false, s, p, {}};
}
WarpCase Beckmann(float alpha, double cosThetaMin = -1) {
  std::string name = "beckmann_" + std::to_string(int(std::lround(alpha * 100)));
  if (cosThetaMin > -1) name += "_zoom";
  return {name,
          WarpType::kBeckmann,
          alpha,
          false,
          [alpha](Vec2 u) { return SquareToBeckmann(u, alpha); },
          [alpha](Vec3 m) { return SquareToBeckmannPdf(m, alpha); },
          {},
          cosThetaMin};
}

std::vector<WarpCase> AllWarps() {
  std::vector<WarpCase> cases = {
      Plane("square", WarpType::kSquare, SquareToUniformSquare, SquareToUniformSquarePdf,
            {0, 0, 1, 1}),
      Plane("tent", WarpType::kTent, SquareToTent, SquareToTentPdf, {-1, -1, 1, 1}),
      Plane("disk", WarpType::kDisk, SquareToUniformDisk, SquareToUniformDiskPdf, {-1, -1, 1, 1}),
      Plane("triangle", WarpType::kTriangle, SquareToUniformTriangle, SquareToUniformTrianglePdf,
            {0, 0, 1, 1}),
      Sphere("sphere", WarpType::kSphere, SquareToUniformSphere, SquareToUniformSpherePdf),
      Sphere("hemisphere", WarpType::kHemisphere, SquareToUniformHemisphere,
             SquareToUniformHemispherePdf),
      Sphere("cosine_hemisphere", WarpType::kCosineHemisphere, SquareToCosineHemisphere,
             SquareToCosineHemispherePdf),
  };
  for (float alpha : {0.05f, 0.1f, 0.3f, 1.0f}) cases.push_back(Beckmann(alpha));
  return cases;
}

// Nori's grid sees a Beckmann lobe of alpha <= 0.1 as one row of cells, which checks little
// more than phi; the zoomed grids also test the shape of the lobe in theta.
std::vector<WarpCase> Chi2Cases() {
  std::vector<WarpCase> cases = AllWarps();
  cases.push_back(Beckmann(0.05f, 0.99));
  cases.push_back(Beckmann(0.1f, 0.95));
  return cases;
}

Chi2Options TestOptions(uint64_t seed) {
  Chi2Options o;
  o.testCount = kChi2TestCount;
  o.seed = seed;
  return o;
}

class WarpChi2 : public testing::TestWithParam<WarpCase> {};

TEST_P(WarpChi2, MatchesItsPdf) {
  const WarpCase& w = GetParam();
  const uint64_t seed = std::hash<std::string>()(w.name) & 0xffff;
  Chi2Result r;
  if (w.planar) {
    r = Chi2TestPlane(
        [&](SequenceRng& rng, Vec2& p) {
          const Vec3 v = w.sample({rng.Next(), rng.Next()});
          p = {v.x, v.y};
          return true;
        },
        [&](const Vec2& p) { return w.pdf(Vec3(p.x, p.y, 0)); }, w.bounds, TestOptions(seed));
  } else {
    r = Chi2TestSphere(
        [&](SequenceRng& rng, Vec3& v) {
          v = w.sample({rng.Next(), rng.Next()});
          return true;
        },
        w.pdf,
        [&] {
          Chi2Options o = TestOptions(seed);
          o.cosThetaMin = w.cosThetaMin;
          return o;
        }());
  }
  std::printf("%s: %s\n", w.name.c_str(), r.summary.c_str());  // p-values in the test log
  EXPECT_TRUE(r.pass) << w.name << ": " << r.summary;
  EXPECT_NEAR(r.pdfMass, 1.0, 1e-4) << w.name;
}

INSTANTIATE_TEST_SUITE_P(AllWarps, WarpChi2, testing::ValuesIn(Chi2Cases()),
                         [](const auto& info) { return info.param.name; });

// The branchless search must pick exactly what std::upper_bound picks, zero-weight entries
// (repeated cdf values) and u on a cdf boundary included.
TEST(DiscretePdfTest, SampleEqualsUpperBound) {
  SequenceRng rng(5);
  // Sizes around the switch from counting to the guide table; the last two skewed as a UV
  // sphere's triangles (a few large entries, runs of tiny ones that share a guide cell).
  const size_t sizes[] = {1, 2, 3, 7, 15, 16, 17, 64, 768, 1001, 768, 4000};
  for (size_t c = 0; c < std::size(sizes); ++c) {
    const size_t n = sizes[c];
    const bool skewed = c + 2 >= std::size(sizes);
    DiscretePdf pdf;
    for (size_t k = 0; k < n; ++k) {
      const float w = rng.Next() < 0.3f ? 0.0f : rng.Next();
      pdf.Append(skewed ? (k % 97 < 90 ? 1e-4f * w : 10.0f * w) : w);
    }
    pdf.Append(1.0f);  // never all zero
    pdf.Normalize();
    const std::vector<float>& cdf = pdf.Cdf();
    auto expected = [&](float u) {
      const size_t i = size_t(std::upper_bound(cdf.begin() + 1, cdf.end(), u) - cdf.begin()) - 1;
      return std::min(i, pdf.Size() - 1);
    };
    for (int t = 0; t < 20000; ++t) {
      const float u = t % 4 == 0 ? cdf[size_t(rng.Next() * float(cdf.size() - 1))] : rng.Next();
      ASSERT_EQ(pdf.Sample(u), expected(u)) << "n " << n << " u " << u;
    }
    for (float u : {0.0f, 0x1.fffffep-1f, 1.0f}) ASSERT_EQ(pdf.Sample(u), expected(u));
  }
}

TEST(WarpChi2, DiscreteStripsWithSampleReuse) {
  DiscretePdf strips;
  for (float w : {1.0f, 3.0f, 0.0f, 2.0f, 4.0f}) strips.Append(w);
  strips.Normalize();
  const Chi2Result r = Chi2TestPlane(
      [&](SequenceRng& rng, Vec2& p) {
        p = SquareToDiscreteStrips(strips, {rng.Next(), rng.Next()});
        return true;
      },
      [&](const Vec2& p) { return SquareToDiscreteStripsPdf(strips, p); }, {0, 0, 1, 1},
      TestOptions(99));
  EXPECT_TRUE(r.pass) << r.summary;
}

// Pdf normalisation by an independent quadrature (midpoint rule; directions in (theta, phi)
// with the sin(theta) Jacobian), not the Simpson code that the chi-square test uses.
double IntegrateOverDomain(const WarpCase& w) {
  double sum = 0;
  if (w.planar) {
    const int n = 1000;
    const double dx = (w.bounds.x1 - w.bounds.x0) / n, dy = (w.bounds.y1 - w.bounds.y0) / n;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        sum += w.pdf(
            Vec3(float(w.bounds.x0 + (i + 0.5) * dx), float(w.bounds.y0 + (j + 0.5) * dy), 0));
    return sum * dx * dy;
  }
  // Beckmann mass beyond tan^2 = 100 alpha^2 is exp(-100): integrate theta up to there only,
  // so that tiny alphas are resolved too.
  double thetaMax = M_PI;
  if (w.type == WarpType::kBeckmann) thetaMax = std::min(M_PI / 2, std::atan(10.0 * w.param));
  const int nTheta = 20000, nPhi = 16;
  const double dTheta = thetaMax / nTheta, dPhi = 2 * M_PI / nPhi;
  for (int i = 0; i < nTheta; ++i) {
    const double theta = (i + 0.5) * dTheta;
    for (int j = 0; j < nPhi; ++j) {
      const double phi = (j + 0.5) * dPhi;
      const Vec3 v(float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)),
                   float(std::cos(theta)));
      sum += w.pdf(v) * std::sin(theta);
    }
  }
  return sum * dTheta * dPhi;
}

TEST(WarpPdf, IntegratesToOne) {
  std::vector<WarpCase> cases = AllWarps();
  for (float alpha : {1e-4f, 1e-3f, 3.0f}) {
    cases.push_back(Beckmann(alpha));
  }
  for (const WarpCase& w : cases) {
    // Planar pdfs jump at the support boundary, so the midpoint rule is only ~1e-3 accurate.
    EXPECT_NEAR(IntegrateOverDomain(w), 1.0, w.planar ? 2e-3 : 2e-4) << w.name << " " << w.param;
  }
}

// The values that break careless warps: both ends of the sample range (and 1.0 and negative
// zero, which callers should not pass but which must not produce NaN either).
const std::vector<float> kHardSamples = {0.0f, -0.0f, 0x1p-24f,     1e-30f, 0.25f,
                                         0.5f, 0.75f, kOneMinusEps, 1.0f};

void ExpectInDomain(const WarpCase& w, Vec3 v, Vec2 u) {
  const std::string at = w.name + " alpha=" + std::to_string(w.param) + " u=(" +
                         std::to_string(u.x) + ", " + std::to_string(u.y) + ")";
  ASSERT_TRUE(IsFinite(v)) << at;
  const float p = w.pdf(v);
  // The tent's density really is 0 on its border, where u = 0 puts a sample; elsewhere a
  // sampled point must have a positive density (estimators divide by it).
  const bool tentBorder = w.type == WarpType::kTent && (std::fabs(v.x) == 1 || std::fabs(v.y) == 1);
  EXPECT_TRUE(std::isfinite(p) && (p > 0 || (tentBorder && p == 0))) << at << " pdf=" << p;
  const float slack = 1e-6f;
  switch (w.type) {
    case WarpType::kSquare: EXPECT_TRUE(v.x >= 0 && v.x < 1 && v.y >= 0 && v.y < 1) << at; break;
    case WarpType::kTent: EXPECT_TRUE(std::fabs(v.x) <= 1 && std::fabs(v.y) <= 1) << at; break;
    case WarpType::kDisk: EXPECT_LE(v.x * v.x + v.y * v.y, 1 + slack) << at; break;
    case WarpType::kTriangle:
      EXPECT_TRUE(v.x >= 0 && v.y >= 0 && v.x + v.y <= 1 + slack) << at;
      break;
    default:
      EXPECT_NEAR(Length(v), 1.0f, 1e-5f) << at;
      if (w.type != WarpType::kSphere) {
        EXPECT_GE(v.z, 0.0f) << at;
      }
  }
}

TEST(WarpHardCases, FiniteInDomainPositivePdf) {
  std::vector<WarpCase> cases = AllWarps();
  for (float alpha : {0.0f, 1e-4f, 1e-3f, 1.0f, 10.0f}) {
    cases.push_back(Beckmann(alpha));
  }
  for (const WarpCase& w : cases)
    for (float a : kHardSamples)
      for (float b : kHardSamples) ExpectInDomain(w, w.sample({a, b}), {a, b});
}

TEST(WarpHardCases, PdfOutsideSupportIsZeroNotNan) {
  const Vec3 grazing[] = {{1, 0, 0},     {0, -1, 0}, {1, 0, 1e-20f},  {1, 0, 1e-10f},
                          {1, 0, 1e-4f}, {0, 0, -1}, {0.6f, 0, -0.8f}};
  for (float alpha : {0.0f, 1e-4f, 0.05f, 1.0f, 100.0f})
    for (Vec3 m : grazing) {
      const float p = SquareToBeckmannPdf(m, alpha);
      EXPECT_TRUE(std::isfinite(p) && p >= 0) << alpha << " " << m.z << " -> " << p;
      if (m.z <= 1e-4f && alpha <= 1.0f) {
        EXPECT_EQ(p, 0.0f) << alpha << " " << m.z;
      }
    }
  // The peak: D(0) cos(0) = 1 / (pi alpha^2), finite even for alpha = 1e-4.
  EXPECT_NEAR(SquareToBeckmannPdf({0, 0, 1}, 1e-4f) * 1e-8 * M_PI, 1.0, 1e-5);
  EXPECT_EQ(SquareToCosineHemispherePdf({0, 0, -1}), 0.0f);
  EXPECT_EQ(SquareToUniformHemispherePdf({0, 0.6f, -0.8f}), 0.0f);
  EXPECT_EQ(SquareToUniformDiskPdf({0.8f, 0.7f}), 0.0f);
  EXPECT_EQ(SquareToTentPdf({1.5f, 0}), 0.0f);
  EXPECT_EQ(SquareToUniformTrianglePdf({0.6f, 0.6f}), 0.0f);
  EXPECT_EQ(SquareToUniformSquarePdf({-0.1f, 0.5f}), 0.0f);
}

// SIMD batch against the scalar one-lane API on every target Highway compiled and this CPU
// runs. Targets with FMA round differently, so bitwise equality is impossible: directions may
// differ by an ulp or two (1e-6), and the Beckmann pdf by 1e-5 relative because exp amplifies
// the relative error of its exponent (|exponent| <= 17 for samples) by that factor (measured:
// 1.2e-7 and 2.4e-6 on AVX3).
TEST(WarpSimd, BatchMatchesScalarOnEveryTarget) {
  std::vector<float> u1, u2;
  SequenceRng rng(7);
  for (float a : kHardSamples)
    for (float b : kHardSamples) u1.push_back(a), u2.push_back(b);
  while (u1.size() < 1003) u1.push_back(rng.Next()), u2.push_back(rng.Next());  // odd: tail
  const size_t n = u1.size();
  std::vector<float> x(n), y(n), z(n), pdf(n);
  std::vector<WarpCase> cases = AllWarps();
  cases.push_back(Beckmann(1e-4f));
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  for (int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    EXPECT_EQ(WarpBatchTarget(), target) << hwy::TargetName(target);
    for (const WarpCase& w : cases) {
      WarpBatch(w.type, u1.data(), u2.data(), x.data(), y.data(), z.data(), pdf.data(), n, w.param);
      const float pdfTol = w.type == WarpType::kBeckmann ? 1e-5f : 1e-6f;
      int failures = 0;
      for (size_t i = 0; i < n && failures < 5; ++i) {
        const Vec3 s = w.sample({u1[i], u2[i]});
        const float p = w.pdf(s);
        const bool ok = std::fabs(x[i] - s.x) <= 1e-6f && std::fabs(y[i] - s.y) <= 1e-6f &&
                        std::fabs(z[i] - s.z) <= 1e-6f &&
                        std::fabs(pdf[i] - p) <= pdfTol * std::max(1.0f, p);
        if (!ok) {
          ++failures;
          ADD_FAILURE() << hwy::TargetName(target) << " " << w.name << " alpha=" << w.param
                        << " u=(" << u1[i] << ", " << u2[i] << "): batch (" << x[i] << ", " << y[i]
                        << ", " << z[i] << ") pdf " << pdf[i] << " vs scalar (" << s.x << ", "
                        << s.y << ", " << s.z << ") pdf " << p;
        }
      }
    }
  }
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace
}  // namespace wf
