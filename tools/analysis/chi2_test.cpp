#include "tools/analysis/chi2_test.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <boost/math/distributions/chi_squared.hpp>
#include <fmt/format.h>

namespace wf {
namespace {

constexpr double kTwoPi = 6.283185307179586476925;
constexpr double kAbsTolerance = 1e-12;  // probability units: 1e-6 samples out of 1e6
constexpr int kMinDepth = 3;             // 8 panels per axis before trusting the error estimate

// One bisection step of adaptive Simpson on [a, b] (fa, fm, fb at a, mid, b; `whole` is the
// Simpson estimate on [a, b]). Stops when Richardson's error estimate is below 15 eps.
template <class F>
double SimpsonRefine(const F& f, double a, double b, double fa, double fm, double fb, double whole,
                     double eps, int depth, int maxDepth) {
  const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6 * (fa + 4 * flm + fm);
  const double right = (b - m) / 6 * (fm + 4 * frm + fb);
  const double delta = left + right - whole;
  if (depth >= maxDepth || std::fabs(delta) <= 15 * eps) return left + right + delta / 15;
  return SimpsonRefine(f, a, m, fa, flm, fm, left, 0.5 * eps, depth + 1, maxDepth) +
         SimpsonRefine(f, m, b, fm, frm, fb, right, 0.5 * eps, depth + 1, maxDepth);
}

// Adaptive Simpson over [a, b]. A first pass over 2^kMinDepth panels sets the scale of the
// tolerance and sees peaks down to a panel's width, which the 3-point rule on [a, b] would miss.
template <class F>
double AdaptiveSimpson(const F& f, double a, double b, double relTol, double absTol, int maxDepth) {
  constexpr int kPanels = 1 << kMinDepth;
  const double h = (b - a) / kPanels;
  double fx[2 * kPanels + 1];
  for (int i = 0; i <= 2 * kPanels; ++i) fx[i] = f(i == 2 * kPanels ? b : a + 0.5 * h * i);
  double whole[kPanels], total = 0;
  for (int p = 0; p < kPanels; ++p) {
    whole[p] = h / 6 * (fx[2 * p] + 4 * fx[2 * p + 1] + fx[2 * p + 2]);
    total += whole[p];
  }
  const double eps = std::max(relTol * std::fabs(total), absTol) / kPanels;
  double sum = 0;
  for (int p = 0; p < kPanels; ++p) {
    const double pa = a + h * p, pb = p + 1 == kPanels ? b : pa + h;
    sum += SimpsonRefine(f, pa, pb, fx[2 * p], fx[2 * p + 1], fx[2 * p + 2], whole[p], eps,
                         kMinDepth, maxDepth);
  }
  return sum;
}

void AppendReason(Chi2Result& r, const std::string& why) {
  r.reason = r.reason.empty() ? why : r.reason + "; " + why;
}

// Fills the pass/fail fields and the summary from statistic, dof and the reason so far.
void Finish(Chi2Result& r, const Chi2Options& o) {
  r.significance = SidakSignificance(o.significanceLevel, o.testCount);
  if (r.dof >= 1 && std::isfinite(r.statistic)) {
    const boost::math::chi_squared dist(r.dof);
    r.pValue = boost::math::cdf(boost::math::complement(dist, r.statistic));
    r.threshold = boost::math::quantile(boost::math::complement(dist, r.significance));
  } else {
    r.pValue = 0;
    if (r.reason.empty()) r.reason = fmt::format("only {} cells after pooling", r.dof + 1);
  }
  r.pass = r.reason.empty() && r.pValue >= r.significance;
  r.summary = fmt::format(
      "{} chi2={:.2f} dof={} p={:.4g} threshold={:.2f} (alpha={:.3g}) samples={} rejected={}",
      r.pass ? "PASS" : "FAIL", r.statistic, r.dof, r.pValue, r.threshold, r.significance,
      r.sampleCount, r.rejected);
  if (!r.reason.empty()) r.summary += " [" + r.reason + "]";
}

}  // namespace

double AdaptiveSimpson2D(const std::function<double(double, double)>& f, double x0, double x1,
                         double y0, double y1, double relTol, int maxDepth) {
  const double innerAbs = kAbsTolerance / std::max(x1 - x0, 1e-300);
  const auto inner = [&](double x) {
    return AdaptiveSimpson([&](double y) { return f(x, y); }, y0, y1, relTol, innerAbs, maxDepth);
  };
  return AdaptiveSimpson(inner, x0, x1, relTol, kAbsTolerance, maxDepth);
}

Chi2Result Chi2Evaluate(std::vector<double> observed, std::vector<double> expected, int rows,
                        int cols, uint64_t sampleCount, const Chi2Options& o) {
  Chi2Result r;
  r.rows = rows;
  r.cols = cols;
  r.sampleCount = sampleCount;
  r.observed = std::move(observed);
  r.expected = std::move(expected);
  r.pdfMass = std::accumulate(r.expected.begin(), r.expected.end(), 0.0) / double(sampleCount);

  // Cells by increasing expected count; the small ones are pooled into one cell, and pooling
  // goes on until the pool itself is expected to get minExpFrequency samples (as Nori).
  std::vector<size_t> order(r.expected.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return r.expected[a] < r.expected[b]; });
  double pooledObs = 0, pooledExp = 0, stat = 0;
  int cells = 0, pooledCells = 0;
  for (size_t i : order) {
    const double e = r.expected[i], obs = r.observed[i];
    if (!(e > 0)) {
      // The pdf says "never": tolerate a few samples (rounding at a support boundary).
      if (obs > double(sampleCount) * 1e-5 && r.reason.empty())
        AppendReason(r, i < size_t(rows) * cols
                            ? fmt::format("{} samples in cell (row {}, col {}) where the pdf "
                                          "integrates to 0",
                                          obs, i / size_t(cols), i % size_t(cols))
                            : fmt::format("{} samples outside the grid where the pdf "
                                          "integrates to 0",
                                          obs));
      continue;
    }
    if (e < o.minExpFrequency || (pooledCells > 0 && pooledExp < o.minExpFrequency)) {
      pooledObs += obs;
      pooledExp += e;
      ++pooledCells;
    } else {
      stat += (obs - e) * (obs - e) / e;
      ++cells;
    }
  }
  if (pooledCells > 0) {
    stat += (pooledObs - pooledExp) * (pooledObs - pooledExp) / pooledExp;
    ++cells;
  }
  r.statistic = stat;
  r.dof = cells - 1;
  Finish(r, o);
  return r;
}

