#pragma once
// The film: per-pixel weighted sums of radiance under a reconstruction filter, with Nori's
// splat rule, filled in parallel in a way that is bitwise reproducible.
//
// Coordinates: film positions are continuous, in pixels of the full image, x right and y
// down; pixel (i, j) covers [i, i+1) x [j, j+1) and its centre is (i + 0.5, j + 0.5). A sample
// at (x, y) adds weight w = EvalFilter(i + 0.5 - x) * EvalFilter(j + 0.5 - y) to every pixel
// (i, j) of the film's crop window whose centre is within the filter radius in both axes.
//
// Determinism: the crop's rows are split into bands of BandHeight() rows. Each band owns its
// rows: a batch is bucketed stably by the bands each sample's footprint reaches (one or two),
// and a band's task adds only to its own rows, taking its samples in batch order. Bands touch
// disjoint pixels, so they run in parallel without locks, and every pixel receives its
// additions in batch order exactly. The sums are therefore bitwise independent of the number of
// threads, the partitioning, the band height, the crop window and of how a sample sequence is
// cut into batches: a crop film equals the full film on its pixels, bit for bit. When only one
// thread may run (or a batch is small) the bands are skipped: whole footprints in batch order
// give every pixel the same order of additions, so the same sums.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/aligned_allocator.h"
#include "core/film_splat_simd.h"
#include "core/filter.h"
#include "core/image.h"
#include "core/vec.h"
#include "core/filter_desc.h"

namespace wf {

/// Precision of the per-pixel sums. Double is the default; float halves the memory traffic.
enum class FilmPrecision : uint8_t { kDouble, kFloat };

/// The part [x0, x1) x [y0, y1) of the full image that a film covers (in pixels).
struct CropWindow {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int Width() const { return x1 - x0; }
  int Height() const { return y1 - y0; }
};

/// How the bands are run. Only tests need anything but kParallel: the sums are the same bitwise
/// for all three, which is what the tests check.
/// kParallel splats in batch order on the calling thread when only one thread may run (no
/// bands needed: the order per pixel is the same); kInOrder always does.
enum class BandSchedule : uint8_t { kParallel, kSerialForward, kSerialReverse, kInOrder };

/// The raw sums of one pixel: sum of w * L per channel and sum of w.
struct PixelSums {
  double r = 0, g = 0, b = 0, w = 0;
};

class Film {
 public:
  /// A film covering the whole width x height image. Throws wf::Error for an empty size or an
  /// invalid filter.
  Film(int width, int height, const FilterDesc& filter,
       FilmPrecision precision = FilmPrecision::kDouble);
  /// A film covering `crop` of a fullWidth x fullHeight image (distributed rendering). Sample
  /// positions stay in full-image pixels; only pixels inside the crop are stored. Throws
  /// wf::Error unless the crop is non-empty and inside the image.
  Film(int fullWidth, int fullHeight, const CropWindow& crop, const FilterDesc& filter,
       FilmPrecision precision = FilmPrecision::kDouble);

  int FullWidth() const { return fullWidth_; }
  int FullHeight() const { return fullHeight_; }
  const CropWindow& Crop() const { return crop_; }
  /// Size of the stored (cropped) region: the size of Develop() and the sums.
  int Width() const { return crop_.Width(); }
  int Height() const { return crop_.Height(); }
  const FilterDesc& Filter() const { return filter_; }
  FilmPrecision Precision() const { return precision_; }
  /// Rows per band: max(16, 2 * ceil(radius) + 2), so that a footprint spans at most 2 bands.
  int BandHeight() const { return bandHeight_; }

  /// Splats n samples given as SoA columns: film position (x[i], y[i]) in full-image pixels and
  /// radiance (r[i], g[i], b[i]). Samples with a non-finite position or a non-finite or
  /// negative radiance component are not splatted but counted; returns how many were in this
  /// batch. Samples farther than the radius from every stored pixel are ignored silently.
  /// Bitwise deterministic for a given sample order (see the file comment).
  size_t SplatBatch(const float* x, const float* y, const float* r, const float* g, const float* b,
                    size_t n);
  /// SplatBatch for a batch in a render's canonical order (kernels/work_range.h): sample i is
  /// item first + i of the sequence that visits the pixels of `window` row by row, once per
  /// sample index, and lies in its pixel. The sums and the rejected count are bitwise those of
  /// SplatBatch. Under the gaussian and box filters every pixel gathers the samples that reach
  /// it (core/film_grid_simd.h), several times faster than scattering footprints; another
  /// filter, a window that is not the crop, or a sample beyond its pixel's reach (for the box
  /// of radius 0.5, one exactly on its pixel's top or left edge) takes SplatBatch.
  size_t SplatGrid(const CropWindow& window, uint64_t first, const float* x, const float* y, const float* r,
                   const float* g, const float* b, size_t n);
  /// Samples SplatGrid gathered per pixel (not sent on to SplatBatch) since construction.
  uint64_t GridSamples() const { return gridSamples_; }
  /// One sample; the same result as a batch of one. Returns false if it was rejected.
  bool Splat(float x, float y, Color3 radiance);

