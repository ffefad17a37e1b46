#pragma once
// The film's gaussian and box sums for samples laid out on the pixel grid (Highway dynamic dispatch):
// a render's samples come one per pixel, in row-major order (kernels/work_range.h), so instead
// of scattering each sample's footprint into the sums (a read-modify-write per pixel and sample,
// each waiting on the previous sample's store to the same pixels), every output pixel gathers
// the samples that reach it. Lanes hold consecutive output pixels; a pixel's sums are loaded
// once, receive its sources' contributions in row-major source order (the batch order, which is
// what the scatter gives it too) with the same products (wx * wy) * L, and are stored once. So
// the sums are bitwise those of AccumulateGaussianSplats (and of the box's direct sums, whose
// weights are 0 or 1).
//
// The weights of a source row (K column and K row weights per sample, zero outside the sample's
// footprint, and its radiance, zero for a rejected sample) are computed once into a ring of
// K + 1 rows, so each sample's exp runs once per band of output rows. The ring holds floats
// (what the weights and radiance are); double sums widen them exactly.

#include <cstddef>
#include <cstdint>

#include "core/film_splat_simd.h"

namespace wf {

/// A run of one sample layer: the crop's pixels [begin, end) in row-major order, sample i of the
/// columns at pixel begin + i.
struct GridRun {
  const float *x, *y, *r, *g, *b;
  size_t begin, end;
};

/// Where the run's pixels are: the crop (width x height pixels at (x0, y0) of the full image),
/// and the window of offsets [dmin, dmax] from a sample's pixel to the pixels it may reach (the
/// same on both axes; K = dmax - dmin + 1 <= kMaxGridWindow).
struct GridGeometry {
  int width, height, x0, y0;
  int dmin, dmax;
};

constexpr int kMaxGridWindow = 8;

/// The filters the gather evaluates on lanes: the gaussian (GaussianParams' formula) and the
/// box (1 for |x| <= radius, else 0).
struct GridFilter {
  enum class Kind : uint8_t { kGaussian, kBox } kind;
  float alpha, offset, radius;  ///< the gaussian's constants (alpha, offset unused by the box)
};

/// Whether every valid sample's footprint (Film::FootprintOf's float operations, before clipping
/// to the crop) lies within its pixel's window; adds the number of invalid samples (non-finite
/// position, or a radiance component that is negative, infinite or NaN) to *rejected.
bool GridRunFits(const GridRun& run, const GridGeometry& geo, float radius, size_t* rejected);

/// Adds the run's samples to the sums of output rows [rowBegin, rowEnd) (crop rows) under the
/// filter `f`, as the scatter would, for a run that GridRunFits. The sums are
/// (r, g, b, w) per pixel, row-major over the crop. Safe to call concurrently for disjoint rows.
void GridFilterRows(double* sums, const GridRun& run, const GridGeometry& geo, const GridFilter& f, int rowBegin,
                    int rowEnd);
void GridFilterRows(float* sums, const GridRun& run, const GridGeometry& geo, const GridFilter& f, int rowBegin,
                    int rowEnd);

}  // namespace wf
