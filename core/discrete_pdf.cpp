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
  if (sum_ > 0 && n > 8) {
    guide_.resize(n);
    size_t i = 0;
    for (size_t k = 0; k < n; ++k) {
      const float u = float(double(k) / double(n));
      while (i + 1 < n && cdf_[i + 1] <= u) ++i;
      guide_[k] = uint32_t(i);
    }
  }
  return sum_;
}

size_t DiscretePdf::Sample(float u) const {
  // The entry i with cdf[i] <= u < cdf[i + 1] (std::upper_bound over cdf[1..], minus one):
  // zero-weight entries have an empty interval and are never returned.
  const size_t n = Size();
  if (!guide_.empty()) {
    const double k = std::min(std::max(double(u), 0.0) * double(n), double(n - 1));
    size_t i = guide_[size_t(k)];
    // The guide's float rounding can put its start one entry off either way: walk to the
    // answer (almost always zero or one step).
    while (i > 0 && cdf_[i] > u) --i;
    while (i + 1 < n && cdf_[i + 1] <= u) ++i;
    return i;
  }
  auto it = std::upper_bound(cdf_.begin() + 1, cdf_.end(), u);
  return std::min(size_t(it - cdf_.begin()) - 1, n - 1);
}

size_t DiscretePdf::SampleReuse(float& u) const {
  const size_t i = Sample(u);
  const float lo = cdf_[i], w = cdf_[i + 1] - cdf_[i];
  u = w > 0 ? std::min((u - lo) / w, 0x1.fffffep-1f) : 0.0f;
  return i;
}

}  // namespace wf
