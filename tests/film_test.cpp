// Reconstruction filters and the film: Nori's splat rule, normalisation, crop windows,
// rejection of invalid samples, and bitwise determinism of parallel splatting.

#include <gtest/gtest.h>
#include <hwy/targets.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "core/error.h"
#include "core/film.h"
#include "core/filter.h"

namespace wf {
namespace {

FilterDesc MakeFilter(FilterType type, float radius) {
  FilterDesc f;
  f.type = type;
  f.radius = radius;
  return f;
}

// Midpoint rule over the support.
double Integrate(const FilterDesc& f) {
  const int steps = 200000;
  const double r = FilterRadius(f), h = 2 * r / steps;
  double sum = 0;
  for (int i = 0; i < steps; ++i) sum += EvalFilter(f, static_cast<float>(-r + (i + 0.5) * h));
  return sum * h;
}

TEST(FilterTest, KnownValues) {
  const FilterDesc gauss = MakeFilter(FilterType::kGaussian, 2.0f);  // stddev 0.5
  EXPECT_NEAR(EvalFilter(gauss, 0.0f), 1.0 - std::exp(-8.0), 1e-7);
  EXPECT_NEAR(EvalFilter(gauss, 0.5f), std::exp(-0.5) - std::exp(-8.0), 1e-7);
  EXPECT_EQ(EvalFilter(gauss, 2.0f), 0.0f);
  EXPECT_EQ(EvalFilter(gauss, 2.5f), 0.0f);

  const FilterDesc mitchell = MakeFilter(FilterType::kMitchell, 2.0f);  // B = C = 1/3
  EXPECT_NEAR(EvalFilter(mitchell, 0.0f), 16.0 / 18.0, 1e-6);
  EXPECT_NEAR(EvalFilter(mitchell, 1.0f), 1.0 / 18.0, 1e-6);     // both cubic pieces give B / 6
  EXPECT_NEAR(EvalFilter(mitchell, 1.5f), -0.0347222, 1e-6);      // the negative lobe
  EXPECT_NEAR(EvalFilter(mitchell, 2.0f), 0.0, 1e-6);
  EXPECT_NEAR(EvalFilter(MakeFilter(FilterType::kMitchell, 4.0f), 2.0f), 1.0 / 18.0, 1e-6);  // x scaled by 2/r

  const FilterDesc tent = MakeFilter(FilterType::kTent, 1.0f);
  EXPECT_EQ(EvalFilter(tent, 0.0f), 1.0f);
  EXPECT_EQ(EvalFilter(tent, 0.25f), 0.75f);
  EXPECT_EQ(EvalFilter(tent, -0.5f), 0.5f);
  EXPECT_EQ(EvalFilter(tent, 1.0f), 0.0f);

  const FilterDesc box = MakeFilter(FilterType::kBox, 0.5f);
  EXPECT_EQ(EvalFilter(box, 0.0f), 1.0f);
  EXPECT_EQ(EvalFilter(box, -0.3f), 1.0f);
  EXPECT_EQ(EvalFilter(box, 0.5f), 1.0f);  // closed support
  EXPECT_EQ(EvalFilter(box, 0.5001f), 0.0f);
  EXPECT_EQ(EvalFilter(box, NAN), 0.0f);

  for (const FilterDesc& f : {gauss, mitchell, tent, box}) {
    EXPECT_EQ(FilterRadius(f), f.radius);
    for (float x = 0; x < 3; x += 0.125f) EXPECT_EQ(EvalFilter(f, x), EvalFilter(f, -x)) << x;
  }
}

TEST(FilterTest, IntegralsArePositiveAndAsExpected) {
  const double s = 0.5, r = 2;
  const double gaussIntegral = std::sqrt(2 * kPi) * s * std::erf(r / (s * std::sqrt(2.0))) - 2 * r * std::exp(-r * r / (2 * s * s));
  EXPECT_NEAR(Integrate(MakeFilter(FilterType::kGaussian, 2.0f)), gaussIntegral, 1e-5);
  // Mitchell-Netravali cubics are a partition of unity: integral 1 in native units (radius 2).
  EXPECT_NEAR(Integrate(MakeFilter(FilterType::kMitchell, 2.0f)), 1.0, 1e-5);
  EXPECT_NEAR(Integrate(MakeFilter(FilterType::kMitchell, 3.0f)), 1.5, 1e-5);
  EXPECT_NEAR(Integrate(MakeFilter(FilterType::kTent, 1.5f)), 1.5, 1e-5);
  EXPECT_NEAR(Integrate(MakeFilter(FilterType::kBox, 0.5f)), 1.0, 1e-5);
}

TEST(FilterTest, InvalidParametersAreErrors) {
  EXPECT_THROW(ValidateFilter(MakeFilter(FilterType::kTent, 0.0f)), Error);
  EXPECT_THROW(ValidateFilter(MakeFilter(FilterType::kBox, NAN)), Error);
  FilterDesc g = MakeFilter(FilterType::kGaussian, 2.0f);
  g.stddev = 0;
  EXPECT_THROW(ValidateFilter(g), Error);
  EXPECT_THROW(Film(0, 4, MakeFilter(FilterType::kBox, 0.5f)), Error);
  EXPECT_THROW(Film(8, 8, CropWindow{2, 2, 9, 4}, MakeFilter(FilterType::kBox, 0.5f)), Error);
  EXPECT_THROW(Film(8, 8, CropWindow{2, 2, 2, 4}, MakeFilter(FilterType::kBox, 0.5f)), Error);
}

TEST(FilmTest, BoxSampleAtPixelCentreLandsInThatPixelOnly) {
  for (FilmPrecision p : {FilmPrecision::kDouble, FilmPrecision::kFloat}) {
    Film film(10, 8, MakeFilter(FilterType::kBox, 0.5f), p);
    EXPECT_TRUE(film.Splat(5.5f, 3.5f, Color3(1, 2, 3)));
    const Image image = film.Develop();
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 10; ++x) {
        const bool centre = x == 5 && y == 3;
        EXPECT_EQ(film.SumsAt(x, y).w, centre ? 1.0 : 0.0);
        EXPECT_EQ(image.At(x, y), centre ? Color3(1, 2, 3) : Color3(0.0f));
      }
    EXPECT_EQ(film.WeightedSum().At(5, 3), Color3(1, 2, 3));
    EXPECT_EQ(film.WeightSum()[3 * 10 + 5], 1.0);
  }
}

TEST(FilmTest, SplatFollowsNorisRule) {
  const FilterDesc gauss = MakeFilter(FilterType::kGaussian, 2.0f);
  Film film(20, 20, gauss);
  film.Splat(10.3f, 7.8f, Color3(1.0f));
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) {
      // Centres within the radius: x in {8..11}, y in {6..9}; the weight is the exact product.
      const bool inside = x >= 8 && x <= 11 && y >= 6 && y <= 9;
      const double expected = inside ? double(EvalFilter(gauss, x + 0.5f - 10.3f)) * EvalFilter(gauss, y + 0.5f - 7.8f) : 0.0;
      EXPECT_EQ(film.SumsAt(x, y).w, expected) << x << "," << y;
    }
  // A sample just outside the image still reaches the edge pixels; one far away reaches none.
  Film edge(4, 4, gauss);
  edge.Splat(-1.0f, 1.5f, Color3(1.0f));
  EXPECT_GT(edge.SumsAt(0, 1).w, 0.0);
  EXPECT_EQ(edge.SumsAt(1, 1).w, 0.0);  // centre 1.5 is 2.5 away
  edge.Splat(-100.0f, 1e30f, Color3(1.0f));
  EXPECT_EQ(edge.RejectedSamples(), 0u);
}

