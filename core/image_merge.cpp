#include "core/image_merge.h"

#include <fmt/format.h>

#include "core/error.h"

namespace wf {

MergedImage MergePartialImages(const std::vector<PartialImage>& parts, int x0, int y0, int width, int height) {
  // Accumulate in double: the parts' sums are recovered as value * weight.
  std::vector<double> sum(size_t(width) * size_t(height) * 4, 0.0);
  for (const PartialImage& p : parts) {
    const Image& im = p.image;
    if (p.x0 < x0 || p.y0 < y0 || p.x0 + im.Width() > x0 + width || p.y0 + im.Height() > y0 + height)
      throw Error(fmt::format("{}: a {}x{} part at ({}, {}) does not fit the {}x{} window at ({}, {})", p.name, im.Width(),
                              im.Height(), p.x0, p.y0, width, height, x0, y0));
    if (p.weights.size() != im.PixelCount())
      throw Error(fmt::format("{}: {} weights for {} pixels", p.name, p.weights.size(), im.PixelCount()));
    for (int y = 0; y < im.Height(); ++y)
      for (int x = 0; x < im.Width(); ++x) {
        const double w = p.weights[size_t(y) * size_t(im.Width()) + size_t(x)];
        const Color3 c = im.At(x, y);
        double* s = &sum[4 * (size_t(p.y0 - y0 + y) * size_t(width) + size_t(p.x0 - x0 + x))];
        s[0] += double(c.r) * w;
        s[1] += double(c.g) * w;
        s[2] += double(c.b) * w;
        s[3] += w;
      }
  }
  MergedImage out;
  out.image = Image(width, height);
  out.weights.assign(size_t(width) * size_t(height), 0.0f);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t i = size_t(y) * size_t(width) + size_t(x);
      const double* s = &sum[4 * i];
      if (s[3] == 0) {
        ++out.uncovered;
        continue;
      }
      out.image.Set(x, y, Color3(float(s[0] / s[3]), float(s[1] / s[3]), float(s[2] / s[3])));
      out.weights[i] = float(s[3]);
    }
  return out;
}

}  // namespace wf
