// The samplers' generators: Sobol's second dimension against its direction numbers, the
// scrambles' nesting, the (0,m,2)-net property of every aligned block of a pixel's samples,
// uniformity and independence across pixels, pairs and groups, and the SIMD batch against the
// scalar formulas on every compiled target.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include <hwy/targets.h>

#include "core/rng.h"
#include "core/sampler.h"
#include "core/sobol.h"
#include "core/sobol_simd.h"

namespace wf {
namespace {

TEST(Sobol, ReverseBitsKnownAnswers) {
  EXPECT_EQ(ReverseBits32(1u), 0x80000000u);
  EXPECT_EQ(ReverseBits32(0x80000000u), 1u);
  EXPECT_EQ(ReverseBits32(0x0000F00Du), 0xB00F0000u);
  SequenceRng rng(1);
  for (int i = 0; i < 1000; ++i) {
    const uint32_t x = uint32_t(rng.Next() * 4294967296.0);
    EXPECT_EQ(ReverseBits32(ReverseBits32(x)), x);
  }
}

// Dimension two of Sobol's sequence from its direction numbers (primitive polynomial x + 1,
// m_1 = 1: v_k = v_{k-1} ^ (v_{k-1} >> 1)), multiplied out bit by bit.
uint32_t SobolSecondByDirectionNumbers(uint32_t index) {
  uint32_t v = 0x80000000u, x = 0;
  for (int k = 0; k < 32; ++k, v ^= v >> 1)
    if (index >> k & 1u) x ^= v;
  return x;
}

TEST(Sobol, SecondDimensionMatchesDirectionNumbers) {
  SequenceRng rng(2);
  for (uint32_t i = 0; i < 4096; ++i)
    ASSERT_EQ(SobolSecondReversed(i), ReverseBits32(SobolSecondByDirectionNumbers(i))) << i;
  for (int i = 0; i < 10000; ++i) {
    const uint32_t x = uint32_t(rng.Next() * 4294967296.0) ^ (uint32_t(rng.Next() * 65536) << 16);
    ASSERT_EQ(SobolSecondReversed(x), ReverseBits32(SobolSecondByDirectionNumbers(x))) << x;
  }
}

// The permutation is nested: bit b of the result is bit b of the input flipped by the bits
// below it, so flipping input bit b flips output bit b and leaves the bits below alone.
TEST(Sobol, LaineKarrasPermutationIsNested) {
  SequenceRng rng(3);
  for (int i = 0; i < 2000; ++i) {
    const uint32_t x = uint32_t(rng.Next() * 4294967296.0), seed = uint32_t(rng.Next() * 4294967296.0);
    const uint32_t b = uint32_t(rng.Next() * 32);
    const uint32_t below = b == 0 ? 0u : (0xFFFFFFFFu >> (32 - b));
    const uint32_t a = LaineKarrasPermutation(x, seed), c = LaineKarrasPermutation(x ^ (1u << b), seed);
    ASSERT_EQ((a ^ c) & below, 0u);
    ASSERT_EQ((a ^ c) >> b & 1u, 1u);
  }
}

// Every block of 2^m samples aligned at a multiple of 2^m is a (0,m,2)-net for each pair: each
// elementary interval [i 2^-k, (i+1) 2^-k) x [j 2^-(m-k), ...) holds exactly one point.
TEST(Sobol, AlignedBlocksOfAPixelAreNets) {
  const uint32_t key = SobolKey(7);
  for (uint32_t m = 1; m <= 10; ++m)
    for (uint32_t block : {0u, 1u, 5u, 1000u})
      for (uint32_t group : {0u, 3u})
        for (uint32_t pair : {0u, 1u}) {
          const SobolPairSeeds seeds = SobolSeeds(key, 12345, group, pair);
          std::vector<std::pair<uint32_t, uint32_t>> pts;
          for (uint32_t i = 0; i < (1u << m); ++i) {
            uint32_t x, y;
            SobolPairBits(ReverseBits32((block << m) + i), seeds, &x, &y);
            pts.push_back({x, y});
          }
          for (uint32_t k = 0; k <= m; ++k) {
            std::set<uint64_t> cells;
            for (auto [x, y] : pts)
              cells.insert(uint64_t(k ? x >> (32 - k) : 0) << 32 | (m - k ? y >> (32 - (m - k)) : 0));
            ASSERT_EQ(cells.size(), size_t(1) << m) << "m " << m << " block " << block << " k " << k;
          }
        }
}

// Over pixels (fixed sample index) each value is uniform, and the pairs of a group, the
// groups, and two seeds are uncorrelated.
TEST(Sobol, UniformAndUncorrelatedAcrossPixelsPairsAndGroups) {
  constexpr int kBins = 64;
  constexpr uint32_t kN = 1u << 16;
  for (uint32_t sample : {0u, 1u, 37u}) {
    std::vector<double> count(kBins, 0);
    double s[4] = {}, sxy[3] = {};
    for (uint32_t p = 0; p < kN; ++p) {
      const auto u = Sobol4(1, PairLayout::k01_23, p, sample, 2);
      const auto v = Sobol4(1, PairLayout::k01_23, p, sample, 3);
      const auto w = Sobol4(2, PairLayout::k01_23, p, sample, 2);
      for (float x : u) count[size_t(x * kBins)] += 1;
      const double a = u[0] - 0.5, b = u[2] - 0.5, c = v[0] - 0.5, e = w[0] - 0.5;
      sxy[0] += a * b;  // pair 0 against pair 1
      sxy[1] += a * c;  // group 2 against group 3
      sxy[2] += a * e;  // seed 1 against seed 2
      s[0] += a * a;
    }
    const double expected = 4.0 * kN / kBins;
    double chi2 = 0;
    for (double c : count) chi2 += (c - expected) * (c - expected) / expected;
    EXPECT_LT(chi2, 135.0) << "sample " << sample;  // 63 dof, the 1e-6 upper quantile
    for (double x : sxy) EXPECT_LT(std::fabs(x / s[0]), 5.0 / std::sqrt(double(kN))) << "sample " << sample;
  }
}

// The layouts put each pair on its slots: (0,1) (2,3), or (1,2) (0,3).
TEST(Sampler, LayoutsPermuteTheSameValues) {
  const auto a = Sobol4(9, PairLayout::k01_23, 17, 5, 4);
  const auto b = Sobol4(9, PairLayout::k12_03, 17, 5, 4);
  EXPECT_EQ(b[1], a[0]);
  EXPECT_EQ(b[2], a[1]);
  EXPECT_EQ(b[0], a[2]);
  EXPECT_EQ(b[3], a[3]);
}

// Independent is Philox everywhere; sobol is the sequence up to sequenceGroups and Philox after.
TEST(Sampler, IndependentIsPhiloxAndSobolFallsBackPastTheTable) {
  const Sampler ind{SamplerType::kIndependent, 5, 8};
  const Sampler sob{SamplerType::kSobol, 5, 8};
  EXPECT_EQ(Sample4(ind, PairLayout::k01_23, 3, 4, 2), Uniform4(5, 3, 4, 2));
  EXPECT_EQ(Sample4(sob, PairLayout::k01_23, 3, 4, 2), Sobol4(5, PairLayout::k01_23, 3, 4, 2));
  EXPECT_EQ(Sample4(sob, PairLayout::k01_23, 3, 4, 8), Uniform4(5, 3, 4, 8));
  EXPECT_NE(Sample4(sob, PairLayout::k01_23, 3, 4, 2), Uniform4(5, 3, 4, 2));
  SamplerType t;
  EXPECT_TRUE(ParseSamplerName("sobol", &t));
  EXPECT_EQ(t, SamplerType::kSobol);
  EXPECT_TRUE(ParseSamplerName("independent", &t));
  EXPECT_EQ(t, SamplerType::kIndependent);
  EXPECT_FALSE(ParseSamplerName("halton", &t));
}

// The SIMD batch equals the scalar values bit for bit on every compiled target, for both
// layouts, with some outputs not asked for, and for batches that cross the table's end.
TEST(Sampler, BatchEqualsScalarOnEveryTarget) {
  const size_t n = 1000;  // not a multiple of any vector width: the tail path runs too
  std::vector<uint32_t> pixel(n), sample(n), group(n), deep(n);
  SequenceRng rng(4);
  for (size_t j = 0; j < n; ++j) {
    pixel[j] = uint32_t(rng.Next() * 4294967296.0);
    sample[j] = j < 10 ? 0xFFFFFFFFu : uint32_t(rng.Next() * 65536);
    group[j] = uint32_t(j % 7);
    deep[j] = j % 3 == 0 ? 20u : 1u;
  }
  for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    for (PairLayout layout : {PairLayout::k01_23, PairLayout::k12_03})
      for (uint64_t seed : {uint64_t(0), uint64_t(0x123456789ABCDEFull)})
        for (const std::vector<uint32_t>* groups : {&group, &deep})
          for (int skip = -1; skip < 4; ++skip) {
            const Sampler s{SamplerType::kSobol, seed, 16};
            std::vector<float> out[4];
            for (auto& o : out) o.assign(n, -1.0f);
            float* p[4];
            for (int k = 0; k < 4; ++k) p[k] = k == skip ? nullptr : out[k].data();
            SampleBatch(s, layout, pixel.data(), sample.data(), groups->data(), n, p[0], p[1], p[2], p[3]);
            for (size_t j = 0; j < n; ++j) {
              const auto u = Sample4(s, layout, pixel[j], sample[j], (*groups)[j]);
              for (int k = 0; k < 4; ++k)
                ASSERT_EQ(out[k][j], k == skip ? -1.0f : u[size_t(k)])
                    << hwy::TargetName(target) << " entry " << j << " dim " << k;
            }
          }
  }
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace
}  // namespace wf
