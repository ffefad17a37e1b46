#include "tools/analysis/image_comparison.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tools/analysis/heatmap.h"
#include "tools/analysis/t_test.h"

namespace wf {
namespace {

const char* ChannelName(int c, bool luminance) { return luminance ? "Y" : c == 0 ? "r" : c == 1 ? "g" : "b"; }

std::string WindowText(const CellSum& s, const char* cell) {
  return fmt::format("{}x{} {}s at ({}, {})", s.rect.Width(), s.rect.Height(), cell, s.rect.x0, s.rect.y0);
}

std::string ZeroVarianceFailure(const ZeroVarianceCells& z, const char* cell, bool luminance) {
  return fmt::format("zero-variance {} ({}, {}) {} differs by {:.3g} relative ({:.7g} vs {:.7g}), beyond float "
                     "rounding ({:g}); {} of {} such cells differ, counted as failed cells",
                     cell, z.worstX, z.worstY, ChannelName(z.worstChannel, luminance), z.worstRelative, z.worstTest,
                     z.worstReference, kRoundingBound, z.failed, z.count);
}

}  // namespace

ImageComparison CompareEstimates(const PixelEstimate& test, const PixelEstimate& reference,
                                 const ComparisonOptions& options) {
  ImageComparison c;
  c.luminance = test.luminance;
  c.zeroVariance = FindZeroVarianceCells(test, reference);
  // Each of the three statistical checks at a third of alpha; the per-cell test alone gets all
  // of it when the sums cannot run.
  ImageWideOptions wide;
  wide.reach = NoiseReach(options.block);
  wide.poolRadius = options.poolRadius;
  wide.alphaWhole = wide.alphaWindows = SidakSignificance(options.alpha, 3);
  c.imageWide = ImageWideTest(test, reference, c.zeroVariance.mask, wide);
  c.statisticalChecks = c.imageWide.available ? 3 : 1;
  c.checkAlpha = SidakSignificance(options.alpha, c.statisticalChecks);
  c.cells = PerPixelTest(PoolVariance(test, options.poolRadius), PoolVariance(reference, options.poolRadius),
                         {c.checkAlpha, options.passFraction}, &c.zeroVariance.mask);
  const char* cell = options.block > 1 ? "block" : "pixel";
  const PixelTestResult& r = c.cells;
  if (!r.pass)
    c.failed.push_back(fmt::format("per cell ({} of {} pass, {:.2f}% < {:.2f}%{})", r.passed, r.cells,
                                   100.0 * r.passFraction, 100.0 * options.passFraction,
                                   c.zeroVariance.failed ? "; " + ZeroVarianceFailure(c.zeroVariance, cell, test.luminance)
                                                         : std::string()));
  if (!c.imageWide.wholePass)
    c.failed.push_back(fmt::format("whole image (z = {:+.2f}, beyond {:.2f})", c.imageWide.whole.z,
                                   c.imageWide.wholeCriticalZ));
  if (!c.imageWide.windowsPass)
    c.failed.push_back(fmt::format("windows ({} z = {:+.2f}, beyond {:.2f})", WindowText(c.imageWide.worstWindow, cell),
                                   c.imageWide.worstWindow.z, c.imageWide.windowCriticalZ));
  if (r.nonFinite > 0) c.failed.push_back(fmt::format("{} {}s hold NaN or infinite values", r.nonFinite, cell));
  c.pass = c.failed.empty();
  return c;
}

std::vector<std::string> DescribeComparison(const ImageComparison& c, int block) {
  const char* cell = block > 1 ? "block" : "pixel";
  const PixelTestResult& r = c.cells;
  const ImageWideResult& w = c.imageWide;
  std::vector<std::string> lines;
  lines.push_back(
      c.statisticalChecks == 3
          ? fmt::format("checks: per cell, whole image and windows, each at {:.3g} (Sidak for {:.3g} overall); "
                        "zero-variance cells against float rounding",
                        c.checkAlpha, 1 - std::pow(1 - c.checkAlpha, 3))
          : fmt::format("checks: per cell at {:.3g} (the image-wide test is unavailable: {}); zero-variance cells "
                        "against float rounding",
                        c.checkAlpha, w.unavailable));
  lines.push_back(fmt::format("per cell: passed {} of {} ({:.2f}%), each at |z| <= {:.2f}; worst {} ({}, {}): z = {:+.2f}",
                              r.passed, r.cells, 100.0 * r.passFraction, r.criticalZ, cell, r.worstX, r.worstY,
                              r.worstZ));
  if (w.available) {
    lines.push_back(fmt::format("whole image: z = {:+.2f}, fails beyond |z| {:.2f} ({} cells, {:.0f} dof)", w.whole.z,
                                w.wholeCriticalZ, w.whole.cells, w.whole.dof));
    if (w.windows > 0)
      lines.push_back(fmt::format("windows: {}, each at |z| <= {:.2f}; worst {}: z = {:+.2f} ({:.0f} dof)", w.windows,
                                  w.windowCriticalZ, WindowText(w.worstWindow, cell), w.worstWindow.z,
                                  w.worstWindow.dof));
  }
  const ZeroVarianceCells& z = c.zeroVariance;
  lines.push_back(z.failed ? fmt::format("zero variance: {} cells with noise below float rounding; {}", z.count,
                                         ZeroVarianceFailure(z, cell, c.luminance))
                           : fmt::format("zero variance: {} cells with noise below float rounding, all within {:g} "
                                         "relative",
                                         z.count, kRoundingBound));
  if (r.nonFinite) lines.push_back(fmt::format("non-finite: {} {}s", r.nonFinite, cell));
  std::string verdict = c.pass ? "PASS" : "FAIL: ";
  for (size_t i = 0; i < c.failed.size(); ++i) verdict += (i ? "; " : "") + c.failed[i];
  lines.push_back(verdict);
  return lines;
}

Image ComparisonHeatmap(const ImageComparison& c, int block, int width, int height) {
  std::vector<float> z = c.cells.z;
  for (size_t i = 0; i < z.size(); ++i)
    for (int ch = 0; ch < 3; ++ch)
      if (c.zeroVariance.mask[3 * i + size_t(ch)] == 2) z[i] = NAN;
  const std::vector<float> px = ExpandBlocks(z, block, width, height);
  HeatmapScale scale = MakeSymmetricScale(2 * c.cells.criticalZ, c.cells.criticalZ);
  scale.clippedAbove = std::any_of(px.begin(), px.end(), [&](float v) { return v > scale.high; });
  scale.clippedBelow = std::any_of(px.begin(), px.end(), [&](float v) { return v < scale.low; });
  return RenderHeatmap(px, width, height, scale, Colormap::kDiverging, HeatmapMagnification(height));
}

std::string ComparisonSummary(const ImageComparison& c) {
  const PixelTestResult& r = c.cells;
  std::string s = fmt::format("cells {} of {} pass, worst ({}, {}) z {:+.2f}", r.passed, r.cells, r.worstX, r.worstY,
                              r.worstZ);
  if (c.imageWide.available)
    s += fmt::format("; whole image z {:+.2f} (limit {:.2f}); worst of {} windows z {:+.2f} (limit {:.2f})",
                     c.imageWide.whole.z, c.imageWide.wholeCriticalZ, c.imageWide.windows, c.imageWide.worstWindow.z,
                     c.imageWide.windowCriticalZ);
  s += fmt::format("; zero-variance {} ({} differ)", c.zeroVariance.count, c.zeroVariance.failed);
  s += c.pass ? "; PASS" : "; FAIL: ";
  for (size_t i = 0; i < c.failed.size(); ++i) s += (i ? " / " : "") + c.failed[i];
  return s;
}

}  // namespace wf
