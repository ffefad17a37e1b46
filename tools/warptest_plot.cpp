#include "tools/warptest_plot.h"

#include "tools/bitmap_font.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

namespace wf {
namespace {

constexpr int kTextScale = 2;                 // font pixels per glyph pixel
constexpr int kCharWidth = 6 * kTextScale;    // 5 columns + 1 of spacing
constexpr int kLineHeight = 10 * kTextScale;  // 7 rows + 3 of spacing

// Colours are chosen in sRGB (what the eye sees in the PNG) and stored linear.
Color3 Srgb(int r, int g, int b) {
  return {SrgbToLinear(r / 255.0f), SrgbToLinear(g / 255.0f), SrgbToLinear(b / 255.0f)};
}
Color3 Lerp(Color3 a, Color3 b, float t) { return a * (1 - t) + b * t; }

const Color3 kBackground = Srgb(24, 24, 28), kText = Srgb(230, 230, 230);
const Color3 kFrame = Srgb(110, 110, 110), kOutside = Srgb(48, 48, 52);
const Color3 kImpossible = Srgb(255, 0, 255), kPointColour = Srgb(255, 230, 120);

// Sequential map (an inferno-like ramp through five sRGB stops) for counts in [0,1].
Color3 CountColour(float t) {
  static const std::array<Color3, 5> stops = {Srgb(0, 0, 4), Srgb(87, 16, 110), Srgb(188, 55, 84),
                                              Srgb(249, 142, 9), Srgb(252, 255, 164)};
  t = std::clamp(t, 0.0f, 1.0f) * 4;
  const int i = std::min(int(t), 3);
  return Lerp(stops[i], stops[i + 1], t - float(i));
}
// Diverging blue-white-red map for residuals in [-1, 1].
Color3 ResidualColour(float t) {
  t = std::clamp(t, -1.0f, 1.0f);
  return t < 0 ? Lerp(Srgb(247, 247, 247), Srgb(33, 102, 172), -t)
               : Lerp(Srgb(247, 247, 247), Srgb(178, 24, 43), t);
}

void FillRect(Image& img, int x0, int y0, int w, int h, Color3 c) {
  for (int y = std::max(0, y0); y < std::min(img.Height(), y0 + h); ++y)
    for (int x = std::max(0, x0); x < std::min(img.Width(), x0 + w); ++x) img.Set(x, y, c);
}
void Frame(Image& img, int x0, int y0, int w, int h) {
  FillRect(img, x0 - 1, y0 - 1, w + 2, 1, kFrame);
  FillRect(img, x0 - 1, y0 + h, w + 2, 1, kFrame);
  FillRect(img, x0 - 1, y0, 1, h, kFrame);
  FillRect(img, x0 + w, y0, 1, h, kFrame);
}

// Labels in the shared 5x7 bitmap font (tools/bitmap_font.h).
int TextWidth(const std::string& s) { return BitmapTextWidth(s, kTextScale); }
void DrawText(Image& img, int x, int y, const std::string& s, Color3 c) { DrawBitmapText(img, x, y, s, c, kTextScale); }

float ScaleCount(double v, double max, PlotScale s) {
  if (!(max > 0)) return 0;
  switch (s) {
    case PlotScale::kSqrt: return float(std::sqrt(std::max(v, 0.0) / max));
    case PlotScale::kLog: return float(std::log1p(std::max(v, 0.0)) / std::log1p(max));
    default: return float(v / max);
  }
}

}  // namespace

Image RenderWarpPlot(const WarpPlot& plot) {
  const Chi2Result& r = *plot.result;
  const int rows = r.rows, cols = r.cols;
  // Cells as large as fits 360 pixels across; square cells.
  const int cell = std::max(2, 360 / std::max(rows, cols));
  const int panelW = cols * cell, panelH = rows * cell;
  const int margin = 20, gap = 28;
  const std::string verdict = r.summary;
  const int contentW =
      std::max({3 * panelW + 2 * gap, TextWidth(plot.title), TextWidth(verdict),
                TextWidth(plot.note), TextWidth(plot.xAxis), TextWidth(plot.yAxis)});
  const int headerH = 3 * kLineHeight;
  const int panelTop = margin + headerH + 8 + kLineHeight;  // a label line above the panels
  const int barTop = panelTop + panelH + 12;
  const int axisTop = barTop + 14 + kLineHeight + 6;
  const int pointsTop = axisTop + 2 * kLineHeight + kLineHeight + 6;
  Image img(contentW + 2 * margin, pointsTop + panelH + margin, kBackground);

  // Header: what was tested and the verdict in green or red.
  DrawText(img, margin, margin, plot.title, kText);
  DrawText(img, margin, margin + kLineHeight, verdict,
           r.pass ? Srgb(90, 220, 110) : Srgb(255, 90, 90));
  DrawText(img, margin, margin + 2 * kLineHeight, plot.note, Srgb(255, 200, 90));

  // The three panels: observed, expected (same scale), residual (O - E) / sqrt(E).
  double maxCount = 0;
  for (size_t i = 0; i < size_t(rows) * cols; ++i)
    maxCount = std::max({maxCount, r.observed[i], r.expected[i]});
  const int x0 = margin, x1 = margin + panelW + gap, x2 = margin + 2 * (panelW + gap);
  DrawText(img, x0, panelTop - kLineHeight, "OBSERVED", kText);
  DrawText(img, x1, panelTop - kLineHeight, "EXPECTED", kText);
  DrawText(img, x2, panelTop - kLineHeight, "RESIDUAL (O-E)/SQRT(E)", kText);
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < cols; ++col) {
      const size_t i = size_t(row) * cols + col;
      const double o = r.observed[i], e = r.expected[i];
      const int y = panelTop + (rows - 1 - row) * cell, dx = col * cell;
      const bool outside = !(e > 0);
      FillRect(img, x0 + dx, y, cell, cell,
               outside && o == 0 ? kOutside : CountColour(ScaleCount(o, maxCount, plot.scale)));
      FillRect(img, x1 + dx, y, cell, cell,
               outside ? kOutside : CountColour(ScaleCount(e, maxCount, plot.scale)));
      // Samples where the pdf is 0 are the worst kind of error: magenta, whatever the scale.
      const Color3 res = outside ? (o > 0 ? kImpossible : kOutside)
                                 : ResidualColour(float((o - e) / std::sqrt(e) / 4.0));
      FillRect(img, x2 + dx, y, cell, cell, res);
    }
  for (int x : {x0, x1, x2}) Frame(img, x, panelTop, panelW, panelH);

