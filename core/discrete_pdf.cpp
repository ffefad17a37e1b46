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
  return sum_;
}

size_t DiscretePdf::Sample(float u) const {
  // First entry whose upper cdf bound exceeds u: zero-weight entries have an empty interval
  // and can never be returned.
  auto it = std::upper_bound(cdf_.begin() + 1, cdf_.end(), u);
  size_t i = size_t(it - cdf_.begin()) - 1;
  return std::min(i, Size() - 1);
}

size_t DiscretePdf::SampleReuse(float& u) const {
  const size_t i = Sample(u);
  const float lo = cdf_[i], w = cdf_[i + 1] - cdf_[i];
  u = w > 0 ? std::min((u - lo) / w, 0x1.fffffep-1f) : 0.0f;
  return i;
}

}  // namespace wf
