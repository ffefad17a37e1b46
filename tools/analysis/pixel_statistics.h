#pragma once
// Per-pixel statistics of noisy renders, and a per-pixel test that tells sampling noise from a
// real change (Mitsuba 3's image test, generalised to Welch's t-test and to blocks).
//
// An image is compared as an *estimate*: per cell (pixel or block) a mean, the variance of that
// mean and the degrees of freedom of the variance. Independent renders of one scene (different
// seeds, or disjoint sample ranges: render --pass) give mean, sample variance / n and n - 1; a
// reference believed exact gives variance 0; a mean with a variance image (Mitsuba's form)
// gives a known variance. Two estimates are compared per cell and channel by Welch's t-test,
// each cell at a Sidak-corrected level, and the comparison passes when a required fraction of
// the cells passes.
//
// Blocks: path-traced noise is heavy-tailed (caustics, fireflies), so at low sample counts a
// pixel's mean is far from normal and a per-pixel test rejects correct images. The mean of a
// k x k block is closer to normal. Blocks are averaged in each render before the moments are
// taken: the reconstruction filter spreads each sample over neighbouring pixels, and only the
// renders themselves carry that correlation (a block's variance comes out 2.4-2.9x the sum of
// its pixels' variances for the default Gaussian filter).

#include <cstdint>
#include <limits>
#include <vector>

#include "core/image.h"

