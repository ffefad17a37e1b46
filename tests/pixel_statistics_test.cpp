// Per-pixel statistics (core/pixel_statistics.h) on hand-made and synthetic images, and the
// heatmap pieces imgdiff draws with (core/heatmap.h).
#include "core/pixel_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "core/heatmap.h"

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
  const PixelEstimate test{Filled(1, 1, 1.0f), Filled(1, 1, 1.0f), INFINITY, false};
  PixelTestResult r = PerPixelTest(test, ExactEstimate(Filled(1, 1, 0.0f)), {});
  EXPECT_NEAR(r.absZ[0], 1.0, 1e-5);
  EXPECT_NEAR(r.meanZ, 1.0, 1e-5);
  // t = 2 with 4 degrees of freedom: two-sided p = 0.116117, the normal quantile of which is 1.5718.
  const PixelEstimate t4{Filled(1, 1, 2.0f), Filled(1, 1, 1.0f), 4.0, false};
  r = PerPixelTest(t4, ExactEstimate(Filled(1, 1, 0.0f)), {});
  EXPECT_NEAR(r.absZ[0], 1.5718, 2e-3);
  EXPECT_NEAR(r.worstZ, r.absZ[0], 1e-5);
  // A brighter reference gives a negative signed z.
  r = PerPixelTest(test, ExactEstimate(Filled(1, 1, 3.0f)), {});
  EXPECT_NEAR(r.worstZ, -2.0, 1e-5);
}

TEST(PixelStatistics, WelchDegreesOfFreedomComeFromBothSides) {
  // Equal variances v with dof 4 each: Welch-Satterthwaite gives 8, so t = 2 has p = 0.0805.
  const PixelEstimate a{Filled(1, 1, 2.0f), Filled(1, 1, 0.5f), 4.0, false};
  const PixelEstimate b{Filled(1, 1, 0.0f), Filled(1, 1, 0.5f), 4.0, false};
  const PixelTestResult r = PerPixelTest(a, b, {});
  EXPECT_NEAR(r.absZ[0], 1.7478, 3e-3);  // normal quantile of p/2 = 0.04025
}

TEST(PixelStatistics, SidakLevelAndPassFraction) {
  const int n = 10 * 10 * 3;
  const PixelTestResult r =
      PerPixelTest(ExactEstimate(Filled(10, 10, 1)), ExactEstimate(Filled(10, 10, 1)), {0.01, 0.99});
  EXPECT_EQ(r.cells, n);
  EXPECT_NEAR(r.cellSignificance, 1 - std::pow(0.99, 1.0 / n), 1e-12);
  EXPECT_EQ(r.passed, n);
  EXPECT_TRUE(r.pass);
}

TEST(PixelStatistics, ZeroVarianceComparesExactly) {
  Image other = Filled(4, 4, 1);
  other.Set(2, 3, Color3(1.0f, 1.5f, 1.0f));
  const PixelTestResult r = PerPixelTest(ExactEstimate(Filled(4, 4, 1)), ExactEstimate(other), {0.01, 0.99});
  EXPECT_EQ(r.passed, 4 * 4 * 3 - 1);
  EXPECT_FALSE(r.pass);  // 47/48 < 99%
  EXPECT_EQ(r.worstX, 2);
  EXPECT_EQ(r.worstY, 3);
}

TEST(PixelStatistics, NonFiniteValuesFail) {
  std::vector<Image> renders = NormalRenders(4, 8, 8, 1.0f, 0.1f, 3);
  renders[2].Set(5, 1, Color3(NAN, 1.0f, 1.0f));
  const PixelTestResult r = PerPixelTest(EstimateFromRenders(renders), ExactEstimate(Filled(8, 8, 1)), {0.01, 0.99});
  EXPECT_TRUE(std::isinf(r.absZ[1 * 8 + 5]));
  EXPECT_LT(r.passed, r.cells);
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
  for (float z : r.absZ) over += z > 1.959964f;
  // absZ is the largest of three channels: P(max |z| > 1.96) = 1 - 0.95^3 = 14.3%, over 1024 cells
  // with a binomial standard deviation of 1.1%.
  EXPECT_NEAR(over / double(w * h), 0.1426, 0.045);
  EXPECT_NEAR(r.meanZ, 0.0, 0.1);
  const float shift = 6.0f * 0.2f / std::sqrt(float(n));
  const PixelTestResult s =
      PerPixelTest(EstimateFromRenders(renders), ExactEstimate(Filled(w, h, 1.0f - shift)), {0.01, 0.99});
  EXPECT_FALSE(s.pass);
  EXPECT_GT(s.meanZ, 4.0);
}

TEST(PixelStatistics, TwoGroupsOfTheSameNoisePass) {
  const auto a = NormalRenders(8, 16, 16, 0.5f, 0.1f, 11), b = NormalRenders(8, 16, 16, 0.5f, 0.1f, 12);
  EXPECT_TRUE(PerPixelTest(EstimateFromRenders(a, 4), EstimateFromRenders(b, 4), {0.01, 0.99}).pass);
}

TEST(PixelStatistics, PoolVarianceRaisesCellsToTheirNeighbourhoodMean) {
  PixelEstimate e{Filled(3, 3, 0), Filled(3, 3, 1), 7.0, false};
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
