#include "tools/svg_plot.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"

namespace wf {
namespace {

// Okabe-Ito colours: distinguishable with the common colour-vision deficiencies.
constexpr std::array<const char*, 7> kPalette = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                 "#E69F00", "#56B4E9", "#000000"};
constexpr double kEps = 1e-9;  // relative slack when comparing tick positions with range ends

bool Drawable(double v, const PlotAxis& axis) { return std::isfinite(v) && (!axis.log || v > 0); }

// The smallest of 1, 2, 5, 10 x 10^k that is >= raw (raw > 0): a tick step.
double NiceStep(double raw) {
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw * (1 - kEps)) return m * p;
  return 10 * p;
}

// The largest 1, 2, 5 x 10^k <= v (v > 0).
double Floor125(double v) {
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= v * (1 + kEps)) return m * p;
  return p / 2;  // only reached by rounding of log10 just below a power of ten
}

// The smallest 1, 2, 5 x 10^k >= v (v > 0).
double Ceil125(double v) {
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= v * (1 - kEps)) return m * p;
  return 20 * p;
}

// Where a data value lands along an axis, as a fraction of its length (0 at lo, 1 at hi).
double Fraction(double v, const AxisRange& r, const PlotAxis& axis) {
  if (axis.log) return (std::log10(v) - std::log10(r.lo)) / (std::log10(r.hi) - std::log10(r.lo));
  return (v - r.lo) / (r.hi - r.lo);
}

// The pixel frame of the plot area and the data ranges it shows.
struct Frame {
  double left, top, right, bottom;
  AxisRange xr, yr;
  const LinePlot* plot;
  double X(double v) const { return left + Fraction(v, xr, plot->x) * (right - left); }
  double Y(double v) const { return bottom - Fraction(v, yr, plot->y) * (bottom - top); }
};

void AppendGridAndTicks(std::string& svg, const Frame& f) {
  for (double t : AxisTicks(f.xr, f.plot->x)) {
    const double x = f.X(t);
    svg += fmt::format("<line x1='{:.1f}' y1='{:.1f}' x2='{:.1f}' y2='{:.1f}' class='grid'/>\n", x, f.top, x, f.bottom);
    svg += fmt::format("<text x='{:.1f}' y='{:.1f}' text-anchor='middle'>{}</text>\n", x, f.bottom + 16,
                       EscapeXml(FormatTick(t)));
  }
  for (double t : AxisTicks(f.yr, f.plot->y)) {
    const double y = f.Y(t);
    svg += fmt::format("<line x1='{:.1f}' y1='{:.1f}' x2='{:.1f}' y2='{:.1f}' class='grid'/>\n", f.left, y, f.right, y);
    svg += fmt::format("<text x='{:.1f}' y='{:.1f}' text-anchor='end'>{}</text>\n", f.left - 6, y + 4,
                       EscapeXml(FormatTick(t)));
  }
}

// One series: polylines between the drawable points (a gap where a point is not), markers.
void AppendSeries(std::string& svg, const Frame& f, const PlotSeries& s, const std::string& colour) {
  const std::string dash = s.dashed ? " stroke-dasharray='6 4'" : "";
  std::string points, markers;
  auto flush = [&] {
    if (!points.empty())
      svg += fmt::format("<polyline fill='none' stroke='{}' stroke-width='{}'{} points='{}'/>\n", colour,
                         s.dashed ? 1.2 : 1.8, dash, points);
    points.clear();
  };
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (!Drawable(s.x[i], f.plot->x) || !Drawable(s.y[i], f.plot->y)) {
      flush();
      continue;
    }
    points += fmt::format("{}{:.1f},{:.1f}", points.empty() ? "" : " ", f.X(s.x[i]), f.Y(s.y[i]));
    if (!s.dashed) markers += fmt::format("<circle cx='{:.1f}' cy='{:.1f}' r='2.6'/>", f.X(s.x[i]), f.Y(s.y[i]));
  }
  flush();
  if (!markers.empty()) svg += fmt::format("<g fill='{}'>{}</g>\n", colour, markers);
}

// The legend in the top right corner of the plot area, where error curves (falling to the
// right) leave room.
void AppendLegend(std::string& svg, const Frame& f, const std::vector<std::string>& colours) {
  size_t entries = 0, longest = 0;
  for (const PlotSeries& s : f.plot->series)
    if (!s.name.empty()) ++entries, longest = std::max(longest, s.name.size());
  if (entries == 0) return;
  const double w = 38 + 7.0 * double(longest), h = 8 + 18.0 * double(entries);
  const double x = f.right - w - 8, y = f.top + 8;
  svg += fmt::format("<rect x='{:.1f}' y='{:.1f}' width='{:.1f}' height='{:.1f}' fill='white' fill-opacity='0.9' "
                     "stroke='#999'/>\n", x, y, w, h);
  double row = y + 16;
  for (size_t i = 0; i < f.plot->series.size(); ++i) {
    const PlotSeries& s = f.plot->series[i];
    if (s.name.empty()) continue;
    svg += fmt::format("<line x1='{:.1f}' y1='{:.1f}' x2='{:.1f}' y2='{:.1f}' stroke='{}' stroke-width='2'{}/>\n",
                       x + 6, row - 4, x + 28, row - 4, colours[i], s.dashed ? " stroke-dasharray='6 4'" : "");
    svg += fmt::format("<text x='{:.1f}' y='{:.1f}'>{}</text>\n", x + 34, row, EscapeXml(s.name));
    row += 18;
  }
}

}  // namespace

