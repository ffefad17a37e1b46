// The counter-based generator: known answers, range, uniformity, and independence of its keys.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include <hwy/targets.h>

#include "core/rng.h"
#include "core/rng_simd.h"

namespace wf {
namespace {

TEST(Philox, MatchesRandom123KnownAnswers) {
  // Known-answer vectors of Philox4x32-10 from the Random123 distribution (kat_vectors).
  auto a = Philox4x32({0, 0, 0, 0}, {0, 0});
  EXPECT_EQ(a[0], 0x6627e8d5u);
  EXPECT_EQ(a[1], 0xe169c58du);
  EXPECT_EQ(a[2], 0xbc57ac4cu);
  EXPECT_EQ(a[3], 0x9b00dbd8u);
  auto b = Philox4x32({0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu}, {0xffffffffu, 0xffffffffu});
  EXPECT_EQ(b[0], 0x408f276du);
  EXPECT_EQ(b[1], 0x41c83b0eu);
  EXPECT_EQ(b[2], 0xa20bc7c6u);
  EXPECT_EQ(b[3], 0x6d5451fdu);
  auto c = Philox4x32({0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u}, {0xa4093822u, 0x299f31d0u});
  EXPECT_EQ(c[0], 0xd16cfe09u);
  EXPECT_EQ(c[1], 0x94fdccebu);
  EXPECT_EQ(c[2], 0x5001e420u);
  EXPECT_EQ(c[3], 0x24126ea1u);
}

TEST(Philox, UnitFloatsStayBelowOne) {
  EXPECT_EQ(BitsToUnitFloat(0), 0.0f);
  EXPECT_LT(BitsToUnitFloat(0xffffffffu), 1.0f);
  EXPECT_EQ(BitsToUnitFloat(0xffffffffu), 1.0f - 0x1p-24f);
}

TEST(Philox, SameKeysSameValuesDifferentKeysDifferentValues) {
  EXPECT_EQ(Uniform4(7, 10, 3, 2), Uniform4(7, 10, 3, 2));
  std::set<float> seen;
  for (uint32_t pixel = 0; pixel < 4; ++pixel)
    for (uint32_t s = 0; s < 4; ++s)
      for (uint32_t g = 0; g < 4; ++g) seen.insert(Uniform4(7, pixel, s, g)[0]);
  EXPECT_EQ(seen.size(), 64u);
  EXPECT_NE(Uniform4(7, 1, 1, 1), Uniform4(8, 1, 1, 1));
  EXPECT_NE(Uniform4(7, 1, 1, 1, RngStream::kPath), Uniform4(7, 1, 1, 1, RngStream::kTest));
}

// Chi-square of 64 equal bins over 2^20 values from consecutive pixels, and the correlation of
// neighbouring dimensions: both far inside what a good generator gives.
TEST(Philox, UniformAndUncorrelatedAcrossPixelsAndDimensions) {
  constexpr int kBins = 64;
  constexpr uint32_t kN = 1u << 18;
  std::vector<double> count(kBins, 0);
  double sxy = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
  for (uint32_t p = 0; p < kN; ++p) {
    const auto u = Uniform4(1, p, 0, 0);
    for (float v : u) count[size_t(v * kBins)] += 1;
    sx += u[0];
    sy += u[1];
    sxy += double(u[0]) * u[1];
    sxx += double(u[0]) * u[0];
    syy += double(u[1]) * u[1];
  }
  const double expected = 4.0 * kN / kBins;
  double chi2 = 0;
  for (double c : count) chi2 += (c - expected) * (c - expected) / expected;
  // 63 degrees of freedom: the 1e-6 upper quantile is about 135.
  EXPECT_LT(chi2, 135.0);
  const double n = kN;
  const double corr = (sxy / n - sx / n * sy / n) /
                      std::sqrt((sxx / n - sx / n * sx / n) * (syy / n - sy / n * sy / n));
  EXPECT_LT(std::fabs(corr), 5.0 / std::sqrt(n));
}

TEST(SequenceRng, ReproducibleAndSeedDependent) {
  SequenceRng a(3), b(3), c(4);
  for (int i = 0; i < 100; ++i) {
    const float x = a.Next();
    EXPECT_EQ(x, b.Next());
    EXPECT_GE(x, 0.0f);
    EXPECT_LT(x, 1.0f);
  }
  EXPECT_NE(SequenceRng(3).Next(), c.Next());
}

// The SIMD generator must give the scalar one's values bit for bit on every compiled target
// (rendering draws through it, statistical tests and the oracle through the scalar one).
TEST(Philox, BatchEqualsScalarOnEveryTarget) {
  const size_t n = 1000;  // not a multiple of any vector width: the tail path runs too
  std::vector<uint32_t> pixel(n), sample(n), group(n);
  SequenceRng rng(3);
  for (size_t j = 0; j < n; ++j) {
    pixel[j] = uint32_t(rng.Next() * 4294967296.0);
    sample[j] = j < 10 ? 0xFFFFFFFFu : uint32_t(rng.Next() * 65536);
    group[j] = uint32_t(j % 7);
  }
  for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    for (uint64_t seed : {uint64_t(0), uint64_t(0x123456789ABCDEFull)}) {
      std::vector<float> out[4];
      for (auto& o : out) o.assign(n, -1.0f);
      Uniform4Batch(seed, pixel.data(), sample.data(), group.data(), n, out[0].data(), out[1].data(), out[2].data(),
                    out[3].data());
      for (size_t j = 0; j < n; ++j) {
        const auto u = Uniform4(seed, pixel[j], sample[j], group[j]);
        for (size_t k = 0; k < 4; ++k)
          ASSERT_EQ(out[k][j], u[k]) << hwy::TargetName(target) << " entry " << j << " dim " << k;
      }
    }
  }
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace
}  // namespace wf
