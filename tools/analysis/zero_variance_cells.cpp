#include "tools/analysis/zero_variance_cells.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wf {

double RoundingAllowance(double a, double b) {
  return kRoundingBound * std::max(std::fabs(a), std::fabs(b)) + double(std::numeric_limits<float>::min());
}

ZeroVarianceCells FindZeroVarianceCells(const PixelEstimate& test, const PixelEstimate& reference) {
  CheckComparable(test, reference);
  const Image &mt = test.mean, &mr = reference.mean;
  const int channels = test.luminance ? 1 : 3;
  ZeroVarianceCells z;
  z.mask.assign(3 * mt.PixelCount(), 0);
  for (size_t i = 0; i < mt.PixelCount(); ++i)
    for (int c = 0; c < channels; ++c) {
      const size_t j = 3 * i + size_t(c);
      const double a = mt.Data()[j], b = mr.Data()[j];
      const double v = double(std::max(0.0f, test.variance.Data()[j])) + std::max(0.0f, reference.variance.Data()[j]);
      if (!std::isfinite(a - b) || !std::isfinite(v)) continue;
      const double allowance = RoundingAllowance(a, b), se = std::sqrt(v);
      if (se > allowance) continue;
      z.mask[j] = 1;
      ++z.count;
      if (std::fabs(a - b) <= allowance + 4 * se) continue;
      z.mask[j] = 2;
      ++z.failed;
      const double relative = std::fabs(a - b) / std::max(std::fabs(a), std::fabs(b));
      if (relative > z.worstRelative) {
        z.worstRelative = relative;
        z.worstX = int(i % size_t(mt.Width()));
        z.worstY = int(i / size_t(mt.Width()));
        z.worstChannel = c;
        z.worstTest = a;
        z.worstReference = b;
      }
    }
  return z;
}

}  // namespace wf
