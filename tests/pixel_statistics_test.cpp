// Per-pixel statistics (tools/analysis/pixel_statistics.h) on hand-made and synthetic images, and the
// heatmap pieces imgdiff draws with (tools/analysis/heatmap.h).
#include "tools/analysis/pixel_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "tools/analysis/heatmap.h"
#include "tools/analysis/image_comparison.h"
#include "tools/analysis/image_wide_test.h"
#include "tools/analysis/zero_variance_cells.h"

namespace wf {
namespace {

Image Filled(int w, int h, float v) { return Image(w, h, Color3(v)); }

// n renders of a w x h image whose every value is normal(mean, sigma), fixed seed.
std::vector<Image> NormalRenders(int n, int w, int h, float mean, float sigma, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(mean, sigma);
  std::vector<Image> renders;
  for (int k = 0; k < n; ++k) {
    Image im(w, h);
    for (size_t i = 0; i < 3 * im.PixelCount(); ++i) im.Data()[i] = normal(rng);
    renders.push_back(im);
  }
  return renders;
}

TEST(PixelStatistics, BlockAverageAveragesTilesAndPartialEdges) {
  Image im(3, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) im.Set(x, y, Color3(float(x + 3 * y)));
  const Image b = BlockAverage(im, 2);
  ASSERT_EQ(b.Width(), 2);
  ASSERT_EQ(b.Height(), 2);
  EXPECT_FLOAT_EQ(b.At(0, 0).r, (0 + 1 + 3 + 4) / 4.0f);
  EXPECT_FLOAT_EQ(b.At(1, 0).g, (2 + 5) / 2.0f);  // the last column holds one pixel column
  EXPECT_FLOAT_EQ(b.At(0, 1).b, (6 + 7) / 2.0f);
  EXPECT_FLOAT_EQ(b.At(1, 1).r, 8.0f);
  EXPECT_TRUE(BlockAverage(im, 1).BitwiseEqual(im));
}

TEST(PixelStatistics, EstimateFromRendersGivesMeanAndVarianceOfTheMean) {
  // Values 1, 2, 6 in one pixel: mean 3, sample variance 7, variance of the mean 7/3.
  const std::vector<Image> renders = {Filled(2, 1, 1), Filled(2, 1, 2), Filled(2, 1, 6)};
  const PixelEstimate e = EstimateFromRenders(renders);
  EXPECT_NEAR(e.mean.At(1, 0).g, 3.0f, 1e-6);
  EXPECT_NEAR(e.variance.At(1, 0).g, 7.0f / 3.0f, 1e-5);
  EXPECT_EQ(e.dof, 2.0);
  EXPECT_FALSE(e.luminance);
  EXPECT_NEAR(RenderVariance(renders).At(0, 0).r, 7.0f, 1e-5);
}

TEST(PixelStatistics, BlocksAreAveragedInEachRenderBeforeTheMoments) {
  // Two renders whose pixels are anti-correlated within the block: per pixel the variance is
  // large, but every block mean is 1, so the block variance must be 0.
  Image a(2, 1), b(2, 1);
  a.Set(0, 0, Color3(0.0f)), a.Set(1, 0, Color3(2.0f));
  b.Set(0, 0, Color3(2.0f)), b.Set(1, 0, Color3(0.0f));
  const PixelEstimate e = EstimateFromRenders({a, b}, 2);
  ASSERT_EQ(e.mean.Width(), 1);
  EXPECT_FLOAT_EQ(e.mean.At(0, 0).r, 1.0f);
  EXPECT_FLOAT_EQ(e.variance.At(0, 0).r, 0.0f);
}

TEST(PixelStatistics, LuminanceUsesRec709Weights) {
  Image im(1, 1, Color3(1.0f, 0.0f, 0.0f));
  const PixelEstimate e = EstimateFromRenders({im, Image(1, 1, Color3(0.0f, 0.0f, 0.0f))}, 1, true);
  EXPECT_TRUE(e.luminance);
  EXPECT_NEAR(e.mean.At(0, 0).b, 0.5 * 0.212671, 1e-6);
}

TEST(PixelStatistics, BadRenderSetsAreRejected) {
  EXPECT_THROW(EstimateFromRenders({Filled(2, 2, 1)}), Error);
  EXPECT_THROW(EstimateFromRenders({Filled(2, 2, 1), Filled(2, 3, 1)}), Error);
  EXPECT_THROW(EstimateFromVariance(Filled(2, 2, 1), Filled(3, 2, 1), INFINITY, false), Error);
  PixelTestOptions o;
  EXPECT_THROW(PerPixelTest(ExactEstimate(Filled(2, 2, 1)), ExactEstimate(Filled(2, 3, 1)), o), Error);
  EXPECT_THROW(PerPixelTest(ExactEstimate(Filled(2, 2, 1), 1, true), ExactEstimate(Filled(2, 2, 1)), o), Error);
}

TEST(PixelStatistics, ZOfAKnownVarianceAndOfAStudentT) {
  // Known variance 1, difference 1: z = 1.
  const PixelEstimate test{Filled(1, 1, 1.0f), Filled(1, 1, 1.0f), INFINITY, false, {}};
  PixelTestResult r = PerPixelTest(test, ExactEstimate(Filled(1, 1, 0.0f)), {});
  EXPECT_NEAR(r.z[0], 1.0, 1e-5);
  EXPECT_EQ(r.zeroVariance, 0);
  // t = 2 with 4 degrees of freedom: two-sided p = 0.116117, the normal quantile of which is 1.5718.
  const PixelEstimate t4{Filled(1, 1, 2.0f), Filled(1, 1, 1.0f), 4.0, false, {}};
  r = PerPixelTest(t4, ExactEstimate(Filled(1, 1, 0.0f)), {});
  EXPECT_NEAR(r.z[0], 1.5718, 2e-3);
  EXPECT_NEAR(r.worstZ, r.z[0], 1e-5);
  // A brighter reference gives a negative signed z.
  r = PerPixelTest(test, ExactEstimate(Filled(1, 1, 3.0f)), {});
  EXPECT_NEAR(r.worstZ, -2.0, 1e-5);
}

TEST(PixelStatistics, WelchDegreesOfFreedomComeFromBothSides) {
  // Equal variances v with dof 4 each: Welch-Satterthwaite gives 8, so t = 2 has p = 0.0805.
  const PixelEstimate a{Filled(1, 1, 2.0f), Filled(1, 1, 0.5f), 4.0, false, {}};
  const PixelEstimate b{Filled(1, 1, 0.0f), Filled(1, 1, 0.5f), 4.0, false, {}};
  const PixelTestResult r = PerPixelTest(a, b, {});
  EXPECT_NEAR(r.z[0], 1.7478, 3e-3);  // normal quantile of p/2 = 0.04025
}

TEST(PixelStatistics, SidakLevelAndPassFraction) {
  const int n = 10 * 10 * 3;
  const PixelEstimate known{Filled(10, 10, 1), Filled(10, 10, 0.01f), INFINITY, false, {}};
  const PixelTestResult r = PerPixelTest(known, ExactEstimate(Filled(10, 10, 1)), {0.01, 0.99});
  EXPECT_EQ(r.cells, n);
  EXPECT_NEAR(r.cellSignificance, 1 - std::pow(0.99, 1.0 / n), 1e-12);
  EXPECT_EQ(r.passed, n);
  EXPECT_TRUE(r.pass);
}

// Exact values on both sides: no cell is t-tested (a z of a rounding difference over a zero
// variance would be infinite); the rounding check passes float-level differences and fails a
// real one with its own message, as a failed cell: many of them fail the image, a lone one
// among many passing cells (a rare path the test's samples missed) does not.
TEST(PixelStatistics, ZeroVarianceCellsAreJudgedByTheRoundingBound) {
  Image other = Filled(4, 4, 1);
  other.Set(2, 3, Color3(1.0f, 1.5f, 1.0f));
  other.Set(0, 0, Color3(float(1 + 2e-6), float(1 - 8e-6), 1.0f));  // float rounding of a constant
  const ImageComparison c = CompareEstimates(ExactEstimate(Filled(4, 4, 1)), ExactEstimate(other), {0.01, 0.99, 1, 1});
  EXPECT_EQ(c.cells.cells, 4 * 4 * 3);
  EXPECT_EQ(c.cells.passed, 4 * 4 * 3 - 1);
  EXPECT_EQ(c.zeroVariance.count, 4 * 4 * 3);
  EXPECT_EQ(c.zeroVariance.failed, 1);
  EXPECT_EQ(c.zeroVariance.worstX, 2);
  EXPECT_EQ(c.zeroVariance.worstY, 3);
  EXPECT_EQ(c.zeroVariance.worstChannel, 1);
  EXPECT_NEAR(c.zeroVariance.worstRelative, 0.5 / 1.5, 1e-6);
  EXPECT_FALSE(c.pass);  // 47 of 48 < 99%
  ASSERT_EQ(c.failed.size(), 1u);
  EXPECT_NE(c.failed[0].find("zero-variance pixel (2, 3) g differs by 0.333 relative"), std::string::npos)
      << c.failed[0];
  EXPECT_FALSE(c.imageWide.available);
  // Drawn at 8x: the differing cell grey (no z), the others white (0).
  const Image heat = ComparisonHeatmap(c, 1, 4, 4);
  EXPECT_NEAR(heat.At(8 + 2 * 8 + 1, 8 + 3 * 8 + 1).g, SrgbToLinear(0.5f), 1e-6);
  EXPECT_FLOAT_EQ(heat.At(8 + 1 * 8 + 1, 8 + 1 * 8 + 1).g, 1.0f);
  // One differing cell of 1200.
  Image big = Filled(20, 20, 1);
  big.Set(7, 7, Color3(1.0f, 1.001f, 1.0f));
  const ImageComparison one = CompareEstimates(ExactEstimate(Filled(20, 20, 1)), ExactEstimate(big), {});
  EXPECT_EQ(one.zeroVariance.failed, 1);
  EXPECT_TRUE(one.pass);
  // 1e-5 relative is the bound; twice that fails.
  EXPECT_TRUE(CompareEstimates(ExactEstimate(Filled(2, 2, 3)), ExactEstimate(Filled(2, 2, float(3 * (1 + 0.9e-5)))),
                               {})
                  .pass);
  EXPECT_FALSE(CompareEstimates(ExactEstimate(Filled(2, 2, 3)), ExactEstimate(Filled(2, 2, float(3 * (1 + 2e-5)))),
                                {})
                   .pass);
  EXPECT_TRUE(CompareEstimates(ExactEstimate(Filled(2, 2, 0)), ExactEstimate(Filled(2, 2, 0)), {}).pass);
}

// A cell whose renders differ by a few ulps has a variance, but far below rounding: it is a
// zero-variance cell, not a z of 37.
TEST(PixelStatistics, NearZeroVarianceIsZeroVariance) {
  std::vector<Image> renders;
  for (int k = 0; k < 8; ++k) renders.push_back(Filled(2, 2, std::nextafter(1.234f, k % 2 ? 2.0f : 0.0f)));
  const PixelEstimate e = EstimateFromRenders(renders);
  EXPECT_GT(e.variance.At(0, 0).r, 0.0f);
  const ImageComparison same = CompareEstimates(e, ExactEstimate(Filled(2, 2, float(1.234 * (1 + 2e-6)))), {});
  EXPECT_TRUE(same.pass);
  EXPECT_EQ(same.zeroVariance.count, 12);
  const ImageComparison brighter = CompareEstimates(e, ExactEstimate(Filled(2, 2, 1.234f * 1.02f)), {});
  EXPECT_FALSE(brighter.pass);
  EXPECT_EQ(brighter.zeroVariance.failed, 12);
  EXPECT_NEAR(brighter.zeroVariance.worstRelative, 0.02 / 1.02, 1e-5);
}

// Normal noise: a correct mean passes and the plain per-cell rejection rate is the nominal 5%;
// a mean off by 6 standard errors fails almost everywhere (at 3 most cells still pass the
// Sidak level, though the mean z shows the shift).
TEST(PixelStatistics, CalibratedOnNormalNoiseAndSeesAShift) {
  const int w = 32, h = 32, n = 16;
  const std::vector<Image> renders = NormalRenders(n, w, h, 1.0f, 0.2f, 7);
  const PixelTestResult r = PerPixelTest(EstimateFromRenders(renders), ExactEstimate(Filled(w, h, 1.0f)), {0.01, 0.99});
  EXPECT_TRUE(r.pass) << r.passed << " of " << r.cells;
  int over = 0;
  for (float z : r.z) over += std::fabs(z) > 1.959964f;
  // z is the largest of three channels: P(max |z| > 1.96) = 1 - 0.95^3 = 14.3%, over 1024 cells
  // with a binomial standard deviation of 1.1%.
  EXPECT_NEAR(over / double(w * h), 0.1426, 0.045);
  const float shift = 6.0f * 0.2f / std::sqrt(float(n));
  const PixelTestResult s =
      PerPixelTest(EstimateFromRenders(renders), ExactEstimate(Filled(w, h, 1.0f - shift)), {0.01, 0.99});
  EXPECT_FALSE(s.pass);
}

TEST(PixelStatistics, TwoGroupsOfTheSameNoisePass) {
  const auto a = NormalRenders(8, 16, 16, 0.5f, 0.1f, 11), b = NormalRenders(8, 16, 16, 0.5f, 0.1f, 12);
  EXPECT_TRUE(PerPixelTest(EstimateFromRenders(a, 4), EstimateFromRenders(b, 4), {0.01, 0.99}).pass);
}

TEST(PixelStatistics, PoolVarianceRaisesCellsToTheirNeighbourhoodMean) {
  PixelEstimate e{Filled(3, 3, 0), Filled(3, 3, 1), 7.0, false, {}};
  e.variance.Set(1, 1, Color3(10.0f));
  const PixelEstimate p = PoolVariance(e, 1);
  EXPECT_FLOAT_EQ(p.variance.At(1, 1).r, 10.0f);            // its own is larger than the mean 2
  EXPECT_FLOAT_EQ(p.variance.At(0, 0).r, (3 + 10) / 4.0f);  // corner: 2x2 window
  EXPECT_FLOAT_EQ(p.variance.At(1, 0).g, (5 + 10) / 6.0f);  // edge: 3x2 window
  EXPECT_EQ(p.dof, 7.0);
  EXPECT_TRUE(PoolVariance(e, 0).variance.BitwiseEqual(e.variance));
}

TEST(PixelStatistics, LuminanceOfAVarianceImageAssumesCorrelatedChannels) {
  const Image mean(1, 1, Color3(1.0f)), variance(1, 1, Color3(4.0f, 1.0f, 9.0f));
  const PixelEstimate e = EstimateFromVariance(mean, variance, INFINITY, true);
  const double sd = 0.212671 * 2 + 0.715160 * 1 + 0.072169 * 3;
  EXPECT_NEAR(e.variance.At(0, 0).r, sd * sd, 1e-5);
  EXPECT_NEAR(e.mean.At(0, 0).r, 1.0, 1e-5);
}

TEST(PixelStatistics, ExpandBlocksCoversTheImage) {
  const std::vector<float> cells = {1, 2, 3, 4};  // 2x2 blocks of 3 over a 5x4 image
  const std::vector<float> px = ExpandBlocks(cells, 3, 5, 4);
  ASSERT_EQ(px.size(), 20u);
  EXPECT_EQ(px[0], 1);
  EXPECT_EQ(px[4], 2);
  EXPECT_EQ(px[3 * 5 + 0], 3);
  EXPECT_EQ(px[3 * 5 + 4], 4);
}

// n renders of a w x h image of mean `mean` whose noise is correlated the way a render's is:
// one normal field per render, blurred by a 3x3 box (neighbouring pixels share "samples", as
// the reconstruction filter makes them), the same field in r, g and b (scaled 1, 0.8, 0.5: the
// channels fully correlated, as for a grey surface). sigma is the field's per-pixel deviation
// before the blur.
std::vector<Image> FilteredRenders(int n, const Image& mean, float sigma, std::mt19937* rng) {
  const int w = mean.Width(), h = mean.Height();
  std::normal_distribution<float> normal(0.0f, sigma);
  std::vector<Image> renders;
  std::vector<float> field(size_t(w) * size_t(h));
  for (int k = 0; k < n; ++k) {
    for (float& f : field) f = normal(*rng);
    Image im(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float sum = 0;
        int count = 0;
        for (int j = std::max(0, y - 1); j <= std::min(h - 1, y + 1); ++j)
          for (int i = std::max(0, x - 1); i <= std::min(w - 1, x + 1); ++i, ++count)
            sum += field[size_t(j) * size_t(w) + size_t(i)];
        const float e = sum / float(count);
        const Color3 m = mean.At(x, y);
        im.Set(x, y, Color3(m.r + e, m.g + 0.8f * e, m.b + 0.5f * e));
      }
    renders.push_back(im);
  }
  return renders;
}

TEST(ImageWideTest, WindowsTileTheGridAtHalfSteps) {
  const std::vector<CellRect> w = ImageWindows(8, 8);
  // 2x2 at steps of 1 (7 x 7), 4x4 at steps of 2 (3 x 3); the whole grid is not a window.
  EXPECT_EQ(w.size(), 49u + 9u);
  const auto has = [&](CellRect r) {
    return std::any_of(w.begin(), w.end(), [&](const CellRect& q) { return !(q < r) && !(r < q); });
  };
  EXPECT_TRUE(has({0, 0, 2, 2}));
  EXPECT_TRUE(has({6, 6, 8, 8}));
  EXPECT_TRUE(has({4, 2, 8, 6}));
  EXPECT_FALSE(has({0, 0, 8, 8}));
  // An odd grid: the last window of a row is flush with the border; a grid narrower than a
  // window gets full-width strips.
  const std::vector<CellRect> odd = ImageWindows(5, 3);
  EXPECT_TRUE(std::any_of(odd.begin(), odd.end(), [](const CellRect& r) { return r.x0 == 1 && r.x1 == 5; }));
  EXPECT_TRUE(std::any_of(odd.begin(), odd.end(), [](const CellRect& r) { return r.y0 == 0 && r.y1 == 3; }));
  EXPECT_EQ(NoiseReach(8), 1);
  EXPECT_EQ(NoiseReach(4), 1);
  EXPECT_EQ(NoiseReach(3), 2);
  EXPECT_EQ(NoiseReach(1), 4);
}

// Calibration on images with a render's correlations: over 300 correct groups, the whole-image
// z has mean 0 and standard deviation 1, and each check fails about as often as its level
// (alpha = 0.01 over three checks). Without the covariances of r, g and b (fully correlated
// here) and of neighbouring blocks (the blur), the whole-image z would spread ~2x wider.
TEST(ImageWideTest, CalibratedOnCorrelatedNoise) {
  std::mt19937 rng(2024);
  const Image truth = Filled(32, 32, 1.0f);
  const ComparisonOptions options{0.01, 0.99, 1, 4};
  const int trials = 300;
  int failed = 0, whole = 0, windows = 0;
  double sum = 0, squares = 0;
  for (int t = 0; t < trials; ++t) {
    const ImageComparison c =
        CompareEstimates(EstimateFromRenders(FilteredRenders(16, truth, 0.3f, &rng), 4), ExactEstimate(truth, 4), options);
    ASSERT_TRUE(c.imageWide.available);
    failed += !c.pass;
    whole += !c.imageWide.wholePass;
    windows += !c.imageWide.windowsPass;
    sum += c.imageWide.whole.z;
    squares += c.imageWide.whole.z * c.imageWide.whole.z;
  }
  const double mean = sum / trials, sd = std::sqrt(squares / trials - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.15);  // 2.6 standard errors
  EXPECT_NEAR(sd, 1.0, 0.12);
  // Expected 3 failures in 300 at alpha 0.01; 9 or more has probability 0.4%.
  EXPECT_LE(failed, 8) << "whole image " << whole << ", windows " << windows;
}

// Power on known shifts. With FilteredRenders' noise (sigma 0.3, 16 renders) a 4x4 block's mean
// has a standard error of 0.0146 in r (0.3 * 28 / 144 / 4: the box spreads each value over a
// 6x6 footprint with weights 1 2 3 3 2 1 per axis), and neighbouring blocks correlate by 4/28.
// A patch of 4x4 blocks (a quarter of the image) brighter by 2.1 standard errors per block and
// channel is far below any block's threshold (|z| > 4.3), but its 4x4 window sums to z ~ 6.9
// (48 terms, r, g, b fully correlated, neighbours 0.14; less the pooling's margin); a uniform brightening of 0.82
// standard errors per block sums to z ~ 5.1 over the whole image (limit 2.93). Each must be
// caught in at least 95% of 100 groups, and the per-cell test alone must miss nearly all.
TEST(ImageWideTest, CatchesThinChangesThatNoCellCatches) {
  std::mt19937 rng(77);
  const ComparisonOptions options{0.01, 0.99, 1, 4};
  const Image truth = Filled(32, 32, 1.0f);
  Image patch = truth, uniform = truth;
  const float se = 0.3f * 28 / 144 / 4;  // standard error of a block's r
  for (int y = 8; y < 24; ++y)
    for (int x = 16; x < 32; ++x) patch.Set(x, y, Color3(1.0f) + 2.1f * se * Color3(1.0f, 0.8f, 0.5f));
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) uniform.Set(x, y, Color3(1.0f) + 0.82f * se * Color3(1.0f, 0.8f, 0.5f));
  struct Tally {
    int caught = 0, byCells = 0;
  } p, u;
  for (int t = 0; t < 100; ++t) {
    for (auto [mean, tally] : {std::pair{&patch, &p}, std::pair{&uniform, &u}}) {
      const ImageComparison c = CompareEstimates(EstimateFromRenders(FilteredRenders(16, *mean, 0.3f, &rng), 4),
                                                 ExactEstimate(truth, 4), options);
      tally->caught += !c.pass;
      tally->byCells += !c.cells.pass;
    }
  }
  EXPECT_GE(p.caught, 95) << "patch caught by the per-cell test " << p.byCells;
  EXPECT_GE(u.caught, 95) << "uniform caught by the per-cell test " << u.byCells;
  EXPECT_LE(p.byCells, 5);
  EXPECT_EQ(u.byCells, 0);
}

// A noisy reference: its variance, from its sample count, is added to the test's.
TEST(ImageWideTest, ReferenceNoiseScalesTheTestVariance) {
  std::mt19937 rng(5);
  const PixelEstimate e = EstimateFromRenders(FilteredRenders(4, Filled(8, 8, 1), 0.3f, &rng), 4);
  const PixelEstimate n = WithReferenceNoise(e, 64, 256);
  EXPECT_NEAR(n.variance.At(1, 1).g, 1.25f * e.variance.At(1, 1).g, 1e-6);
  EXPECT_NEAR(n.noise[2].At(1, 0).b, std::sqrt(1.25f) * e.noise[2].At(1, 0).b, 1e-6);
  float sum = 0;
  for (const Image& im : e.noise) sum += im.At(1, 1).r * im.At(1, 1).r;
  EXPECT_NEAR(sum, e.variance.At(1, 1).r, 1e-6);  // the noise images' squares are the variance
  EXPECT_THROW(WithReferenceNoise(e, 64, 0), Error);
}

TEST(ImageWideTest, NeedsCovariances) {
  const PixelEstimate variance = EstimateFromVariance(Filled(4, 4, 1), Filled(4, 4, 0.1f), INFINITY, false);
  const ImageComparison c = CompareEstimates(variance, ExactEstimate(Filled(4, 4, 1)), {});
  EXPECT_FALSE(c.imageWide.available);
  EXPECT_EQ(c.statisticalChecks, 1);
  EXPECT_DOUBLE_EQ(c.checkAlpha, 0.01);  // the per-cell test gets the whole alpha
  EXPECT_TRUE(c.pass);
}

// matplotlib's end and middle colours (sRGB bytes; the polynomial fits are off by up to 4 at the
// ends), and lightness rising monotonically along the map.
TEST(Heatmap, ColormapsMatchMatplotlibAndRiseInLightness) {
  const auto bytes = [](Color3 c) {
    return std::array<int, 3>{int(std::lround(LinearToSrgb(c.r) * 255)), int(std::lround(LinearToSrgb(c.g) * 255)),
                              int(std::lround(LinearToSrgb(c.b) * 255))};
  };
  const auto near = [&](Color3 c, std::array<int, 3> want) {
    const auto got = bytes(c);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[size_t(i)], want[size_t(i)], 4) << "channel " << i;
  };
  near(ColormapColor(Colormap::kViridis, 0.0), {0x44, 0x01, 0x54});
  near(ColormapColor(Colormap::kViridis, 0.5), {0x21, 0x91, 0x8c});
  near(ColormapColor(Colormap::kViridis, 1.0), {0xfd, 0xe7, 0x25});
  near(ColormapColor(Colormap::kInferno, 0.0), {0x00, 0x00, 0x04});
  near(ColormapColor(Colormap::kInferno, 1.0), {0xfc, 0xff, 0xa4});
  for (Colormap map : {Colormap::kViridis, Colormap::kInferno}) {
    double last = -1;
    for (int i = 0; i <= 100; ++i) {
      const double y = Luminance(ColormapColor(map, i / 100.0));
      EXPECT_GT(y, last) << "at " << i / 100.0;
      last = y;
    }
  }
  EXPECT_THROW(ParseColormap("jet"), Error);
}