namespace wf {

/// An estimate of an image's expected values, per cell (pixel or block) and channel.
struct PixelEstimate {
  Image mean;      ///< the estimate
  Image variance;  ///< variance of `mean` as an estimator of the expected value (0: exact)
  /// Degrees of freedom of `variance`: n - 1 when estimated from n renders, infinite when
  /// known (or zero).
  double dof = std::numeric_limits<double>::infinity();
  /// Cells hold Rec. 709 luminance (the same value in r, g and b; only r is tested).
  bool luminance = false;
  /// The noise of `mean` as images whose products give its covariance between any two cells
  /// and channels: Cov(mean_i, mean_j) = sum_k noise[k]_i noise[k]_j. From n renders,
  /// noise[k] = (render_k - mean) / sqrt(n (n - 1)), so that the sum of squares is `variance`.
  /// Empty when the covariance is zero (an exact reference) or unknown (a variance image).
  std::vector<Image> noise;
};

/// Averages k x k blocks: the result is ceil(w/k) x ceil(h/k); the blocks of the last column
/// and row average only the pixels they hold. k <= 1 returns the image.
Image BlockAverage(const Image& image, int k);

/// Rec. 709 luminance (core/vec.h Luminance) in all three channels.
Image LuminanceImage(const Image& image);

/// Moments of independent renders of one scene (at least two, all the same size; throws
/// wf::Error otherwise), each first reduced to k x k block means and, if asked, to luminance:
/// their mean, the unbiased sample variance divided by n (the variance of the mean), dof n - 1,
/// and the noise images that give the covariances.
PixelEstimate EstimateFromRenders(const std::vector<Image>& renders, int block = 1, bool luminance = false);

/// The unbiased per-pixel sample variance of the renders themselves (not of their mean): the
/// noise of one render at their sample count. Same requirements as EstimateFromRenders.
Image RenderVariance(const std::vector<Image>& renders);

/// An exact reference (variance 0), reduced like EstimateFromRenders.
PixelEstimate ExactEstimate(const Image& image, int block = 1, bool luminance = false);

/// A mean with a per-pixel variance image (the variance of `mean` itself) of `dof` degrees of
/// freedom (infinite: known). Throws wf::Error when the sizes differ. For luminance, the
/// channels' covariance is unknown: the variance used is the bound (sum_c w_c sigma_c)^2 of
/// fully correlated channels, never too small (so never too many rejections).
PixelEstimate EstimateFromVariance(const Image& mean, const Image& variance, double dof, bool luminance);

/// The estimate with its variance (and covariances) multiplied by `factor` >= 0, dof kept.
PixelEstimate ScaledNoise(const PixelEstimate& estimate, double factor);

/// A test group compared with a reference that is itself one render of `referenceSamples`
/// samples per pixel, of the same integrator (so the same noise per sample): the reference's
/// variance is the test mean's times testSamples / referenceSamples, where testSamples counts
/// the samples per pixel of all the test renders together. Returns the test estimate with that
/// added (ScaledNoise by 1 + testSamples / referenceSamples), to be compared with the reference
/// taken as exact. Throws wf::Error unless both counts are positive.
PixelEstimate WithReferenceNoise(const PixelEstimate& test, double testSamples, double referenceSamples);

/// How far apart two cells' means may be (a factor) for one's variance to stand for the other's.
inline constexpr double kSimilarBrightness = 4;

/// Whether a and b are within kSimilarBrightness of each other (in absolute value; two zeros
/// are similar).
bool SimilarBrightness(double a, double b);

/// Replaces each cell's variance by the larger of itself and the mean variance of the cells
/// within `radius` cells (a (2r+1)^2 window clipped at the borders) whose mean is of similar
/// brightness (per channel). A variance estimated from a few low-sample renders misses rare
/// bright paths (caustics through glass) and rejects a correct image; the neighbours, which see
/// similar paths, often caught some. Neighbours of another brightness see other paths: the edge
/// of a directly seen light, whose variance is that of its coverage times the light's radiance,
/// would otherwise swamp the dim wall beside it. Conservative: it can only lower the tests'
/// power. radius 0 returns the estimate.
PixelEstimate PoolVariance(const PixelEstimate& estimate, int radius);

/// How cells are judged.
struct PixelTestOptions {
  /// Probability that a correct image fails, over all cells: each cell is tested at the
  /// Sidak-corrected level 1 - (1 - alpha)^(1/cells).
  double alpha = 0.01;
  /// Fraction of cells that must pass: tolerates the few cells where heavy tails break the
  /// normal approximation.
  double passFraction = 0.99;
};

/// Outcome of PerPixelTest.
struct PixelTestResult {
  int width = 0, height = 0;  ///< cells across and down (pixels, or blocks)
  int cells = 0;              ///< cells and channels judged: t-tested, or by the rounding check
  int passed = 0;             ///< t-tested cells with p >= cellSignificance, and zero-variance
                              ///< cells within the rounding bound
  int zeroVariance = 0;       ///< cells judged by the rounding check (zero_variance_cells.h)
  int nonFinite = 0;          ///< cells with a NaN or infinite mean or variance (they fail)
  double cellSignificance = 0;  ///< Sidak over the t-tested cells
  double passFraction = 0;      ///< passed / cells
  bool pass = false;        ///< passFraction >= the required fraction
  /// Per cell (row-major): the signed z of its channel with the largest |z|, z being the normal
  /// quantile of the two-sided p-value with the sign of test - reference (so z reads the same
  /// whatever the degrees of freedom). 0 for a cell left to the rounding check; NaN for a
  /// non-finite cell (no z).
  std::vector<float> z;
  double criticalZ = 0;        ///< |z| above which a cell fails
  int worstX = 0, worstY = 0;  ///< the tested cell with the largest |z|
  double worstZ = 0;           ///< its signed z (positive: test brighter)
};

/// Tests, per cell and channel, H0 "test and reference have the same expected value" with
/// Welch's t-test: t = (m_t - m_r) / sqrt(v_t + v_r), Welch-Satterthwaite degrees of freedom
/// (normal when both variances are known). Cells marked in `zeroVariance` (3 * cell + channel;
/// FindZeroVarianceCells of the unpooled estimates when null) get no t: their noise is below
/// float rounding, and they pass (mark 1) or fail (mark 2) by the rounding check, among the
/// cells the pass fraction counts. They fail only as cells: a rare path (a ray through a crack
/// of a tessellated light) that none of the test's samples met but a reference's did is a
/// difference beyond rounding in a cell that looked exact. Throws wf::Error when the sizes or
/// the luminance flags differ.
PixelTestResult PerPixelTest(const PixelEstimate& test, const PixelEstimate& reference,
                             const PixelTestOptions& options, const std::vector<uint8_t>* zeroVariance = nullptr);

/// Throws wf::Error unless the two estimates can be compared: same size, both luminance or both
/// colour, noise images of the estimate's size.
void CheckComparable(const PixelEstimate& test, const PixelEstimate& reference);

/// Per-pixel values of a width x height image from per-cell values of k x k blocks (each
/// pixel takes its block's value), e.g. to draw PixelTestResult::z over the image.
std::vector<float> ExpandBlocks(const std::vector<float>& cells, int block, int width, int height);

}  // namespace wf