Chi2Result Chi2TestSphere(const SphereSampler& sampler, const SpherePdf& pdf,
                          const Chi2Options& o) {
  const int rows = std::max(1, o.cosThetaResolution);
  const int cols = o.phiResolution > 0 ? o.phiResolution : 2 * rows;
  const double lo = std::clamp(o.cosThetaMin, -1.0, 0.999999);
  const size_t gridCells = size_t(rows) * cols, below = gridCells;  // index of the extra cell
  std::vector<double> observed(gridCells + (lo > -1 ? 1 : 0), 0.0), expected(observed.size(), 0.0);

  // Histogram over (cos theta, phi).
  SequenceRng rng(o.seed);
  uint64_t rejected = 0, invalid = 0;
  for (uint64_t i = 0; i < o.sampleCount; ++i) {
    Vec3 v;
    if (!sampler(rng, v)) {
      ++rejected;
      continue;
    }
    const double len2 = double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z;
    if (!IsFinite(v) || std::fabs(len2 - 1.0) > 1e-3) {
      ++invalid;
      continue;
    }
    const double cosTheta = std::clamp(double(v.z), -1.0, 1.0);
    if (cosTheta < lo) {
      observed[below] += 1;
      continue;
    }
    double phi = std::atan2(double(v.y), double(v.x));
    if (phi < 0) phi += kTwoPi;
    const int row = std::min(int((cosTheta - lo) / (1 - lo) * rows), rows - 1);
    const int col = std::min(int(phi / kTwoPi * cols), cols - 1);
    observed[size_t(row) * cols + col] += 1;
  }

  // Expected counts: d(omega) = d(cos theta) d(phi), so the integrand is the pdf itself.
  const auto integrand = [&](double u, double phi) {
    const double s = std::sqrt(std::max(0.0, (1 - u) * (1 + u)));
    return double(pdf(Vec3(float(s * std::cos(phi)), float(s * std::sin(phi)), float(u))));
  };
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < cols; ++col)
      expected[size_t(row) * cols + col] =
          double(o.sampleCount) * AdaptiveSimpson2D(integrand, lo + (1 - lo) * row / rows,
                                                    lo + (1 - lo) * (row + 1) / rows,
                                                    kTwoPi * col / cols, kTwoPi * (col + 1) / cols,
                                                    o.integrationTolerance, o.integrationMaxDepth);
  if (lo > -1)
    expected[below] =
        double(o.sampleCount) * AdaptiveSimpson2D(integrand, -1, lo, 0, kTwoPi,
                                                  o.integrationTolerance, o.integrationMaxDepth);

  Chi2Result r =
      Chi2Evaluate(std::move(observed), std::move(expected), rows, cols, o.sampleCount, o);
  r.cosThetaMin = lo;
  r.rejected = rejected;
  r.invalid = invalid;
  if (invalid > 0)
    AppendReason(r, fmt::format("{} samples were NaN/Inf or not unit vectors", invalid));
  Finish(r, o);  // again, now that the summary can report rejected and invalid samples
  return r;
}

