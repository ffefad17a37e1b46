// Film::SplatGrid: the film's sums for a batch in a render's canonical order, gathered per
// pixel (core/film_grid_simd.h) in bands of rows.
#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/film.h"
#include "core/film_grid_simd.h"

namespace wf {
namespace {

// Output rows per task: the ring refills K - 1 source rows at a band's start, 12% of 32.
constexpr int kGridBandRows = 32;

}  // namespace

bool Film::GridWindow(int* dmin, int* dmax) const {
  if (filter_.type != FilterType::kGaussian && filter_.type != FilterType::kBox) return false;
  // A sample at p in pixel s reaches pixels ceil(p - 0.5 - r) .. floor(p - 0.5 + r). Inside the
  // pixel (s < p < s + 1) that is offsets floor(-0.5 - r) + 1 .. floor(0.5 + r), the upper one
  // including p = s + 1, where s + u rounds up for u within half an ulp of 1 (for the box of
  // radius 0.5 it is the only case reaching a second pixel, so it must not send a run to the
  // scatter). A sample exactly at p = s may reach one more pixel: GridRunFits finds it.
  *dmin = static_cast<int>(std::floor(-0.5 - double(radius_))) + 1;
  *dmax = static_cast<int>(std::floor(0.5 + double(radius_)));
  return *dmax - *dmin + 1 <= kMaxGridWindow;
}

size_t Film::SplatGrid(const CropWindow& window, uint64_t first, const float* x, const float* y, const float* r,
                       const float* g, const float* b, size_t n) {
  GridGeometry geo{Width(), Height(), crop_.x0, crop_.y0, 0, 0};
  const bool sameWindow = window.x0 == crop_.x0 && window.y0 == crop_.y0 && window.x1 == crop_.x1 &&
                          window.y1 == crop_.y1;
  if (!sameWindow || !GridWindow(&geo.dmin, &geo.dmax)) return SplatBatch(x, y, r, g, b, n);
  const GridFilter params{filter_.type == FilterType::kBox ? GridFilter::Kind::kBox : GridFilter::Kind::kGaussian,
                          evalFilter_.GaussAlpha(), evalFilter_.GaussOffset(), filter_.radius};
  const uint64_t pixels = uint64_t(Width()) * uint64_t(Height());
  size_t rejected = 0;
  // One run per sample layer the batch touches, in batch order: a pixel gets a layer's
  // contributions before the next layer's, as in batch order.
  for (size_t done = 0; done < n;) {
    const size_t begin = size_t((first + done) % pixels);
    const size_t count = size_t(std::min<uint64_t>(n - done, pixels - begin));
    const GridRun run{x + done, y + done, r + done, g + done, b + done, begin, begin + count};
    size_t bad = 0;
    if (!GridRunFits(run, geo, radius_, &bad)) {
      rejected += SplatBatch(run.x, run.y, run.r, run.g, run.b, count);  // counts its own rejects
      done += count;
      continue;
    }
    rejected += bad;
    rejected_ += bad;
    gridSamples_ += count;
    // Output rows the run reaches, in bands; every band adds a pixel's sources in the same
    // order, so any split or order of bands gives the same sums.
    const int rowA = int(begin / size_t(Width())), rowB = int((begin + count - 1) / size_t(Width()));
    const int rowLo = std::max(0, rowA + geo.dmin), rowHi = std::min(Height(), rowB + geo.dmax + 1);
    const int bands = (rowHi - rowLo + kGridBandRows - 1) / kGridBandRows;
    auto rows = [&](int y0, int y1) {
      if (precision_ == FilmPrecision::kDouble) GridFilterRows(sumsDouble_.data(), run, geo, params, y0, y1);
      else GridFilterRows(sumsFloat_.data(), run, geo, params, y0, y1);
    };
    auto band = [&](int k) {
      const int y0 = rowLo + k * kGridBandRows;
      rows(y0, std::min(rowHi, y0 + kGridBandRows));
    };
    if (schedule_ == BandSchedule::kParallel && ParallelBands(count)) {
      tbb::parallel_for(tbb::blocked_range<int>(0, bands, 1), [&](const tbb::blocked_range<int>& range) {
        for (int k = range.begin(); k < range.end(); ++k) band(k);
      });
    } else if (schedule_ == BandSchedule::kSerialReverse) {
      for (int k = bands - 1; k >= 0; --k) band(k);
    } else if (schedule_ == BandSchedule::kSerialForward) {
      for (int k = 0; k < bands; ++k) band(k);
    } else if (rowLo < rowHi) {  // one thread: all rows at once, no ring refills
      rows(rowLo, rowHi);
    }
    done += count;
  }
  return rejected;
}

}  // namespace wf