// Uniform positions over the image plus a margin, radiance of random magnitude.
struct Samples {
  std::vector<float> x, y, r, g, b;
  size_t Size() const { return x.size(); }
};
Samples RandomSamples(size_t n, int width, int height, uint32_t seed, bool constant = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Samples s;
  for (size_t i = 0; i < n; ++i) {
    s.x.push_back(-3.0f + (width + 6.0f) * u(rng));
    s.y.push_back(-3.0f + (height + 6.0f) * u(rng));
    const float scale = constant ? 1.0f : -std::log(1.0f - u(rng)) * 10.0f;
    s.r.push_back(constant ? 0.3f : scale * u(rng));
    s.g.push_back(constant ? 0.7f : scale * u(rng));
    s.b.push_back(constant ? 2.5f : scale * u(rng));
  }
  return s;
}

TEST(FilmTest, ConstantRadianceDevelopsToItself) {
  const Samples s = RandomSamples(100000, 64, 48, 7, /*constant=*/true);
  for (FilterType type : {FilterType::kGaussian, FilterType::kTent, FilterType::kBox, FilterType::kMitchell}) {
    const FilterDesc f = MakeFilter(type, type == FilterType::kBox ? 0.5f : 2.0f);
    for (FilmPrecision p : {FilmPrecision::kDouble, FilmPrecision::kFloat}) {
      Film film(64, 48, f, p);
      film.SplatBatch(s.x.data(), s.y.data(), s.r.data(), s.g.data(), s.b.data(), s.Size());
      const Image image = film.Develop();
      const float tolerance = p == FilmPrecision::kDouble ? 1e-6f : 2e-5f;  // float sums round
      for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
          ASSERT_GT(film.SumsAt(x, y).w, 0.0);
          for (int c = 0; c < 3; ++c)
            ASSERT_NEAR(image.At(x, y)[c], Color3(0.3f, 0.7f, 2.5f)[c], tolerance * Color3(0.3f, 0.7f, 2.5f)[c]);
        }
    }
  }
}

