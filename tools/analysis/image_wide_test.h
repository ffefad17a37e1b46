#pragma once
// The image-wide test: a change spread thinly over many cells, none of which fails on its own,
// still moves their sum. Stouffer's combined z, with the covariances the per-cell test ignores.
//
// For a rectangle W of cells, S_W = sum_i w_i d_i over its cells and channels (d_i = m_t - m_r)
// is compared with its own standard error: t_W = S_W / sqrt(V_W), where
//   V_W = sum_{i, j in W} w_i w_j Cov(d_i, d_j)
// over the pairs that can correlate: the channels of one cell (r, g and b share paths), and
// cells within the reconstruction filter's reach (a sample splats into every pixel within the
// filter radius, so pixels up to twice the radius apart share samples; beyond that the sampler's
// per-pixel random numbers make cells independent). The covariances come from the renders'
// noise images (PixelEstimate::noise), each cell's own variance raised to its pooled one as in
// the per-cell test. t_W has Satterthwaite's degrees of freedom (V_W as a sum of the cells'
// variance estimates), so a sum that one noisy cell dominates is judged with that cell's few.
//
// Weights: w_i = 1 / sigma_i, with sigma_i^2 the mean variance of the cells just beyond the
// reach (the ring at Chebyshev distance reach + 1). A cell's own variance would be wrong here:
// heavy-tailed noise makes a cell's mean and variance rise together (a firefly), so weighting by
// the own variance biases the sum low (mean z -0.30 over glass-grid's cells at 64 spp, which
// summed over 240 cells reads as z = -4.6). The ring is independent of the cell, so E[S_W] = 0.
//
// Which rectangles: the whole image (a uniform change: a light's radiance, an exposure), and
// windows of 2x2, 4x4, 8x8 ... cells at half-window steps (a change confined to one object: a
// material's albedo covering a tenth of the image is diluted sqrt(10) in the whole-image sum,
// not in a window around it). Two families, each at its own level: the whole image at
// alphaWhole, the windows Sidak-split over their number.

#include <cstdint>
#include <string>
#include <vector>

#include "tools/analysis/pixel_statistics.h"

namespace wf {

/// A rectangle of cells [x0, x1) x [y0, y1).
struct CellRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int Width() const { return x1 - x0; }
  int Height() const { return y1 - y0; }
  bool operator<(const CellRect& o) const;
};

/// The windows of a width x height grid of cells: squares of 2, 4, 8, ... cells (clipped to the
/// grid), at steps of half their side, the last one in a row or column flush with the border,
/// up to but not including the whole grid. Each distinct rectangle once.
std::vector<CellRect> ImageWindows(int width, int height);

/// How many cells apart two cells' noise can correlate, for k x k blocks: pixels up to 4 apart
/// share samples under a filter of radius <= 2 pixels (Nori's gaussian, mitchell, tent and box
/// at their defaults), so ceil(4 / k) cells.
int NoiseReach(int block);

/// Levels and the noise model.
struct ImageWideOptions {
  double alphaWhole = 0.005;    ///< two-sided level of the whole-image sum
  double alphaWindows = 0.005;  ///< level of the windows together, Sidak-split over them
  int reach = 1;                ///< NoiseReach of the cells
  int poolRadius = 1;           ///< each cell's variance is at least its PoolVariance one
};

/// One combined z.
struct CellSum {
  CellRect rect;
  double z = 0;    ///< normal-equivalent z of t_W (positive: test brighter)
  double dof = 0;  ///< Satterthwaite degrees of freedom of V_W
  int cells = 0;   ///< cells and channels summed
};

/// Outcome of ImageWideTest.
struct ImageWideResult {
  bool available = false;
  std::string unavailable;  ///< why not, when not available
  CellSum whole;
  double wholeCriticalZ = 0;  ///< |z| above which the whole-image sum fails
  bool wholePass = true;
  int windows = 0;                                   ///< windows tested
  double windowSignificance = 0, windowCriticalZ = 0;  ///< per window
  CellSum worstWindow;                               ///< the window with the largest |z|
  bool windowsPass = true;
  bool pass = true;
};

/// The image-wide test of `test` against `reference` (unpooled estimates). Cells marked in
/// `zeroVariance` (3 * cell + channel) and non-finite cells are left out. Not available (and
/// passing) when a side has a variance but no noise images (a variance image holds no
/// covariances, which the filter makes large) or when neither side has a variance. Throws
/// wf::Error when the estimates cannot be compared.
ImageWideResult ImageWideTest(const PixelEstimate& test, const PixelEstimate& reference,
                              const std::vector<uint8_t>& zeroVariance, const ImageWideOptions& options);

}  // namespace wf