Chi2Result Chi2TestPlane(const PlaneSampler& sampler, const PlanePdf& pdf, PlaneBounds b,
                         const Chi2Options& o) {
  const int res = std::max(1, o.planeResolution);
  std::vector<double> observed(size_t(res) * res, 0.0), expected(observed.size(), 0.0);
  const double w = b.x1 - b.x0, h = b.y1 - b.y0;
  // Points a rounding error outside the bounds go to the edge cells rather than failing.
  const double slackX = 1e-5 * w, slackY = 1e-5 * h;

  SequenceRng rng(o.seed);
  uint64_t rejected = 0, invalid = 0;
  for (uint64_t i = 0; i < o.sampleCount; ++i) {
    Vec2 p;
    if (!sampler(rng, p)) {
      ++rejected;
      continue;
    }
    const double x = p.x, y = p.y;
    if (!std::isfinite(x) || !std::isfinite(y) || x < b.x0 - slackX || x > b.x1 + slackX ||
        y < b.y0 - slackY || y > b.y1 + slackY) {
      ++invalid;
      continue;
    }
    const int col = std::clamp(int((x - b.x0) / w * res), 0, res - 1);
    const int row = std::clamp(int((y - b.y0) / h * res), 0, res - 1);
    observed[size_t(row) * res + col] += 1;
  }

  const auto integrand = [&](double x, double y) { return double(pdf(Vec2{float(x), float(y)})); };
  for (int row = 0; row < res; ++row)
    for (int col = 0; col < res; ++col)
      expected[size_t(row) * res + col] =
          double(o.sampleCount) *
          AdaptiveSimpson2D(integrand, b.x0 + w * col / res, b.x0 + w * (col + 1) / res,
                            b.y0 + h * row / res, b.y0 + h * (row + 1) / res,
                            o.integrationTolerance, o.integrationMaxDepth);

  Chi2Result r = Chi2Evaluate(std::move(observed), std::move(expected), res, res, o.sampleCount, o);
  r.rejected = rejected;
  r.invalid = invalid;
  if (invalid > 0)
    AppendReason(r, fmt::format("{} samples were NaN/Inf or outside the bounds", invalid));
  Finish(r, o);  // again, now that the summary can report rejected and invalid samples
  return r;
}

}  // namespace wf