  /// Samples rejected since construction or the last Clear().
  uint64_t RejectedSamples() const { return rejected_; }

  /// Sum(w L) / sum(w) per pixel of the crop, 0 where sum(w) == 0. Pixel (0,0) is crop (x0,y0).
  Image Develop() const;
  /// Sum of w * L per channel, rounded to float (for writing partial renders).
  Image WeightedSum() const;
  /// Sum of w per pixel of the crop, row-major, rounded to float (what partial renders keep).
  std::vector<float> WeightSum() const;
  /// The exact sums of pixel (x, y) of the crop (0 <= x < Width(), 0 <= y < Height()).
  PixelSums SumsAt(int x, int y) const;

  /// Zeroes the sums and the rejected-sample count.
  void Clear();
  /// Chooses how bands are run (tests); the result does not depend on it.
  void SetBandSchedule(BandSchedule schedule) { schedule_ = schedule; }

 private:
  struct Batch {
    const float *x, *y, *r, *g, *b;
  };
  // Pixels (full-image coordinates, inclusive) whose centres are within the radius of (px, py),
  // clipped to the crop. Empty (x0 > x1 or y0 > y1) when the sample reaches no stored pixel.
  struct Footprint {
    int x0, x1, y0, y1;
  };
  Footprint FootprintOf(float px, float py) const;
  // A finite position and finite, non-negative radiance.
  static bool ValidSample(const Batch& batch, size_t i);
  // Sample i's span over footprint fp (clipped by the caller).
  SplatSpan MakeSpan(const Footprint& fp, const Batch& batch, size_t i) const;
  size_t BucketByBand(const Batch& batch, size_t n);  // returns the rejected count
  template <typename T>
  size_t SplatInOrder(T* sums, const Batch& batch, size_t n);  // returns the rejected count
  // Adds spans (in order) to the sums: the fused SIMD gaussian, or the filter's scalar weights.
  template <typename T>
  void SplatSpans(T* sums, const SplatSpan* spans, size_t count) const;
  size_t MaxFootprint() const;
  // The window of pixel offsets a sample may reach on each axis ([dmin, dmax], from its pixel),
  // or false when the grid gather does not apply (not a gaussian or box, or too wide a window).
  bool GridWindow(int* dmin, int* dmax) const;
  // Whether bands may run as parallel tasks for a batch of n samples (else in order here).
  bool ParallelBands(size_t n) const;
  template <typename T>
  void SplatBand(T* sums, const Batch& batch, int band) const;
  template <typename T>
  void SplatAllBands(T* sums, const Batch& batch);
  template <typename T>
  PixelSums SumsAtT(const T* sums, size_t pixel) const;

  int fullWidth_, fullHeight_;
  CropWindow crop_;
  FilterDesc filter_;
  FilterEvaluator evalFilter_;
  FilmPrecision precision_;
  float radius_;
  int bandHeight_;
  int bandCount_;
  BandSchedule schedule_ = BandSchedule::kParallel;
  uint64_t rejected_ = 0;
  uint64_t gridSamples_ = 0;

  // Sums as (r, g, b, w) per pixel, row-major over the crop; only one of the two is used.
  std::vector<double, AlignedAllocator<double>> sumsDouble_;
  std::vector<float, AlignedAllocator<float>> sumsFloat_;

  // Per-batch scratch, kept to avoid reallocating every batch.
  std::vector<int32_t> firstBand_;    // first band a sample reaches, or kSkipped / kRejected
  std::vector<int32_t> lastBand_;     // last band a sample reaches
  std::vector<Footprint> footprints_;  // each sample's footprint, found once by BucketByBand
  std::vector<uint32_t> bandStart_;   // bandCount_ + 1 offsets into order_
  std::vector<uint32_t> order_;       // sample indices grouped by band, batch order inside
};

}  // namespace wf
