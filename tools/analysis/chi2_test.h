#pragma once
// Pearson chi-square goodness-of-fit test of a sampler against the pdf it claims (Nori's
// chi2test): histogram N samples on a grid, integrate the pdf over every cell for the expected
// counts, pool the cells expected to get fewer than 5 samples, and compare the p-value with a
// Sidak-corrected significance. Two domains: directions on the unit sphere, binned over
// (cos theta, phi), and points of a rectangle in the plane.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "tools/analysis/t_test.h"
#include "core/vec.h"

namespace wf {

/// Draws one direction (unit vector, local frame) from the rng. Returns false to reject the
/// sample (Nori: zero weight, e.g. below the surface): it is counted in no cell, so the pdf
/// must integrate to the accepted fraction.
using SphereSampler = std::function<bool(SequenceRng& rng, Vec3& direction)>;
/// Density per unit solid angle of the sampler's directions (0 where it never samples).
using SpherePdf = std::function<float(const Vec3& direction)>;
/// Draws one point of the plane; false rejects the sample as for SphereSampler.
using PlaneSampler = std::function<bool(SequenceRng& rng, Vec2& point)>;
/// Density per unit area of the sampler's points.
using PlanePdf = std::function<float(const Vec2& point)>;

/// Axis-aligned rectangle [x0, x1] x [y0, y1] of the plane that contains the support.
struct PlaneBounds {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
};

struct Chi2Options {
  int cosThetaResolution = 10;  ///< sphere: bins of cos(theta) over [-1, 1] (table rows)
  int phiResolution = 0;        ///< sphere: bins of phi over [0, 2 pi); 0 means 2 x rows
  /// sphere: the rows cover cos(theta) in [cosThetaMin, 1] and everything below is one extra
  /// cell. -1 is Nori's test; e.g. 0.99 resolves a Beckmann lobe of alpha 0.05, which the
  /// default grid sees as a single row.
  double cosThetaMin = -1;
  int planeResolution = 10;  ///< plane: bins per axis of the rectangle
  uint64_t sampleCount = 1'000'000;
  double minExpFrequency = 5;          ///< cells expected below this are pooled
  double significanceLevel = 0.01;     ///< before the Sidak correction
  int testCount = 1;                   ///< number of tests sharing significanceLevel (Sidak)
  uint64_t seed = 1;                   ///< SequenceRng seed
  double integrationTolerance = 1e-6;  ///< relative error per cell of the pdf integral
  int integrationMaxDepth = 16;        ///< adaptive Simpson bisection limit per axis
};

/// Outcome of a chi-square test, with the tables for plotting.
struct Chi2Result {
  bool pass = false;
  double statistic = 0;     ///< Pearson's sum over the cells left after pooling
  int dof = 0;              ///< cells after pooling - 1
  double pValue = 0;        ///< P(chi2(dof) >= statistic)
  double significance = 0;  ///< Sidak-corrected level; pass iff pValue >= significance
  double threshold = 0;     ///< the statistic at which pValue == significance
  uint64_t sampleCount = 0, rejected = 0;
  uint64_t invalid = 0;  ///< NaN/Inf, non-unit directions or points outside the bounds
  double pdfMass = 0;    ///< sum of expected counts / sampleCount (1 for a normalised pdf)
  /// Row-major tables, rows x cols. Sphere: row r holds cos(theta) bin r counted from
  /// cosThetaMin, column c the phi bin c counted from 0. Plane: row = y bin from y0, column =
  /// x bin from x0. With cosThetaMin > -1 one extra entry follows: the cell below cosThetaMin.
  int rows = 0, cols = 0;
  double cosThetaMin = -1;
  std::vector<double> observed, expected;
  std::string reason;   ///< why it failed other than by the p-value (empty if not)
  std::string summary;  ///< one line: verdict, statistic, dof, p, threshold
};

/// Runs the test on the sphere: options.sampleCount draws from `sampler`.
Chi2Result Chi2TestSphere(const SphereSampler& sampler, const SpherePdf& pdf,
                          const Chi2Options& options = {});
/// Runs the test on a planeResolution^2 grid over `bounds`.
Chi2Result Chi2TestPlane(const PlaneSampler& sampler, const PlanePdf& pdf, PlaneBounds bounds,
                         const Chi2Options& options = {});

/// The statistical part alone, on given tables (rows x cols, row-major, optionally followed by
/// extra cells outside the grid): pooling, statistic, p-value and verdict. Cells expected at 0 that
/// hold more than sampleCount * 1e-5 samples fail the test (Nori's rule; a few are tolerated for
/// rounding at support boundaries).
Chi2Result Chi2Evaluate(std::vector<double> observed, std::vector<double> expected, int rows,
                        int cols, uint64_t sampleCount, const Chi2Options& options = {});

/// Integral of f over [x0, x1] x [y0, y1] by nested adaptive Simpson quadrature (outer x,
/// inner y), each axis cut into at least 8 panels and bisected at most maxDepth levels deep, to a
/// relative tolerance relTol (with an absolute floor of 1e-12 so that empty regions stop early).
double AdaptiveSimpson2D(const std::function<double(double x, double y)>& f, double x0, double x1,
                         double y0, double y1, double relTol = 1e-6, int maxDepth = 16);

}  // namespace wf
