#pragma once
// Cells whose noise is below float rounding: directly seen emitters (every sample returns the
// same radiance), the black of an empty background. Their variance is zero or a few ulps², so a
// t statistic there divides a rounding difference by nothing and reads as an infinite z. They
// are judged apart, by a bound on rounding, never by a z.
//
// The bound: two renders of a constant value differ only by how their sums were rounded. Our
// film sums in double and stores float: the stored value is within 1 ulp (2^-24 relative) of the
// exact mean, and block means add one more float rounding. A renderer summing in float (Nori's
// film; ours with --film-float) adds about sqrt(N) 2^-24 relative for N weighted samples per
// pixel: Nori's 256-spp veach reference sits 1.8e-6 from ours on the lights (15 ulps). The
// bound, 1e-5 relative (168 ulps), covers float sums of up to 10^4-10^5 terms, and is still
// 100x below the smallest change of an emitter anyone would make on purpose.

#include <cstdint>
#include <vector>

#include "tools/analysis/pixel_statistics.h"

namespace wf {

/// Relative difference that float rounding alone can put between two values of a deterministic
/// cell.
inline constexpr double kRoundingBound = 1e-5;

/// The rounding allowance of a cell whose values are a and b: kRoundingBound max(|a|, |b|),
/// plus the smallest normal float (for values at or near 0).
double RoundingAllowance(double a, double b);

/// The zero-variance cells of a comparison, and how they fared.
struct ZeroVarianceCells {
  /// Per cell and channel (index 3 * cell + channel): nonzero when the cell's standard error
  /// sqrt(v_test + v_reference) is at most its RoundingAllowance (luminance: channel 0 only);
  /// 1 when its means agree within the bound, 2 when they differ beyond it.
  std::vector<uint8_t> mask;
  int count = 0;   ///< cells and channels in the mask
  int failed = 0;  ///< of them, those with |m_t - m_r| > RoundingAllowance + 4 standard errors
  /// The failed cell with the largest relative difference (valid when failed > 0).
  int worstX = 0, worstY = 0, worstChannel = 0;
  double worstTest = 0, worstReference = 0;
  /// |m_t - m_r| / max(|m_t|, |m_r|) of that cell.
  double worstRelative = 0;
};

/// Finds and judges the zero-variance cells of two estimates (unpooled: a neighbour's variance
/// must not hide that a cell is exact). A cell passes when its means differ by at most the
/// rounding allowance plus 4 of its (sub-rounding) standard errors. Non-finite cells are not
/// zero-variance cells. Throws wf::Error when the estimates cannot be compared.
ZeroVarianceCells FindZeroVarianceCells(const PixelEstimate& test, const PixelEstimate& reference);

}  // namespace wf