TEST(FilmTest, InvalidSamplesAreRejectedAndCounted) {
  Film film(8, 8, MakeFilter(FilterType::kGaussian, 2.0f));
  const float inf = INFINITY, nan = NAN;
  std::vector<float> x = {4, 4, 4, 4, 4, nan, 4, 4};
  std::vector<float> y = {4, 4, 4, 4, 4, 4, inf, 4};
  std::vector<float> r = {nan, 1, 1, 1, -0.0f, 1, 1, 1};
  std::vector<float> g = {1, inf, 1, 1, 1, 1, 1, -1e-20f};
  std::vector<float> b = {1, 1, -inf, -2, 1, 1, 1, 1};
  EXPECT_EQ(film.SplatBatch(x.data(), y.data(), r.data(), g.data(), b.data(), x.size()), 7u);
  EXPECT_EQ(film.RejectedSamples(), 7u);
  EXPECT_FALSE(film.Splat(1, 1, Color3(0, nan, 0)));
  EXPECT_EQ(film.RejectedSamples(), 8u);
  // Only the sample with -0 red went in; nothing non-finite anywhere.
  const Image image = film.Develop();
  EXPECT_EQ(image.At(4, 4), Color3(0, 1, 1));
  for (size_t i = 0; i < 3 * image.PixelCount(); ++i) ASSERT_TRUE(std::isfinite(image.Data()[i]));
  film.Clear();
  EXPECT_EQ(film.RejectedSamples(), 0u);
  EXPECT_EQ(film.SumsAt(4, 4).w, 0.0);
}

// True when every raw sum of both films is the same bitwise.
bool SameSums(const Film& a, const Film& b, int offsetX = 0, int offsetY = 0) {
  for (int y = 0; y < a.Height(); ++y)
    for (int x = 0; x < a.Width(); ++x) {
      const PixelSums sa = a.SumsAt(x, y), sb = b.SumsAt(x + offsetX, y + offsetY);
      if (std::memcmp(&sa, &sb, sizeof sa) != 0) return false;
    }
  return true;
}

