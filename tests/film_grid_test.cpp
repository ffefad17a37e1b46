// Film::SplatGrid, the per-pixel gather for batches in a render's canonical order, against
// SplatBatch (whose scatter film_test checks against the plain formula): bitwise the same sums
// and rejected counts for partial and several sample layers, crops, radii, precisions, band
// schedules and thread counts, with samples on pixel edges and invalid samples; and the
// fallbacks (another filter, another window, a sample out of its pixel's reach).

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "core/film.h"

namespace wf {
namespace {

FilterDesc Gaussian(float radius, float stddev = 0.5f) {
  FilterDesc f;
  f.type = FilterType::kGaussian;
  f.radius = radius;
  f.stddev = stddev;
  return f;
}

// Items [first, first + n) of the canonical order over `window`: item k at pixel k mod the
// window's pixel count, row-major, somewhere in that pixel, including its edges (offset 0.5,
// the float below 1, 1 - 1e-8, which rounds to the next pixel's edge, and with leftEdges 0,
// which may reach beyond the gather's window). One sample in 50 is invalid (NaN, negative or
// infinite radiance, or a NaN position).
struct GridSamples {
  std::vector<float> x, y, r, g, b;
  size_t Size() const { return x.size(); }
};
GridSamples MakeGridSamples(const CropWindow& window, uint64_t first, size_t n, uint32_t seed, bool leftEdges = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(std::nextafter(0.0f, 1.0f), 1.0f);
  const float edges[] = {0.5f, std::nextafter(1.0f, 0.0f), 1.0f - 1e-8f, 0.0f};
  auto offset = [&]() { return u(rng) < 0.2f ? edges[rng() % (leftEdges ? 4 : 3)] : u(rng); };
  const uint64_t pixels = uint64_t(window.Width()) * uint64_t(window.Height());
  GridSamples s;
  for (uint64_t k = first; k < first + n; ++k) {
    const uint64_t p = k % pixels;
    const int px = window.x0 + int(p % uint64_t(window.Width())), py = window.y0 + int(p / uint64_t(window.Width()));
    s.x.push_back(float(px) + offset());
    s.y.push_back(float(py) + offset());
    const float scale = -std::log(1.0f - u(rng)) * 10.0f;
    s.r.push_back(scale * u(rng));
    s.g.push_back(scale * u(rng));
    s.b.push_back(scale * u(rng));
    if (rng() % 50 == 0) {
      switch (rng() % 4) {
        case 0: s.r.back() = NAN; break;
        case 1: s.g.back() = -1.0f; break;
        case 2: s.b.back() = INFINITY; break;
        default: s.x.back() = NAN; break;
      }
    }
  }
  return s;
}

bool SameSums(const Film& a, const Film& b) {
  for (int y = 0; y < a.Height(); ++y)
    for (int x = 0; x < a.Width(); ++x) {
      const PixelSums sa = a.SumsAt(x, y), sb = b.SumsAt(x, y);
      if (std::memcmp(&sa, &sb, sizeof sa) != 0) return false;
    }
  return true;
}

struct Case {
  int fullWidth, fullHeight;
  CropWindow crop;
  uint64_t first;
  size_t n;
};

enum class Path { kGathered, kScattered, kEither };

// The grid gather and the scatter on the same batch, cut into `chunk`-sized consecutive calls.
void ExpectGridEqualsBatch(const Case& c, const FilterDesc& f, FilmPrecision p, BandSchedule schedule, size_t chunk,
                           Path path, bool leftEdges = false) {
  const GridSamples s = MakeGridSamples(c.crop, c.first, c.n, uint32_t(c.first + c.n), leftEdges);
  Film batch(c.fullWidth, c.fullHeight, c.crop, f, p), grid(c.fullWidth, c.fullHeight, c.crop, f, p);
  batch.SetBandSchedule(schedule);
  grid.SetBandSchedule(schedule);
  size_t batchRejected = 0, gridRejected = 0;
  for (size_t i = 0; i < s.Size(); i += chunk) {
    const size_t m = std::min(chunk, s.Size() - i);
    batchRejected += batch.SplatBatch(&s.x[i], &s.y[i], &s.r[i], &s.g[i], &s.b[i], m);
    gridRejected += grid.SplatGrid(c.crop, c.first + i, &s.x[i], &s.y[i], &s.r[i], &s.g[i], &s.b[i], m);
  }
  const std::string what = "filter " + std::to_string(int(f.type)) + " radius " + std::to_string(f.radius) +
                           " precision " + std::to_string(int(p)) + " schedule " + std::to_string(int(schedule)) +
                           " first " + std::to_string(c.first) + " n " + std::to_string(c.n) + " chunk " +
                           std::to_string(chunk);
  EXPECT_TRUE(SameSums(batch, grid)) << what;
  if (c.n >= 1000) {
    EXPECT_GT(batchRejected, 0u) << what;  // one in 50 is invalid
  }
  EXPECT_EQ(gridRejected, batchRejected) << what;
  EXPECT_EQ(grid.RejectedSamples(), batch.RejectedSamples()) << what;
  if (path == Path::kGathered) {
    EXPECT_EQ(grid.GridSamples(), c.n) << what;
  }
  if (path == Path::kScattered) {
    EXPECT_EQ(grid.GridSamples(), 0u) << what;
  }
}

TEST(FilmGridTest, GatherEqualsScatterBitwise) {
  const Case cases[] = {
      {67, 41, {0, 0, 67, 41}, 0, 67 * 41},               // one whole layer
      {67, 41, {0, 0, 67, 41}, 67 * 41 + 30, 67 * 100},   // from mid-row, over two layer seams
      {67, 41, {0, 0, 67, 41}, 5 * 67 * 41 + 200, 9},     // a few samples inside one row
      {80, 60, {13, 7, 58, 49}, 3 * 45 * 42 - 17, 4000},  // a crop, the batch across a seam
      {3, 40, {0, 0, 3, 40}, 7, 3 * 40 * 3},              // narrower than a vector
      {1, 1, {0, 0, 1, 1}, 0, 1000},                      // one pixel, a layer per sample
      {300, 2, {0, 0, 300, 2}, 150, 1200},                // wide and short: footprints leave it
  };
  for (const Case& c : cases)
    for (FilterType type : {FilterType::kGaussian, FilterType::kBox})
      for (float radius : {0.5f, 1.5f, 2.0f, 2.5f, 3.0f})
        for (FilmPrecision p : {FilmPrecision::kDouble, FilmPrecision::kFloat}) {
          FilterDesc f = Gaussian(radius);
          f.type = type;
          ExpectGridEqualsBatch(c, f, p, BandSchedule::kParallel, c.n, Path::kGathered);
          // Samples exactly on a pixel's left or top edge as well: their runs may take the
          // scatter (the gaussian of radius 2 keeps them), the sums are the same either way.
          ExpectGridEqualsBatch(c, f, p, BandSchedule::kParallel, c.n,
                                type == FilterType::kGaussian && radius == 2.0f ? Path::kGathered : Path::kEither,
                                /*leftEdges=*/true);
        }
}

TEST(FilmGridTest, BandsChunksAndThreadsGiveTheSameSums) {
  const Case c{160, 120, {0, 0, 160, 120}, 160 * 120 - 500, 2 * 160 * 120};
  for (BandSchedule schedule :
       {BandSchedule::kParallel, BandSchedule::kSerialForward, BandSchedule::kSerialReverse, BandSchedule::kInOrder})
    ExpectGridEqualsBatch(c, Gaussian(2.0f), FilmPrecision::kDouble, schedule, c.n, Path::kGathered);
  // Wavefront-sized pieces, some ending mid-row.
  ExpectGridEqualsBatch(c, Gaussian(2.0f), FilmPrecision::kDouble, BandSchedule::kParallel, 1777, Path::kGathered);
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    ExpectGridEqualsBatch(c, Gaussian(2.0f, 0.8f), FilmPrecision::kFloat, BandSchedule::kParallel, c.n, Path::kGathered);
  }
}

TEST(FilmGridTest, OtherFiltersWindowsAndStraySamplesTakeTheScatter) {
  const Case c{50, 30, {0, 0, 50, 30}, 0, 50 * 30};
  // A radius whose window exceeds the gather's, and filters it does not evaluate.
  ExpectGridEqualsBatch(c, Gaussian(3.7f), FilmPrecision::kDouble, BandSchedule::kParallel, c.n, Path::kScattered);
  for (FilterType type : {FilterType::kTent, FilterType::kMitchell}) {
    FilterDesc f;
    f.type = type;
    f.radius = 2.0f;
    ExpectGridEqualsBatch(c, f, FilmPrecision::kDouble, BandSchedule::kParallel, c.n, Path::kScattered);
  }
  // A window other than the film's crop.
  const GridSamples s = MakeGridSamples(CropWindow{0, 0, 50, 30}, 0, 1500, 3);
  Film batch(50, 30, Gaussian(2.0f)), grid(50, 30, Gaussian(2.0f));
  batch.SplatBatch(s.x.data(), s.y.data(), s.r.data(), s.g.data(), s.b.data(), s.Size());
  grid.SplatGrid(CropWindow{0, 0, 50, 29}, 0, s.x.data(), s.y.data(), s.r.data(), s.g.data(), s.b.data(), s.Size());
  EXPECT_TRUE(SameSums(batch, grid));
  EXPECT_EQ(grid.GridSamples(), 0u);
  // One sample three pixels away from its pixel: that layer's run takes the scatter.
  GridSamples stray = s;
  stray.x[777] += 3.0f;
  Film batch2(50, 30, Gaussian(2.0f)), grid2(50, 30, Gaussian(2.0f));
  batch2.SplatBatch(stray.x.data(), stray.y.data(), stray.r.data(), stray.g.data(), stray.b.data(), stray.Size());
  grid2.SplatGrid(CropWindow{0, 0, 50, 30}, 0, stray.x.data(), stray.y.data(), stray.r.data(), stray.g.data(),
                  stray.b.data(), stray.Size());
  EXPECT_TRUE(SameSums(batch2, grid2));
  EXPECT_EQ(grid2.GridSamples(), 0u);
  EXPECT_EQ(grid2.RejectedSamples(), batch2.RejectedSamples());
}

}  // namespace
}  // namespace wf
