#pragma once
// Line plots written directly as SVG text (no plotting library): axes with "nice" ticks on a
// linear or log10 scale, grid lines, one polyline with markers per series, and a legend.
// Used by the convergence tool for error-versus-time curves.

#include <string>
#include <vector>

namespace wf {

/// One line of the plot: the points (x[i], y[i]) in data units, joined in order. Points that
/// cannot be drawn (not finite, or <= 0 on a log axis) are left out and break the line.
struct PlotSeries {
  std::string name;          ///< legend entry (empty: not in the legend)
  std::vector<double> x, y;  ///< same length
  std::string colour;        ///< SVG colour; empty: the next colour of the palette
  bool dashed = false;       ///< a guide line (e.g. a slope) rather than data: no markers
};

/// One axis: its label and scale.
struct PlotAxis {
  std::string label;
  bool log = false;          ///< log10 scale (ticks at 1, 2, 5 x 10^k or at decades)
  bool includeZero = false;  ///< linear scale: start the range at 0 (e.g. time)
};

/// A whole plot, `width` x `height` SVG user units (pixels).
struct LinePlot {
  std::string title;
  PlotAxis x, y;
  std::vector<PlotSeries> series;
  int width = 640, height = 400;
};

/// The range an axis shows, in data units.
struct AxisRange {
  double lo = 0, hi = 1;
};

/// The range over `values` (ignoring those not drawable on the scale), widened to round numbers:
/// 1, 2, 5 x 10^k on a log axis, multiples of the tick step on a linear one. Throws wf::Error
/// when no value is drawable.
AxisRange NiceAxisRange(const std::vector<double>& values, const PlotAxis& axis);

/// Tick positions within [lo, hi]: about `target` multiples of 1, 2 or 5 x 10^k on a linear
/// axis; on a log axis the decades, plus 2 and 5 x 10^k when the range spans under 2.5 decades.
std::vector<double> AxisTicks(const AxisRange& range, const PlotAxis& axis, int target = 6);

/// Short tick label: "0.5", "20", "1e-05".
std::string FormatTick(double v);

/// `text` with &, <, >, " and ' replaced by XML entities.
std::string EscapeXml(const std::string& text);

/// The SVG document of the plot. Throws wf::Error when no series has a drawable point or a
/// series' x and y differ in length.
std::string RenderSvgPlot(const LinePlot& plot);

}  // namespace wf