AxisRange NiceAxisRange(const std::vector<double>& values, const PlotAxis& axis) {
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values)
    if (Drawable(v, axis)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(lo <= hi)) throw Error(fmt::format("plot axis '{}': no value to draw", axis.label));
  if (axis.log) {
    AxisRange r{Floor125(lo), Ceil125(hi)};
    if (r.hi <= r.lo * (1 + kEps)) r.hi = Ceil125(r.lo * 1.5);  // one value: show the step above it
    return r;
  }
  if (axis.includeZero) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
  if (hi - lo <= std::abs(hi) * kEps) hi = lo + (lo != 0 ? std::abs(lo) : 1.0);
  const double step = NiceStep((hi - lo) / 6);
  return {std::floor(lo / step + kEps) * step, std::ceil(hi / step - kEps) * step};
}

std::vector<double> AxisTicks(const AxisRange& range, const PlotAxis& axis, int target) {
  std::vector<double> ticks;
  if (axis.log) {
    const bool fine = std::log10(range.hi / range.lo) < 2.5;
    const int k0 = int(std::floor(std::log10(range.lo))), k1 = int(std::ceil(std::log10(range.hi)));
    for (int k = k0; k <= k1; ++k)
      for (double m : {1.0, 2.0, 5.0}) {
        const double v = m * std::pow(10.0, k);
        if ((m == 1.0 || fine) && v >= range.lo * (1 - kEps) && v <= range.hi * (1 + kEps)) ticks.push_back(v);
      }
    return ticks;
  }
  const double step = NiceStep((range.hi - range.lo) / std::max(1, target));
  for (double i = std::ceil(range.lo / step - kEps); i * step <= range.hi + step * kEps; i += 1)
    ticks.push_back(std::abs(i) < 0.5 ? 0.0 : i * step);  // exact 0, not 1e-17
  return ticks;
}

std::string FormatTick(double v) { return v == 0 ? "0" : fmt::format("{:g}", v); }

std::string EscapeXml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string RenderSvgPlot(const LinePlot& plot) {
  std::vector<double> xs, ys;
  for (const PlotSeries& s : plot.series) {
    if (s.x.size() != s.y.size())
      throw Error(fmt::format("plot series '{}': {} x values but {} y values", s.name, s.x.size(), s.y.size()));
    for (size_t i = 0; i < s.x.size(); ++i)
      if (Drawable(s.x[i], plot.x) && Drawable(s.y[i], plot.y)) xs.push_back(s.x[i]), ys.push_back(s.y[i]);
  }
  if (xs.empty()) throw Error(fmt::format("plot '{}': no point to draw", plot.title));
  const double top = plot.title.empty() ? 14 : 34;
  const Frame f{74, top, double(plot.width) - 16, double(plot.height) - 46, NiceAxisRange(xs, plot.x),
                NiceAxisRange(ys, plot.y), &plot};

  std::string svg = fmt::format(
      "<svg xmlns='http://www.w3.org/2000/svg' width='{0}' height='{1}' viewBox='0 0 {0} {1}'>\n"
      "<style>text{{font-family:Helvetica,Arial,sans-serif;font-size:12px;fill:#222}}"
      ".grid{{stroke:#e3e3e3;stroke-width:1}}</style>\n"
      "<rect width='100%' height='100%' fill='white'/>\n"
      "<clipPath id='plot-area'><rect x='{2:.1f}' y='{3:.1f}' width='{4:.1f}' height='{5:.1f}'/></clipPath>\n",
      plot.width, plot.height, f.left, f.top, f.right - f.left, f.bottom - f.top);
  if (!plot.title.empty())
    svg += fmt::format("<text x='{:.1f}' y='22' text-anchor='middle' style='font-size:14px;font-weight:bold'>{}</text>\n",
                       (f.left + f.right) / 2, EscapeXml(plot.title));
  AppendGridAndTicks(svg, f);
  // Series colours: given, or the palette in order of the series that take one.
  std::vector<std::string> colours;
  size_t next = 0;
  for (const PlotSeries& s : plot.series)
    colours.push_back(!s.colour.empty() ? s.colour : kPalette[next++ % kPalette.size()]);
  svg += "<g clip-path='url(#plot-area)'>\n";
  for (size_t i = 0; i < plot.series.size(); ++i) AppendSeries(svg, f, plot.series[i], colours[i]);
  svg += "</g>\n";
  svg += fmt::format("<rect x='{:.1f}' y='{:.1f}' width='{:.1f}' height='{:.1f}' fill='none' stroke='#444'/>\n",
                     f.left, f.top, f.right - f.left, f.bottom - f.top);
  AppendLegend(svg, f, colours);
  svg += fmt::format("<text x='{:.1f}' y='{:.1f}' text-anchor='middle'>{}</text>\n", (f.left + f.right) / 2,
                     double(plot.height) - 10, EscapeXml(plot.x.label));
  svg += fmt::format("<text transform='translate(16 {:.1f}) rotate(-90)' text-anchor='middle'>{}</text>\n",
                     (f.top + f.bottom) / 2, EscapeXml(plot.y.label));
  return svg + "</svg>\n";
}

}  // namespace wf
