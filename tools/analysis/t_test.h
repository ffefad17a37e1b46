#pragma once
// Student's t-test against a reference value (Nori's ttest) and the small statistics it needs:
// running mean/variance in double (Welford) and the Sidak correction for several tests.

#include <cstdint>
#include <span>
#include <string>

namespace wf {

/// Significance level per test so that n independent tests together reject a correct
/// implementation with probability `alpha`: 1 - (1 - alpha)^(1/n) (Sidak).
double SidakSignificance(double alpha, int testCount);

/// Two-sided p-value of a t statistic with `dof` degrees of freedom (the normal's from 1e6
/// degrees of freedom, and for infinite ones: a known variance).
double TwoSidedTPValue(double t, double dof);

/// |z| of the normal with the same two-sided p-value as `t` with `dof` degrees of freedom, so
/// that statistics of any degrees of freedom read on one scale: |t| itself for a known variance
/// (dof >= 1e6); |t| also where the p-value underflows (|t| beyond ~1e20 at 1 dof).
double NormalEquivalentZ(double t, double dof);

/// |z| at which a two-sided normal test has significance level `p`.
double TwoSidedCriticalZ(double p);

/// Running mean and variance of a stream of samples (Welford's update, in double, so that
/// millions of float samples do not lose the variance to cancellation).
class RunningStats {
 public:
  void Add(double x) {
    ++n_;
    const double delta = x - mean_;
    mean_ += delta / double(n_);
    m2_ += delta * (x - mean_);
  }
  uint64_t Count() const { return n_; }
  double Mean() const { return mean_; }
  /// Unbiased sample variance (divides by n - 1); 0 for fewer than two samples.
  double Variance() const { return n_ > 1 ? m2_ / double(n_ - 1) : 0.0; }

 private:
  uint64_t n_ = 0;
  double mean_ = 0, m2_ = 0;
};

/// Outcome of a two-sided one-sample t-test.
struct TTestResult {
  uint64_t count = 0;
  double mean = 0, variance = 0, reference = 0;
  double tStatistic = 0;  ///< (mean - reference) / sqrt(variance / count)
  double pValue = 0;      ///< two-sided, Student's t with count - 1 degrees of freedom
  double significance = 0;
  bool pass = false;    ///< pValue >= significance
  std::string summary;  ///< one line: "PASS mean=... ref=... t=... p=... (alpha=...)"
};

/// Tests H0 "the samples' expectation is `reference`" at level `significance` (already
/// Sidak-corrected if there are several tests). Zero variance (e.g. a furnace where every
/// sample is exact) passes iff mean and reference agree to 1e-6 relative. Fewer than two
/// samples fail.
TTestResult StudentTTest(const RunningStats& stats, double reference, double significance);
/// The same from a list of samples.
TTestResult StudentTTest(std::span<const double> samples, double reference, double significance);

}  // namespace wf