  // Colour bars with their ranges.
  const int countBarW = 2 * panelW + gap;
  for (int x = 0; x < countBarW; ++x)
    FillRect(img, x0 + x, barTop, 1, 12, CountColour(float(x) / float(countBarW - 1)));
  for (int x = 0; x < panelW; ++x)
    FillRect(img, x2 + x, barTop, 1, 12, ResidualColour(2.0f * float(x) / float(panelW - 1) - 1));
  const char* scaleName = plot.scale == PlotScale::kSqrt  ? "SQRT"
                          : plot.scale == PlotScale::kLog ? "LOG"
                                                          : "LINEAR";
  const std::string maxLabel = fmt::format("{} SCALE, MAX {:.0f}", scaleName, maxCount);
  DrawText(img, x0, barTop + 18, "0", kText);
  DrawText(img, x0 + countBarW - TextWidth(maxLabel), barTop + 18, maxLabel, kText);
  DrawText(img, x2, barTop + 18, "-4", kText);
  DrawText(img, x2 + panelW / 2 - kCharWidth / 2, barTop + 18, "0", kText);
  DrawText(img, x2 + panelW - TextWidth("+4"), barTop + 18, "+4", kText);

  // Axes, and a key for the grey and magenta cells.
  DrawText(img, margin, axisTop, plot.xAxis, kText);
  DrawText(img, margin, axisTop + kLineHeight, plot.yAxis, kText);
  DrawText(img, x2, axisTop, "GREY: PDF 0", kText);
  DrawText(img, x2, axisTop + kLineHeight, "MAGENTA: SAMPLES WHERE PDF 0", kImpossible);

  // The point set, in the same coordinates as the tables.
  DrawText(img, x0, pointsTop - kLineHeight, fmt::format("POINTS (FIRST {})", plot.points.size()),
           kText);
  FillRect(img, x0, pointsTop, panelW, panelH, Srgb(0, 0, 4));
  Frame(img, x0, pointsTop, panelW, panelH);
  const int dot = panelW * panelH >= 90000 ? 2 : 1;
  for (const Vec2& p : plot.points) {
    const int px = x0 + std::clamp(int(p.x * float(panelW)), 0, panelW - dot);
    const int py = pointsTop + std::clamp(int((1 - p.y) * float(panelH)), 0, panelH - dot);
    FillRect(img, px, py, dot, dot, kPointColour);
  }
  return img;
}

}  // namespace wf
