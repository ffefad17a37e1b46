#include "tools/analysis/heatmap.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"

namespace wf {
namespace {

// Degree-6 polynomial fits of matplotlib's sRGB colormaps, lowest power first (public-domain
// fits by Matt Zucker, https://www.shadertoy.com/view/WlfXRN).
using Poly = std::array<std::array<double, 3>, 7>;
constexpr Poly kViridis = {{{0.2777273272234177, 0.005407344544966578, 0.3340998053353061},
                            {0.1050930431085774, 1.404613529898575, 1.384590162594685},
                            {-0.3308618287255563, 0.214847559468213, 0.09509516302823659},
                            {-4.634230498983486, -5.799100973351585, -19.33244095627987},
                            {6.228269936347081, 14.17993336680509, 56.69055260068105},
                            {4.776384997670288, -13.74514537774601, -65.35303263337234},
                            {-5.435455855934631, 4.645852612178535, 26.3124352495832}}};
constexpr Poly kInferno = {{{0.0002189403691192265, 0.001651004631001012, -0.01948089843709184},
                            {0.1065134194856116, 0.5639564367884091, 3.932712388889277},
                            {11.60249308247187, -3.972853965665698, -15.9423941062914},
                            {-41.70399613139459, 17.43639888205313, 44.35414519872813},
                            {77.162935699427, -33.40235894210092, -81.80730925738993},
                            {-71.31942824499214, 32.62606426397723, 73.20951985803202},
                            {25.13112622477341, -12.24266895238567, -23.07032500287172}}};

// ColorBrewer's RdBu (Cynthia Brewer, colorbrewer2.org), 11 classes from blue to red, as sRGB
// bytes, its middle #f7f7f7 made white so that 0 reads as "no difference".
constexpr std::array<std::array<uint8_t, 3>, 11> kDiverging = {{{5, 48, 97},
                                                                 {33, 102, 172},
                                                                 {67, 147, 195},
                                                                 {146, 197, 222},
                                                                 {209, 229, 240},
                                                                 {255, 255, 255},
                                                                 {253, 219, 199},
                                                                 {244, 165, 130},
                                                                 {214, 96, 77},
                                                                 {178, 24, 43},
                                                                 {103, 0, 31}}};

// A 3x5 pixel font for the labels: each glyph is five rows of three bits, top row first.
struct Glyph {
  char c;
  std::array<uint8_t, 5> rows;
};
constexpr Glyph kFont[] = {
    {'0', {7, 5, 5, 5, 7}}, {'1', {2, 6, 2, 2, 7}}, {'2', {7, 1, 7, 4, 7}}, {'3', {7, 1, 7, 1, 7}},
    {'4', {5, 5, 7, 1, 1}}, {'5', {7, 4, 7, 1, 7}}, {'6', {7, 4, 7, 5, 7}}, {'7', {7, 1, 1, 2, 2}},
    {'8', {7, 5, 7, 5, 7}}, {'9', {7, 5, 7, 1, 7}}, {'.', {0, 0, 0, 0, 2}}, {'-', {0, 0, 7, 0, 0}},
    {'+', {0, 2, 7, 2, 0}}, {'e', {2, 5, 7, 4, 3}}, {'>', {4, 2, 1, 2, 4}}, {'<', {1, 2, 4, 2, 1}}, {'i', {2, 0, 2, 2, 2}},
    {'n', {0, 6, 5, 5, 5}}, {'f', {3, 4, 6, 4, 4}},
};
constexpr int kFontScale = 2;                 // each font pixel is 2x2 output pixels
constexpr int kCharAdvance = 4 * kFontScale;  // 3 columns and a gap
constexpr int kCharHeight = 5 * kFontScale;

void DrawText(Image* out, int x, int y, const std::string& text, Color3 colour) {
  for (char ch : text) {
    for (const Glyph& g : kFont) {
      if (g.c != ch) continue;
      for (int row = 0; row < 5; ++row)
        for (int col = 0; col < 3; ++col) {
          if (!((g.rows[size_t(row)] >> (2 - col)) & 1)) continue;
          for (int j = 0; j < kFontScale; ++j)
            for (int i = 0; i < kFontScale; ++i) {
              const int px = x + col * kFontScale + i, py = y + row * kFontScale + j;
              if (px >= 0 && py >= 0 && px < out->Width() && py < out->Height()) out->Set(px, py, colour);
            }
        }
    }
    x += kCharAdvance;
  }
}

std::string Label(double value) { return fmt::format("{:.3g}", value); }

}  // namespace

Colormap ParseColormap(const std::string& name) {
  if (name == "viridis") return Colormap::kViridis;
  if (name == "inferno") return Colormap::kInferno;
  if (name == "diverging") return Colormap::kDiverging;
  throw Error(fmt::format("unknown colormap '{}' (viridis, inferno or diverging)", name));
}

// Horner's rule per channel on the sRGB polynomial, clamped, then decoded to linear; the
// diverging map interpolates its classes linearly in sRGB, as ColorBrewer's maps are made.
Color3 ColormapColor(Colormap map, double t) {
  t = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
  if (map == Colormap::kDiverging) {
    const double u = t * double(kDiverging.size() - 1);
    const size_t i = std::min(size_t(u), kDiverging.size() - 2);
    const double f = u - double(i);
    float rgb[3];
    for (size_t c = 0; c < 3; ++c)
      rgb[c] = SrgbToLinear(float(((1 - f) * kDiverging[i][c] + f * kDiverging[i + 1][c]) / 255.0));
    return {rgb[0], rgb[1], rgb[2]};
  }
  const Poly& p = map == Colormap::kViridis ? kViridis : kInferno;
  float rgb[3];
  for (int c = 0; c < 3; ++c) {
    double v = 0;
    for (int k = 6; k >= 0; --k) v = v * t + p[size_t(k)][size_t(c)];
    rgb[c] = SrgbToLinear(float(std::clamp(v, 0.0, 1.0)));
  }
  return {rgb[0], rgb[1], rgb[2]};
}

double HeatmapScale::Position(double value) const {
  if (std::isnan(value)) return value;
  double t;
  if (logarithmic) {
    const double l = std::log10(low), h = std::log10(high);
    t = value > 0 ? (std::log10(value) - l) / (h - l) : 0.0;
  } else {
    t = (value - low) / (high - low);
  }
  return std::clamp(t, 0.0, 1.0);
}

HeatmapScale MakeScale(double high, bool logarithmic, int decades) {
  HeatmapScale s;
  s.high = high > 0 && std::isfinite(high) ? high : 1.0;
  s.logarithmic = logarithmic;
  if (logarithmic) {
    decades = std::max(1, decades);
    s.low = s.high * std::pow(10.0, -decades);
    for (int k = decades; k >= 0; --k) s.ticks.push_back(s.high * std::pow(10.0, -k));
  } else {
    s.low = 0;
    for (int k = 0; k <= 4; ++k) s.ticks.push_back(s.high * k / 4.0);
  }
  return s;
}

HeatmapScale MakeSymmetricScale(double limit, double inner) {
  HeatmapScale s;
  s.high = limit > 0 && std::isfinite(limit) ? limit : 1.0;
  s.low = -s.high;
  inner = inner > 0 && inner < s.high ? inner : s.high / 2;
  s.ticks = {-s.high, -inner, 0.0, inner, s.high};
  return s;
}

double RoundUpToNice(double value) {
  if (!(value > 0) || !std::isfinite(value)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(value)));
  for (double step : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (value <= step * decade * (1 + 1e-9)) return step * decade;
  return 10.0 * decade;
}

double Quantile(std::vector<float> values, double q) {
  values.erase(std::remove_if(values.begin(), values.end(), [](float v) { return !std::isfinite(v); }), values.end());
  if (values.empty()) return 0.0;
  const size_t n = values.size();
  const size_t rank = size_t(std::clamp(std::ceil(q * double(n)) - 1.0, 0.0, double(n - 1)));
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(rank), values.end());
  return values[rank];
}

