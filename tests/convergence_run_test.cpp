// The convergence tool's arithmetic: the reference noise floor from two halves, the error at a
// time between steps, and the step nearest a time.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

#include "core/error.h"
#include "tools/convergence_run.h"

namespace wf {
namespace {

TEST(ConvergenceRun, NoiseFloorIsTheVarianceOfTheMergedReference) {
  // Two halves: truth + independent noise of variance s^2 each; their mean has variance s^2/2.
  const int w = 256, h = 256;
  const float s = 0.1f;
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, s);
  Image a(w, h), b(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float truth = 0.5f + 0.25f * float(x) / float(w);
      a.Set(x, y, Color3(truth + noise(rng), truth + noise(rng), truth + noise(rng)));
      b.Set(x, y, Color3(truth + noise(rng), truth + noise(rng), truth + noise(rng)));
    }
  const ImageMetrics::Values f = ReferenceNoiseFloor(a, b, false);
  EXPECT_NEAR(f.mse, s * s / 2, 0.03 * s * s / 2);  // 196608 values: ~0.3% standard error
  EXPECT_NEAR(f.rmse * f.rmse, f.mse, 1e-12);
  EXPECT_GT(f.relMse, 0);
  EXPECT_TRUE(std::isnan(f.mape));
  // Clamping to [0, 1] cuts the noise of values near 1 (here none reach 0, few reach 1).
  EXPECT_LE(ReferenceNoiseFloor(a, b, true).mse, f.mse);
  EXPECT_THROW(ReferenceNoiseFloor(a, Image(w, h + 1), false), Error);
}

ConvergenceCurve Curve() {
  ConvergenceCurve c{"test", {}};
  for (auto [spp, sec, rel] : {std::tuple{1, 1.0, 1.0}, {4, 4.0, 0.25}, {16, 16.0, 0.0625}}) {
    ConvergenceStep st;
    st.spp = spp;
    st.seconds = sec;
    st.error.relMse = rel;
    st.error.rmse = std::sqrt(rel);
    c.steps.push_back(st);
  }
  return c;
}

TEST(ConvergenceRun, MetricAtTimeInterpolatesInLogLog) {
  const ConvergenceCurve c = Curve();
  EXPECT_NEAR(MetricAtTime(c, "relmse", 2.0), 0.5, 1e-12);  // 1/t exactly between the steps
  EXPECT_NEAR(MetricAtTime(c, "rmse", 8.0), std::sqrt(0.125), 1e-12);
  EXPECT_DOUBLE_EQ(MetricAtTime(c, "relmse", 0.5), 1.0);     // before the first step
  EXPECT_DOUBLE_EQ(MetricAtTime(c, "relmse", 100.0), 0.0625);  // after the last
  EXPECT_THROW(MetricAtTime(c, "psnr", 2.0), Error);
  EXPECT_THROW(MetricAtTime(ConvergenceCurve{}, "relmse", 2.0), Error);
}

TEST(ConvergenceRun, NearestStep) {
  const ConvergenceCurve c = Curve();
  EXPECT_EQ(NearestStep(c, 0.0), 0u);
  EXPECT_EQ(NearestStep(c, 2.4), 0u);
  EXPECT_EQ(NearestStep(c, 2.6), 1u);
  EXPECT_EQ(NearestStep(c, 11.0), 2u);
}

}  // namespace
}  // namespace wf