TEST(FilmTest, CropWindowMatchesTheFullFilm) {
  const FilterDesc f = MakeFilter(FilterType::kGaussian, 2.0f);
  const Samples s = RandomSamples(50000, 64, 48, 11);
  Film full(64, 48, f);
  Film crop(64, 48, CropWindow{16, 8, 40, 30}, f);
  EXPECT_EQ(crop.Width(), 24);
  EXPECT_EQ(crop.Height(), 22);
  for (Film* film : {&full, &crop})
    film->SplatBatch(s.x.data(), s.y.data(), s.r.data(), s.g.data(), s.b.data(), s.Size());
  EXPECT_TRUE(SameSums(crop, full, 16, 8));
  EXPECT_EQ(crop.Develop().Width(), 24);
  EXPECT_EQ(crop.Develop().At(0, 0), full.Develop().At(16, 8));
}

TEST(FilmTest, BandHeightDependsOnRadiusOnly) {
  EXPECT_EQ(Film(100, 100, MakeFilter(FilterType::kGaussian, 2.0f)).BandHeight(), 16);
  EXPECT_EQ(Film(100, 100, MakeFilter(FilterType::kTent, 7.5f)).BandHeight(), 18);
}

// The same batch gives bitwise the same sums for 1 thread, 2 threads, the machine's threads,
// bands run forwards or backwards, one sample at a time, and in consecutive sub-batches.
TEST(FilmTest, ParallelSplattingIsBitwiseDeterministic) {
  const int width = 160, height = 120;
  const Samples s = RandomSamples(200000, width, height, 42);
  for (FilterType type : {FilterType::kGaussian, FilterType::kMitchell}) {
    for (FilmPrecision p : {FilmPrecision::kDouble, FilmPrecision::kFloat}) {
      const FilterDesc f = MakeFilter(type, 2.0f);
      auto splatAll = [&](Film& film) {
        film.SplatBatch(s.x.data(), s.y.data(), s.r.data(), s.g.data(), s.b.data(), s.Size());
      };
      Film oneThread(width, height, f, p);
      {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
        splatAll(oneThread);
      }
      Film twoThreads(width, height, f, p);
      {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
        splatAll(twoThreads);
      }
      Film allThreads(width, height, f, p);
      splatAll(allThreads);
      Film reverse(width, height, f, p);
      reverse.SetBandSchedule(BandSchedule::kSerialReverse);
      splatAll(reverse);
      Film forward(width, height, f, p);
      forward.SetBandSchedule(BandSchedule::kSerialForward);
      splatAll(forward);
      Film scalar(width, height, f, p);
      for (size_t i = 0; i < s.Size(); ++i) scalar.Splat(s.x[i], s.y[i], Color3(s.r[i], s.g[i], s.b[i]));
      Film chunked(width, height, f, p);
      for (size_t i = 0; i < s.Size(); i += 777) {
        const size_t n = std::min<size_t>(777, s.Size() - i);
        chunked.SplatBatch(&s.x[i], &s.y[i], &s.r[i], &s.g[i], &s.b[i], n);
      }
      for (const Film* other : {&twoThreads, &allThreads, &reverse, &forward, &scalar, &chunked})
        EXPECT_TRUE(SameSums(oneThread, *other)) << "filter " << int(type) << " precision " << int(p);
      EXPECT_TRUE(oneThread.Develop().BitwiseEqual(twoThreads.Develop()));
    }
  }
}