std::vector<float> PixelErrors(const Image& test, const Image& reference, bool relative) {
  std::vector<float> e(test.PixelCount());
  for (size_t i = 0; i < e.size(); ++i) {
    double sum = 0;
    for (int c = 0; c < 3; ++c) {
      const double t = test.Data()[3 * i + size_t(c)], r = reference.Data()[3 * i + size_t(c)];
      sum += relative ? std::fabs(t - r) / (std::fabs(r) + 1e-2) : std::fabs(t - r);
    }
    e[i] = float(sum / 3.0);
  }
  return e;
}

int HeatmapMagnification(int height) { return std::clamp((256 + std::max(1, height) - 1) / std::max(1, height), 1, 8); }

Image RenderHeatmap(const std::vector<float>& values, int width, int height, const HeatmapScale& scale, Colormap map,
                    int magnify) {
  if (values.size() != size_t(width) * size_t(height)) throw Error("heatmap: value count does not match the size");
  // Layout: | pad | image | pad | bar | tick | label | pad |, the bar as tall as the image.
  const int m = std::max(1, magnify), pad = 8, barWidth = 16, tick = 6;
  // Labels first: the longest one sets the width of the output.
  std::vector<std::string> labels;
  size_t longest = 1;
  for (size_t i = 0; i < scale.ticks.size(); ++i) {
    const bool top = i + 1 == scale.ticks.size();
    std::string label = Label(scale.ticks[i]);
    if (top && scale.clippedAbove) label.insert(label.begin(), '>');
    if (i == 0 && scale.clippedBelow) label.insert(label.begin(), '<');
    labels.push_back(label);
    longest = std::max(longest, labels.back().size());
  }
  const int imageW = width * m, imageH = height * m, barH = std::max(imageH, 8 * kCharHeight);
  // Ticks cut into the bar's right edge, so that they do not read as minus signs of the labels.
  const int barX = pad + imageW + pad, labelX = barX + barWidth + 6;
  const Color3 background = Color3(SrgbToLinear(0.12f)), ink(1.0f), nanGrey(SrgbToLinear(0.5f));
  // Dark grey background (no colormap holds it), white ticks and labels.
  Image out(labelX + int(longest) * kCharAdvance + pad, pad + barH + pad, background);
  // The image: each value a magnify x magnify square.
  for (int y = 0; y < imageH; ++y)
    for (int x = 0; x < imageW; ++x) {
      const double t = scale.Position(values[size_t(y / m) * size_t(width) + size_t(x / m)]);
      out.Set(pad + x, pad + y, std::isnan(t) ? nanGrey : ColormapColor(map, t));
    }
  // The colour bar, high values at the top, with a tick and a label per tick value.
  for (int y = 0; y < barH; ++y) {
    const Color3 c = ColormapColor(map, 1.0 - (y + 0.5) / barH);
    for (int x = 0; x < barWidth; ++x) out.Set(barX + x, pad + y, c);
  }
  for (size_t i = 0; i < scale.ticks.size(); ++i) {
    const int y = pad + int(std::lround((1.0 - scale.Position(scale.ticks[i])) * (barH - 1)));
    for (int x = 0; x < tick; ++x) out.Set(barX + barWidth - tick + 1 + x, y, ink);
    const int textY = std::clamp(y - kCharHeight / 2, pad, pad + barH - kCharHeight);
    DrawText(&out, labelX, textY, labels[i], ink);
  }
  return out;
}

}  // namespace wf
