#include "tools/analysis/t_test.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <fmt/format.h>

namespace wf {

double SidakSignificance(double alpha, int testCount) {
  if (testCount <= 1) return alpha;
  // -expm1(log1p(-alpha) / n) is 1 - (1 - alpha)^(1/n) without cancellation for small alpha.
  return -std::expm1(std::log1p(-alpha) / double(testCount));
}

double TwoSidedTPValue(double t, double dof) {
  const double a = std::fabs(t);
  if (!(dof < 1e6)) return 2.0 * boost::math::cdf(boost::math::complement(boost::math::normal(), a));
  return 2.0 * boost::math::cdf(boost::math::complement(boost::math::students_t(dof), a));
}

double NormalEquivalentZ(double t, double dof) {
  const double a = std::fabs(t);
  if (!(dof < 1e6)) return a;
  const double p = TwoSidedTPValue(a, dof);
  if (!(p > 1e-300)) return a;
  if (p >= 1.0) return 0.0;
  return TwoSidedCriticalZ(p);
}

double TwoSidedCriticalZ(double p) {
  return boost::math::quantile(boost::math::complement(boost::math::normal(), p / 2.0));
}

TTestResult StudentTTest(const RunningStats& stats, double reference, double significance) {
  TTestResult r;
  r.count = stats.Count();
  r.mean = stats.Mean();
  r.variance = stats.Variance();
  r.reference = reference;
  r.significance = significance;
  const double diff = r.mean - reference;
  if (r.count < 2) {
    r.tStatistic = 0;
    r.pValue = 0;
  } else if (!(r.variance > 0)) {
    // No spread: the t statistic is 0/0 or x/0. Compare directly with a float-level tolerance.
    const bool same = std::fabs(diff) <= 1e-6 * std::max(1.0, std::fabs(reference));
    r.tStatistic = same ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), diff);
    r.pValue = same ? 1.0 : 0.0;
  } else {
    r.tStatistic = diff / std::sqrt(r.variance / double(r.count));
  }
  if (r.count >= 2 && r.variance > 0 && std::isfinite(r.tStatistic)) {
    const boost::math::students_t dist(double(r.count - 1));
    r.pValue = 2.0 * boost::math::cdf(boost::math::complement(dist, std::fabs(r.tStatistic)));
  }
  r.pass = std::isfinite(r.mean) && r.pValue >= significance;
  r.summary = fmt::format("{} mean={:.6g} ref={:.6g} n={} t={:.4g} p={:.4g} (alpha={:.3g})",
                          r.pass ? "PASS" : "FAIL", r.mean, reference, r.count, r.tStatistic,
                          r.pValue, significance);
  if (r.count < 2) r.summary += " [fewer than 2 samples]";
  return r;
}

TTestResult StudentTTest(std::span<const double> samples, double reference, double significance) {
  RunningStats stats;
  for (double x : samples) stats.Add(x);
  return StudentTTest(stats, reference, significance);
}

}  // namespace wf
