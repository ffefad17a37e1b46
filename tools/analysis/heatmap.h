#pragma once
// False-colour images of per-pixel errors: a perceptual colormap, a value scale, and a colour
// bar labelled with numbers (a tiny built-in pixel font, so no font library is needed).

#include <string>
#include <vector>

#include "core/image.h"

namespace wf {

/// Perceptually uniform colormaps from matplotlib: lightness rises monotonically with the value,
/// so the map reads correctly in grey and for colour-blind viewers. kDiverging is for signed
/// values: blue below the middle, white at it, red above, lightness falling with the distance
/// from the middle on both sides (ColorBrewer's RdBu, reversed, its middle made white).
enum class Colormap { kViridis, kInferno, kDiverging };

/// Parses "viridis", "inferno" or "diverging"; throws wf::Error otherwise.
Colormap ParseColormap(const std::string& name);

/// The colormap at t in [0, 1] (clamped; NaN counts as 0) as *linear* RGB, so that WritePng's
/// sRGB encoding reproduces matplotlib's sRGB colours. Degree-6 polynomial fits of the maps
/// (Matt Zucker's, public domain): within 4/255 of matplotlib's tables at the ends, closer
/// inside.
Color3 ColormapColor(Colormap map, double t);

/// How values map to positions in [0, 1] on the colour bar.
struct HeatmapScale {
  double low = 0, high = 1;   ///< values at the bottom and top of the bar (high > low)
  bool logarithmic = false;   ///< log10 between low and high (low > 0)
  bool clippedAbove = false;  ///< values above `high` exist: the top label reads ">high"
  bool clippedBelow = false;  ///< values below `low` exist: the bottom label reads "<low"
  std::vector<double> ticks;  ///< labelled values, low and high included

  /// Position of `value` in [0, 1], clamped; NaN stays NaN.
  double Position(double value) const;
};

/// A linear scale [0, high] with ticks at 0, 1/4, 1/2, 3/4 and 1 of it, or a logarithmic one
/// over [high / 10^decades, high] with a tick per decade. high <= 0 becomes 1.
HeatmapScale MakeScale(double high, bool logarithmic, int decades = 3);

/// A linear scale [-limit, limit] for signed values (a diverging map's middle at 0), with ticks
/// at -limit, -inner, 0, inner and limit (inner in (0, limit), e.g. a failing threshold).
HeatmapScale MakeSymmetricScale(double limit, double inner);

/// The smallest of 1, 2, 2.5 and 5 x 10^k at or above `value` (> 0; else 1): a scale top
/// whose quarter ticks are short numbers.
double RoundUpToNice(double value);

/// The q-quantile (q in [0, 1], nearest rank) of the finite values; 0 when there are none.
double Quantile(std::vector<float> values, double q);

/// Per-pixel error of `test` against `reference` (same size, not checked), the mean over r, g, b
/// of |t - r| (absolute) or of |t - r| / (|r| + 0.01) (relative: MAPE's term, so the mean of
/// the heatmap is the image's MAPE). Row-major.
std::vector<float> PixelErrors(const Image& test, const Image& reference, bool relative);

/// A false-colour image of `values` (row-major, width x height): each value mapped through
/// `map` by `scale`, each pixel drawn as a magnify x magnify square; NaN is drawn mid-grey (no
/// colormap holds grey), +inf at the top colour, -inf at the bottom one. To the right, a colour bar with a tick and a
/// label for each of scale.ticks.
Image RenderHeatmap(const std::vector<float>& values, int width, int height, const HeatmapScale& scale, Colormap map,
                    int magnify);

/// The magnification RenderHeatmap output should use so that small test images (64 px) come
/// out at least 256 px tall: ceil(256 / height), between 1 and 8.
int HeatmapMagnification(int height);

}  // namespace wf
