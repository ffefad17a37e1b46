#include "core/discrete_pdf.h"

#include <algorithm>

namespace wf {

float DiscretePdf::Normalize() {
  sum_ = cdf_.back();
  if (sum_ > 0) {
    const float inv = 1.0f / sum_;
    for (size_t i = 1; i < cdf_.size(); ++i) cdf_[i] *= inv;
    cdf_.back() = 1.0f;
  }
  guide_.clear();
  const size_t n = Size();
  if (sum_ > 0 && n > kCountBelow) {
    // guide_[k] = the smallest answer of a u in cell k, i.e. the answer for u = k / cells,
    // which is exact in float as cells is a power of two (so is u * cells in CellOf).
    size_t cells = 1;
    while (cells < kGuideCellsPerEntry * n) cells *= 2;
    guide_.resize(cells + 1);
    guideScale_ = float(cells);
    for (size_t k = 0; k < cells; ++k) guide_[k] = uint32_t(UpperBoundIndex(float(k) / guideScale_));
    guide_[cells] = uint32_t(n - 1);  // the end of the last cell's range
  }
  return sum_;
}

size_t DiscretePdf::UpperBoundIndex(float u) const {
  auto it = std::upper_bound(cdf_.begin() + 1, cdf_.end(), u);
  return std::min(size_t(it - cdf_.begin()) - 1, Size() - 1);
}

size_t DiscretePdf::Sample(float u) const {
  // The entry i with cdf[i] <= u < cdf[i + 1] (std::upper_bound over cdf[1..], minus one):
  // zero-weight entries have an empty interval and are never returned.
  const size_t n = Size();
  if (n <= kCountBelow) {
    // Few entries: count the interior bounds at or below u (the cdf is non-decreasing, so the
    // count is upper_bound's answer, clamped to n - 1). No branch depends on u: a binary
    // search over a light's two triangles mispredicted every other sample.
    size_t i = 0;
    for (size_t k = 1; k < n; ++k) i += !(u < cdf_[k]);
    return i;
  }
  if (guide_.empty()) return UpperBoundIndex(u);  // not normalised
  // The answer lies in [guide[k], guide[k + 1]]. Three branchless steps cover almost every
  // cell; without branches on u, the loads of successive entries overlap instead of waiting
  // for a mispredicted walk. A longer range (many tiny entries in one cell) finishes by search.
  const size_t k = CellOf(u);
  size_t i = guide_[k];
  const size_t hi = guide_[k + 1];
  for (int step = 0; step < 3; ++step) i += (i < hi) & !(u < cdf_[i + 1]);
  if (i < hi && !(u < cdf_[i + 1])) {
    auto it = std::upper_bound(cdf_.begin() + ptrdiff_t(i) + 1, cdf_.begin() + ptrdiff_t(hi) + 1, u);
    i = size_t(it - cdf_.begin()) - 1;
  }
  return i;
}

size_t DiscretePdf::SampleReuse(float& u) const {
  const size_t i = Sample(u);
  const float lo = cdf_[i], w = cdf_[i + 1] - cdf_[i];
  u = w > 0 ? std::min((u - lo) / w, 0x1.fffffep-1f) : 0.0f;
  return i;
}

}  // namespace wf