// Signed values: blue below 0, white at 0, red above; lightness falls away from 0 on both sides.
TEST(Heatmap, DivergingMapIsWhiteAtZeroBlueBelowRedAbove) {
  const Colormap d = ParseColormap("diverging");
  const Color3 mid = ColormapColor(d, 0.5), low = ColormapColor(d, 0.1), high = ColormapColor(d, 0.9);
  EXPECT_FLOAT_EQ(mid.r, 1.0f);
  EXPECT_FLOAT_EQ(mid.g, 1.0f);
  EXPECT_FLOAT_EQ(mid.b, 1.0f);
  EXPECT_GT(low.b, 2 * low.r);
  EXPECT_GT(high.r, 2 * high.b);
  for (int i = 1; i <= 50; ++i) {
    EXPECT_LT(Luminance(ColormapColor(d, 0.5 + i / 100.0)), Luminance(ColormapColor(d, 0.5 + (i - 1) / 100.0)));
    EXPECT_LT(Luminance(ColormapColor(d, 0.5 - i / 100.0)), Luminance(ColormapColor(d, 0.5 - (i - 1) / 100.0)));
  }
  const HeatmapScale s = MakeSymmetricScale(8, 4);
  EXPECT_DOUBLE_EQ(s.Position(0), 0.5);
  EXPECT_DOUBLE_EQ(s.Position(-8), 0.0);
  EXPECT_EQ(s.ticks, (std::vector<double>{-8, -4, 0, 4, 8}));
}

