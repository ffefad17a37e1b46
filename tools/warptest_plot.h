#pragma once
// The picture warptest writes: observed and expected histograms side by side on one colour
// scale, the standardised residual per cell, and the point set, with drawn text labels.

#include <string>
#include <vector>

#include "tools/analysis/chi2_test.h"
#include "core/image.h"
#include "core/vec.h"

namespace wf {

/// How histogram counts map to colour (the same map for observed and expected).
enum class PlotScale { kLinear, kSqrt, kLog };

struct WarpPlot {
  std::string title;  ///< first header line, e.g. "BECKMANN ALPHA=0.05 SAMPLES=1000000"
  const Chi2Result* result = nullptr;
  std::string note;          ///< optional third header line (a hint), may be empty
  std::string xAxis, yAxis;  ///< what the table columns and rows measure, with their ranges
  /// Points to draw, normalised to the panel: x in [0,1] to the right, y in [0,1] upwards.
  std::vector<Vec2> points;
  PlotScale scale = PlotScale::kLinear;
};

/// Renders the plot (linear RGB, for WritePng). Row 0 of the tables is drawn at the bottom.
Image RenderWarpPlot(const WarpPlot& plot);

}  // namespace wf