// The film's SIMD paths (one pixel or several per vector, masked tails, fused gaussian, bands
// or batch order) against the plain formula, bit for bit: every pixel whose centre is within
// the radius gets sum = fma(wx * wy, L, sum) in the film's precision (one rounding, as the
// film's vectors), samples in batch order.
TEST(FilmTest, SumsEqualANaiveScalarFilmBitwise) {
  const int width = 37, height = 29;
  const Samples s = RandomSamples(20000, width, height, 9);
  const CropWindow crop{3, 2, 31, 27};
  const bool fused = (hwy::SupportedTargets() & (HWY_AVX2 | HWY_AVX3 | HWY_AVX3_DL)) != 0;
  auto naive = [&](const FilterDesc& f, auto zero) {
    using T = decltype(zero);
    std::vector<T> sums(4 * size_t(crop.Width()) * crop.Height(), T(0));
    const float r = FilterRadius(f);
    for (size_t i = 0; i < s.Size(); ++i)
      for (int y = crop.y0; y < crop.y1; ++y)
        for (int x = crop.x0; x < crop.x1; ++x) {
          const float dx = (x + 0.5f) - s.x[i], dy = (y + 0.5f) - s.y[i];
          if (!(std::fabs(dx) <= r && std::fabs(dy) <= r)) continue;
          const T w = T(EvalFilter(f, dx)) * T(EvalFilter(f, dy));
          T* cell = &sums[4 * (size_t(y - crop.y0) * crop.Width() + size_t(x - crop.x0))];
          // Highway's MulAdd rounds twice on targets without FMA (SSE4 and older).
          auto add = [&](T& sum, T l) { sum = fused ? std::fma(w, l, sum) : sum + w * l; };
          add(cell[0], T(s.r[i]));
          add(cell[1], T(s.g[i]));
          add(cell[2], T(s.b[i]));
          cell[3] += w;
        }
    return sums;
  };
  for (FilterType type : {FilterType::kGaussian, FilterType::kMitchell, FilterType::kTent, FilterType::kBox})
    for (float radius : {0.5f, 1.5f, 2.0f, 3.7f}) {
      const FilterDesc f = MakeFilter(type, radius);
      const std::vector<double> d = naive(f, 0.0);
      const std::vector<float> fl = naive(f, 0.0f);
      for (BandSchedule schedule : {BandSchedule::kInOrder, BandSchedule::kSerialForward})
        for (FilmPrecision p : {FilmPrecision::kDouble, FilmPrecision::kFloat}) {
          Film film(width, height, crop, f, p);
          film.SetBandSchedule(schedule);
          film.SplatBatch(s.x.data(), s.y.data(), s.r.data(), s.g.data(), s.b.data(), s.Size());
          size_t mismatches = 0;
          for (int y = 0; y < crop.Height(); ++y)
            for (int x = 0; x < crop.Width(); ++x) {
              const PixelSums got = film.SumsAt(x, y);
              const size_t k = 4 * (size_t(y) * crop.Width() + size_t(x));
              const double want[4] = {p == FilmPrecision::kDouble ? d[k] : double(fl[k]),
                                      p == FilmPrecision::kDouble ? d[k + 1] : double(fl[k + 1]),
                                      p == FilmPrecision::kDouble ? d[k + 2] : double(fl[k + 2]),
                                      p == FilmPrecision::kDouble ? d[k + 3] : double(fl[k + 3])};
              mismatches += got.r != want[0] || got.g != want[1] || got.b != want[2] || got.w != want[3];
            }
          EXPECT_EQ(mismatches, 0u) << "filter " << int(type) << " radius " << radius << " schedule "
                                    << int(schedule) << " precision " << int(p);
        }
    }
}

TEST(FilmTest, FloatAndDoublePrecisionAgree) {
  const Samples s = RandomSamples(100000, 64, 48, 5);
  const FilterDesc f = MakeFilter(FilterType::kGaussian, 2.0f);
  Film filmDouble(64, 48, f, FilmPrecision::kDouble), filmFloat(64, 48, f, FilmPrecision::kFloat);
  EXPECT_EQ(filmFloat.Precision(), FilmPrecision::kFloat);
  for (Film* film : {&filmDouble, &filmFloat})
    film->SplatBatch(s.x.data(), s.y.data(), s.r.data(), s.g.data(), s.b.data(), s.Size());
  const Image a = filmDouble.Develop(), b = filmFloat.Develop();
  for (size_t i = 0; i < 3 * a.PixelCount(); ++i)
    ASSERT_NEAR(a.Data()[i], b.Data()[i], 1e-4f * std::max(1.0f, a.Data()[i]));
}

}  // namespace
}  // namespace wf