TEST(Heatmap, ScalesQuantilesAndLayout) {
  EXPECT_EQ(RoundUpToNice(0.0123), 0.02);
  EXPECT_EQ(RoundUpToNice(0.2), 0.2);
  EXPECT_EQ(RoundUpToNice(3.1), 5.0);
  EXPECT_EQ(RoundUpToNice(0), 1.0);
  const HeatmapScale lin = MakeScale(2.0, false);
  EXPECT_DOUBLE_EQ(lin.Position(0.5), 0.25);
  EXPECT_DOUBLE_EQ(lin.Position(7), 1.0);
  EXPECT_EQ(lin.ticks.size(), 5u);
  const HeatmapScale log = MakeScale(1.0, true, 3);
  EXPECT_NEAR(log.Position(0.01), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(log.Position(0), 0.0);
  EXPECT_TRUE(std::isnan(log.Position(NAN)));
  std::vector<float> v(100);
  for (int i = 0; i < 100; ++i) v[size_t(i)] = float(i + 1);
  v.push_back(NAN);
  EXPECT_EQ(Quantile(v, 0.99), 99.0);
  EXPECT_EQ(Quantile(v, 1.0), 100.0);
  const std::vector<float> values = {0, 1, NAN, INFINITY};
  const Image im = RenderHeatmap(values, 2, 2, MakeScale(1.0, false), Colormap::kViridis, 4);
  EXPECT_GT(im.Width(), 2 * 4 + 16);  // the image, a colour bar and its labels
  EXPECT_GE(im.Height(), 2 * 4);
  EXPECT_NEAR(im.At(8 + 1, 8 + 4 + 1).g, SrgbToLinear(0.5f), 1e-6);                    // NaN (cell 0, 1) is mid-grey
  EXPECT_EQ(im.At(8 + 4 + 1, 8 + 4 + 1).g, ColormapColor(Colormap::kViridis, 1.0).g);  // +inf: the top
  EXPECT_EQ(HeatmapMagnification(64), 4);
  EXPECT_EQ(HeatmapMagnification(1000), 1);
}

TEST(Heatmap, PixelErrorsAreMapesTerm) {
  const Image t(1, 1, Color3(1.1f, 1.0f, 0.0f)), r(1, 1, Color3(1.0f, 1.0f, 0.0f));
  EXPECT_NEAR(PixelErrors(t, r, true)[0], (0.1 / 1.01) / 3.0, 1e-6);
  EXPECT_NEAR(PixelErrors(t, r, false)[0], 0.1 / 3.0, 1e-6);
}

}  // namespace
}  // namespace wf
