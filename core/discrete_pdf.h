#pragma once
// A discrete distribution over N entries (pick an emitter, pick a triangle by area), as Nori's
// DiscretePDF: build with Append, then Normalize; Sample returns an index and can rescale the
// sample so that it is reused for the next decision ("sample reuse").

#include <cstddef>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace wf {

/// Piecewise-constant discrete pdf with a cumulative table (cdf[0] = 0, cdf[N] = 1 after
/// Normalize).
class DiscretePdf {
 public:
  DiscretePdf() { cdf_.push_back(0.0f); }
  void Reserve(size_t n) { cdf_.reserve(n + 1); }
  /// Adds an entry with a non-negative weight (not yet normalised).
  void Append(float weight) { cdf_.push_back(cdf_.back() + weight); }
  size_t Size() const { return cdf_.size() - 1; }
  /// Sum of the weights before normalisation.
  float Sum() const { return sum_; }
  /// Divides by the sum; returns the sum. A zero sum leaves the table unusable (IsValid false).
  float Normalize();
  bool IsValid() const { return sum_ > 0; }
  /// Probability of entry i.
  float Pmf(size_t i) const { return cdf_[i + 1] - cdf_[i]; }
  /// Index whose cdf interval contains u in [0,1); entries of zero weight are never chosen.
  size_t Sample(float u) const;
  /// As Sample, and rewrites u to a fresh uniform value in [0,1) for reuse.
  size_t SampleReuse(float& u) const;
  const std::vector<float>& Cdf() const { return cdf_; }
  /// The guide table and its cell count (empty and 0 up to kCountBelow entries): SIMD versions
  /// of Sample walk the same table, so they give the same answers.
  const std::vector<uint32_t>& Guide() const { return guide_; }
  float GuideScale() const { return guideScale_; }
  /// Up to this many entries Sample counts bounds instead of using a guide table.
  static constexpr size_t kCountBelow = 16;

 private:
  /// Guide cells per entry, at least (the cell count is a power of two).
  static constexpr size_t kGuideCellsPerEntry = 2;
  /// The guide cell of u: floor(u * cells), exact, clamped to [0, cells - 1] (NaN to 0).
  size_t CellOf(float u) const {
    const float x = u * guideScale_;
    return x >= 0.0f ? std::min(size_t(x), guide_.size() - 2) : 0;
  }
  /// std::upper_bound's answer (the reference every path of Sample equals).
  size_t UpperBoundIndex(float u) const;
  std::vector<float> cdf_;
  /// Guide table (Chen and Asau's cutpoints), made by Normalize for more than kCountBelow
  /// entries: guide_[k] is the smallest answer of a u in cell k (cells + 1 values, the last
  /// n - 1), so the answer for u lies in [guide_[k], guide_[k + 1]]: O(1) expected steps
  /// instead of log2 N dependent loads, and the same answer as the cdf inversion.
  std::vector<uint32_t> guide_;
  float guideScale_ = 0;  ///< the guide's cell count
  float sum_ = 0;
};

}  // namespace wf
