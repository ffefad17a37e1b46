// The SVG line plot: axis ranges and ticks on linear and log scales, text escaping, and where
// the points of a series land in the document.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "tools/svg_plot.h"

namespace wf {
namespace {

const PlotAxis kLog{"", true, false};
const PlotAxis kLinear{"", false, false};

TEST(SvgPlot, LogRangeRoundsOutToOneTwoFive) {
  const AxisRange r = NiceAxisRange({0.003, 0.5, 2.11}, kLog);
  EXPECT_DOUBLE_EQ(r.lo, 0.002);
  EXPECT_DOUBLE_EQ(r.hi, 5.0);
  // Values already on the grid stay.
  const AxisRange e = NiceAxisRange({0.01, 10}, kLog);
  EXPECT_DOUBLE_EQ(e.lo, 0.01);
  EXPECT_DOUBLE_EQ(e.hi, 10.0);
}

TEST(SvgPlot, LogRangeSkipsValuesItCannotDraw) {
  const AxisRange r = NiceAxisRange({-1.0, 0.0, NAN, INFINITY, 0.6, 3.0}, kLog);
  EXPECT_DOUBLE_EQ(r.lo, 0.5);
  EXPECT_DOUBLE_EQ(r.hi, 5.0);
  EXPECT_THROW(NiceAxisRange({-1.0, 0.0}, kLog), Error);
  EXPECT_THROW(NiceAxisRange({}, kLinear), Error);
}

TEST(SvgPlot, SingleValueStillGivesARange) {
  const AxisRange l = NiceAxisRange({1.0}, kLog);
  EXPECT_LT(l.lo, l.hi);
  const AxisRange n = NiceAxisRange({3.0, 3.0}, kLinear);
  EXPECT_LT(n.lo, n.hi);
  EXPECT_LE(n.lo, 3.0);
  EXPECT_GE(n.hi, 3.0);
}

TEST(SvgPlot, LinearRangeWithZeroAndTicks) {
  const PlotAxis time{"", false, true};
  const AxisRange r = NiceAxisRange({0.3, 47}, time);
  EXPECT_DOUBLE_EQ(r.lo, 0.0);
  EXPECT_DOUBLE_EQ(r.hi, 50.0);
  const std::vector<double> ticks = AxisTicks(r, time, 5);
  ASSERT_EQ(ticks.size(), 6u);
  for (size_t i = 0; i < ticks.size(); ++i) EXPECT_DOUBLE_EQ(ticks[i], 10.0 * double(i));
  // A range that does not start at a multiple of the step, and exact zero where it crosses.
  const std::vector<double> mixed = AxisTicks({-0.3, 0.45}, kLinear, 6);
  ASSERT_EQ(mixed.size(), 4u);  // step 0.2 for about 6 ticks over 0.75
  EXPECT_DOUBLE_EQ(mixed.front(), -0.2);
  EXPECT_DOUBLE_EQ(mixed.back(), 0.4);
  bool zero = false;
  for (double t : mixed) zero |= (t == 0.0);
  EXPECT_TRUE(zero);
}

TEST(SvgPlot, LogTicksAreDecadesOrOneTwoFive) {
  const std::vector<double> wide = AxisTicks({1e-4, 1.0}, kLog);
  ASSERT_EQ(wide.size(), 5u);
  for (size_t i = 0; i < wide.size(); ++i) EXPECT_NEAR(std::log10(wide[i]), -4.0 + double(i), 1e-12);
  const std::vector<double> narrow = AxisTicks({0.2, 5.0}, kLog);
  const std::vector<double> expected = {0.2, 0.5, 1, 2, 5};
  ASSERT_EQ(narrow.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(narrow[i], expected[i], 1e-12);
}

TEST(SvgPlot, TickLabelsAndEscaping) {
  EXPECT_EQ(FormatTick(0.001), "0.001");
  EXPECT_EQ(FormatTick(1e-5), "1e-05");
  EXPECT_EQ(FormatTick(20), "20");
  EXPECT_EQ(FormatTick(0.1 + 0.2), "0.3");
  EXPECT_EQ(FormatTick(-0.0), "0");
  EXPECT_EQ(EscapeXml("a<b & 'c' > \"d\""), "a&lt;b &amp; &apos;c&apos; &gt; &quot;d&quot;");
}

// The polylines of a document: each a list of (x, y) pixel positions.
std::vector<std::vector<std::pair<double, double>>> Polylines(const std::string& svg) {
  std::vector<std::vector<std::pair<double, double>>> lines;
  const std::regex poly("<polyline[^>]*points='([^']*)'");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), poly); it != std::sregex_iterator(); ++it) {
    std::istringstream in((*it)[1].str());
    std::vector<std::pair<double, double>> pts;
    double x, y;
    char comma;
    while (in >> x >> comma >> y) pts.push_back({x, y});
    lines.push_back(pts);
  }
  return lines;
}

TEST(SvgPlot, PointsLandInsideThePlotInOrder) {
  LinePlot plot;
  plot.title = "error <vs> time";
  plot.x = {"time", true, false};
  plot.y = {"relMSE", true, false};
  plot.series.push_back({"path_mis", {0.01, 0.1, 1, 10}, {1, 0.1, 0.01, 0.001}, "", false});
  // A NaN breaks the second line in two; the non-positive x is left out as well.
  plot.series.push_back({"path_mats", {0.02, 0.2, 2, 20, 0}, {2, NAN, 0.02, 0.002, 1}, "", false});
  const std::string svg = RenderSvgPlot(plot);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("error &lt;vs&gt; time"), std::string::npos);
  EXPECT_NE(svg.find(">path_mis</text>"), std::string::npos);
  EXPECT_NE(svg.find(">path_mats</text>"), std::string::npos);

  const auto lines = Polylines(svg);
  ASSERT_EQ(lines.size(), 3u);  // one for the first series, two pieces of the second
  EXPECT_EQ(lines[0].size(), 4u);
  EXPECT_EQ(lines[1].size(), 1u);
  EXPECT_EQ(lines[2].size(), 2u);
  for (const auto& line : lines)
    for (const auto& [x, y] : line) {
      EXPECT_GE(x, 0);
      EXPECT_LE(x, plot.width);
      EXPECT_GE(y, 0);
      EXPECT_LE(y, plot.height);
    }
  // Time grows to the right, error falls downwards in pixels (y grows down): equal steps of a
  // decade are equal steps in pixels on log axes.
  const auto& a = lines[0];
  for (size_t i = 1; i < a.size(); ++i) {
    EXPECT_GT(a[i].first, a[i - 1].first);
    EXPECT_GT(a[i].second, a[i - 1].second);
    EXPECT_NEAR(a[i].first - a[i - 1].first, a[1].first - a[0].first, 0.2);
    EXPECT_NEAR(a[i].second - a[i - 1].second, a[1].second - a[0].second, 0.2);
  }
}

TEST(SvgPlot, RejectsBadSeries) {
  LinePlot plot;
  plot.series.push_back({"bad", {1, 2}, {1}, "", false});
  EXPECT_THROW(RenderSvgPlot(plot), Error);
  LinePlot empty;
  empty.y.log = true;
  empty.series.push_back({"zeros", {1, 2}, {0, 0}, "", false});
  EXPECT_THROW(RenderSvgPlot(empty), Error);
}

}  // namespace
}  // namespace wf
