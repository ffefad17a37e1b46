#pragma once
// The verdict of a statistical image comparison (imgdiff's statistical mode, regression_test):
// the image passes when all of these checks pass.
//   - per cell: Welch's t-test of every cell and channel, Sidak-corrected, and for cells whose
//     noise is below float rounding (a directly seen emitter) the rounding bound
//     (FindZeroVarianceCells); a fraction of the cells must pass (PerPixelTest): a change
//     confined to a few cells;
//   - whole image and windows: the combined z of all cells and of windows of cells
//     (ImageWideTest): a change spread thinly over many cells;
//   - non-finite cells: a NaN or infinite value anywhere fails.
// The three statistical checks share alpha (Sidak: each at 1 - (1 - alpha)^(1/3)), so a correct
// image fails with probability at most alpha; the non-finite check is exact and takes none.

#include <string>
#include <vector>

#include "core/image.h"
#include "tools/analysis/image_wide_test.h"
#include "tools/analysis/pixel_statistics.h"
#include "tools/analysis/zero_variance_cells.h"

namespace wf {

/// How two estimates are compared.
struct ComparisonOptions {
  double alpha = 0.01;         ///< chance that a correct image fails, over all the checks
  double passFraction = 0.99;  ///< per cell: fraction of cells that must pass
  int poolRadius = 1;          ///< PoolVariance radius of the per-cell test and the sums' variances
  int block = 8;               ///< pixels per cell side (with the filter, sets the noise reach)
};

/// The outcome of every check.
struct ImageComparison {
  ZeroVarianceCells zeroVariance;
  PixelTestResult cells;
  bool luminance = false;
  ImageWideResult imageWide;
  int statisticalChecks = 1;  ///< checks sharing alpha: 3, or 1 when the image-wide test is unavailable
  double checkAlpha = 0;      ///< the level of each
  bool pass = false;
  std::vector<std::string> failed;  ///< the checks that decided a failure, each with its figure
};

/// Compares `test` with `reference` (unpooled estimates: the comparison pools where it needs
/// to). Throws wf::Error when the estimates cannot be compared.
ImageComparison CompareEstimates(const PixelEstimate& test, const PixelEstimate& reference,
                                 const ComparisonOptions& options);

/// The report imgdiff prints, one line per check and a last one "PASS" or "FAIL: <the checks
/// that failed, with their figures>". Cells are named "block" for block > 1, else "pixel".
std::vector<std::string> DescribeComparison(const ImageComparison& comparison, int block);

/// The signed heatmap of a comparison over the width x height pixels of the images: per cell the
/// z of its channel with the largest |z| through the diverging map (blue: test darker, red:
/// brighter, white: 0), linear over +-2 criticalZ with the per-cell threshold as the inner ticks,
/// a colour bar on the right. A zero-variance cell that differs, or a non-finite one, has no z
/// and is drawn grey; one within rounding is drawn at 0.
Image ComparisonHeatmap(const ImageComparison& comparison, int block, int width, int height);

/// One line for logs: each check's figure and the verdict.
std::string ComparisonSummary(const ImageComparison& comparison);

}  // namespace wf
