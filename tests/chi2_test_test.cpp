// The statistical machinery itself: the chi-square test must reject wrong pdfs and accept right
// ones, its quadrature must be accurate, and the t-test must reproduce known values.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tools/analysis/chi2_test.h"
#include "tools/analysis/t_test.h"
#include "core/warp.h"

namespace wf {
namespace {

// Chi-square tests below that are expected to pass share one Sidak-corrected level.
constexpr int kPassingTests = 3;

Chi2Options Options(uint64_t seed, uint64_t samples = 200'000) {
  Chi2Options o;
  o.sampleCount = samples;
  o.seed = seed;
  o.testCount = kPassingTests;
  return o;
}

bool UniformSphere(SequenceRng& rng, Vec3& v) {
  v = SquareToUniformSphere({rng.Next(), rng.Next()});
  return true;
}
bool CosineHemisphere(SequenceRng& rng, Vec3& v) {
  v = SquareToCosineHemisphere({rng.Next(), rng.Next()});
  return true;
}

TEST(Chi2Sphere, AcceptsTheRightPdf) {
  const Chi2Result r = Chi2TestSphere(UniformSphere, SquareToUniformSpherePdf, Options(1));
  EXPECT_TRUE(r.pass) << r.summary;
  EXPECT_EQ(r.dof, 10 * 20 - 1);
  EXPECT_EQ(r.rows, 10);
  EXPECT_EQ(r.cols, 20);
  EXPECT_NEAR(r.pdfMass, 1.0, 1e-6);
  EXPECT_GT(r.threshold, r.statistic);
}

TEST(Chi2Sphere, RejectsAWrongPdf) {
  // Uniform sphere samples against a cosine pdf: half of them land where the pdf is 0.
  const Chi2Result a = Chi2TestSphere(UniformSphere, SquareToCosineHemispherePdf, Options(2));
  EXPECT_FALSE(a.pass) << a.summary;
  EXPECT_FALSE(a.reason.empty());
  // Same support, wrong shape: decided by the p-value alone.
  const Chi2Result b = Chi2TestSphere(CosineHemisphere, SquareToUniformHemispherePdf, Options(3));
  EXPECT_FALSE(b.pass) << b.summary;
  EXPECT_TRUE(b.reason.empty()) << b.reason;
  EXPECT_LT(b.pValue, 1e-10);
  // A 10% error in roughness is caught with 1e6 samples.
  Chi2Options o = Options(4, 1'000'000);
  const Chi2Result c = Chi2TestSphere(
      [](SequenceRng& rng, Vec3& v) {
        v = SquareToBeckmann({rng.Next(), rng.Next()}, 0.3f);
        return true;
      },
      [](const Vec3& m) { return SquareToBeckmannPdf(m, 0.33f); }, o);
  EXPECT_FALSE(c.pass) << c.summary;
  // For a narrow lobe only the zoomed grid sees the same 10% error.
  o.cosThetaMin = 0.99;
  const Chi2Result d = Chi2TestSphere(
      [](SequenceRng& rng, Vec3& v) {
        v = SquareToBeckmann({rng.Next(), rng.Next()}, 0.05f);
        return true;
      },
      [](const Vec3& m) { return SquareToBeckmannPdf(m, 0.055f); }, o);
  EXPECT_FALSE(d.pass) << d.summary;
  EXPECT_EQ(d.observed.size(), size_t(d.rows * d.cols + 1));
}

TEST(Chi2Sphere, RejectedSamplesAreNotCounted) {
  // Only upper-hemisphere samples are kept: the pdf of the accepted ones integrates to 1/2.
  const Chi2Result r =
      Chi2TestSphere([](SequenceRng& rng, Vec3& v) { return UniformSphere(rng, v) && v.z >= 0; },
                     [](const Vec3& v) { return v.z >= 0 ? kInvFourPi : 0.0f; }, Options(5));
  EXPECT_TRUE(r.pass) << r.summary;
  EXPECT_NEAR(double(r.rejected) / double(r.sampleCount), 0.5, 0.01);
  EXPECT_NEAR(r.pdfMass, 0.5, 1e-6);
}

TEST(Chi2Sphere, InvalidSamplesFail) {
  const Chi2Result r = Chi2TestSphere(
      [](SequenceRng& rng, Vec3& v) {
        UniformSphere(rng, v);
        if (rng.Next() < 0.001f) v.x = std::numeric_limits<float>::quiet_NaN();
        return true;
      },
      SquareToUniformSpherePdf, Options(6, 20'000));
  EXPECT_FALSE(r.pass);
  EXPECT_GT(r.invalid, 0u);
  EXPECT_NE(r.summary.find("NaN"), std::string::npos) << r.summary;
}

TEST(Chi2Plane, AcceptsRightAndRejectsWrong) {
  const auto disk = [](SequenceRng& rng, Vec2& p) {
    p = SquareToUniformDisk({rng.Next(), rng.Next()});
    return true;
  };
  const auto tent = [](SequenceRng& rng, Vec2& p) {
    p = SquareToTent({rng.Next(), rng.Next()});
    return true;
  };
  const PlaneBounds b{-1, -1, 1, 1};
  const Chi2Result ok = Chi2TestPlane(disk, SquareToUniformDiskPdf, b, Options(7));
  EXPECT_TRUE(ok.pass) << ok.summary;
  const Chi2Result wrong = Chi2TestPlane(
      tent, [](const Vec2&) { return 0.25f; }, b, Options(8));
  EXPECT_FALSE(wrong.pass) << wrong.summary;
  // Points outside the stated bounds are a failure, not silently clamped.
  const Chi2Result outside = Chi2TestPlane(tent, SquareToTentPdf, {0, 0, 1, 1}, Options(9, 1000));
  EXPECT_FALSE(outside.pass);
  EXPECT_GT(outside.invalid, 0u);
}

TEST(Chi2Evaluate, PoolingDofAndPValue) {
  // 11 cells: 10 exact ones with 100 expected, plus 4 small ones that pool into one.
  std::vector<double> expected = {100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 1, 1, 2, 2};
  std::vector<double> observed = expected;
  Chi2Result r = Chi2Evaluate(observed, expected, 1, 14, 1006);
  EXPECT_EQ(r.dof, 10);  // 10 + 1 pooled cell - 1
  EXPECT_DOUBLE_EQ(r.statistic, 0.0);
  EXPECT_DOUBLE_EQ(r.pValue, 1.0);
  EXPECT_TRUE(r.pass);
  // chi2(10) has P(X >= 18.307) = 0.05: put all of it into one cell.
  observed[0] = 100 + std::sqrt(18.307038053275146 * 100);
  r = Chi2Evaluate(observed, expected, 1, 14, 1006);
  EXPECT_NEAR(r.pValue, 0.05, 1e-9);
  // Samples where the pdf integrates to 0 fail (more than sampleCount * 1e-5 of them).
  expected.push_back(0);
  observed.push_back(5);
  r = Chi2Evaluate(observed, expected, 1, 15, 1006);
  EXPECT_FALSE(r.pass);
  EXPECT_FALSE(r.reason.empty());
}

TEST(Chi2Evaluate, SidakSignificance) {
  EXPECT_DOUBLE_EQ(SidakSignificance(0.01, 1), 0.01);
  EXPECT_NEAR(SidakSignificance(0.01, 5), 1 - std::pow(0.99, 0.2), 1e-15);
  Chi2Options o;
  o.testCount = 5;
  const Chi2Result r = Chi2Evaluate({10, 10}, {10, 10}, 1, 2, 20, o);
  EXPECT_NEAR(r.significance, 1 - std::pow(0.99, 0.2), 1e-15);
}

TEST(AdaptiveSimpson2D, SmoothPeakedAndDiscontinuous) {
  EXPECT_NEAR(AdaptiveSimpson2D([](double x, double y) { return x * x * y; }, 0, 1, 0, 1), 1.0 / 6,
              1e-12);
  // A Gaussian of width 1e-3 in x, placed off the initial Simpson nodes.
  const double s = 1e-3;
  const double gauss = AdaptiveSimpson2D(
      [&](double x, double) { return std::exp(-0.5 * (x - 0.31) * (x - 0.31) / (s * s)); }, 0, 1, 0,
      2);
  EXPECT_NEAR(gauss, 2 * s * std::sqrt(2 * M_PI), 1e-6 * gauss);
  // Quarter disk: the jump across the arc limits the accuracy to the deepest bisection.
  const double quarter = AdaptiveSimpson2D(
      [](double x, double y) { return x * x + y * y <= 1 ? 1.0 : 0.0; }, 0, 1, 0, 1);
  EXPECT_NEAR(quarter, M_PI / 4, 1e-5);
}

TEST(TTest, KnownValues) {
  const std::vector<double> data = {1, 2, 3, 4, 5};
  TTestResult r = StudentTTest(data, 3.0, 0.01);
  EXPECT_DOUBLE_EQ(r.tStatistic, 0.0);
  EXPECT_DOUBLE_EQ(r.pValue, 1.0);
  EXPECT_TRUE(r.pass);
  // mean 3, variance 2.5: t = 3 / sqrt(0.5); two-sided p for 4 dof (mpmath: 0.0132355995636827).
  r = StudentTTest(data, 0.0, 0.01);
  EXPECT_NEAR(r.tStatistic, 3 / std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(r.pValue, 0.0132355995636827, 1e-10);
  EXPECT_TRUE(r.pass);
  EXPECT_FALSE(StudentTTest(data, 0.0, 0.02).pass);
}

TEST(TTest, ZeroVarianceAndTooFewSamples) {
  const std::vector<double> same(100, 0.5);
  EXPECT_TRUE(StudentTTest(same, 0.5, 0.01).pass);
  EXPECT_FALSE(StudentTTest(same, 0.6, 0.01).pass);
  EXPECT_FALSE(StudentTTest(std::vector<double>{1.0}, 1.0, 0.01).pass);
}

TEST(TTest, WelfordIsStableAndTheTestHasPower) {
  // Large offset, small spread: a naive sum of squares would lose the variance.
  RunningStats stats;
  for (int i = 0; i < 1'000'000; ++i) stats.Add(1e8 + (i % 2 ? 1.0 : -1.0));
  EXPECT_NEAR(stats.Mean(), 1e8, 1e-6);
  EXPECT_NEAR(stats.Variance(), 1.0, 1e-5);
  // Uniform samples: mean 1/2 accepted, 0.505 rejected with 1e5 samples (sigma ~ 9e-4).
  SequenceRng rng(11);
  RunningStats u;
  for (int i = 0; i < 100'000; ++i) u.Add(rng.Next());
  EXPECT_TRUE(StudentTTest(u, 0.5, 0.01).pass) << StudentTTest(u, 0.5, 0.01).summary;
  EXPECT_FALSE(StudentTTest(u, 0.505, 0.01).pass);
}

}  // namespace
}  // namespace wf
