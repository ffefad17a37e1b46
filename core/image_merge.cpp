#include "core/image_merge.h"

#include <fmt/format.h>

#include "core/error.h"

namespace wf {

Image MergePartialImages(const std::vector<PartialImage>& parts, int fullWidth, int fullHeight, size_t* uncovered) {
  // Accumulate in double: the parts' sums are recovered as value * weight.
  std::vector<double> sum(size_t(fullWidth) * size_t(fullHeight) * 4, 0.0);
  for (const PartialImage& p : parts) {
    const Image& im = p.image;
    if (p.x0 < 0 || p.y0 < 0 || p.x0 + im.Width() > fullWidth || p.y0 + im.Height() > fullHeight)
      throw Error(fmt::format("{}: a {}x{} part at ({}, {}) does not fit the {}x{} image", p.name, im.Width(), im.Height(),
                              p.x0, p.y0, fullWidth, fullHeight));
    if (p.weights.size() != im.PixelCount())
      throw Error(fmt::format("{}: {} weights for {} pixels", p.name, p.weights.size(), im.PixelCount()));
    for (int y = 0; y < im.Height(); ++y)
      for (int x = 0; x < im.Width(); ++x) {
        const double w = p.weights[size_t(y) * size_t(im.Width()) + size_t(x)];
        const Color3 c = im.At(x, y);
        double* s = &sum[4 * (size_t(p.y0 + y) * size_t(fullWidth) + size_t(p.x0 + x))];
        s[0] += double(c.r) * w;
        s[1] += double(c.g) * w;
        s[2] += double(c.b) * w;
        s[3] += w;
      }
  }
  Image out(fullWidth, fullHeight);
  size_t gaps = 0;
  for (int y = 0; y < fullHeight; ++y)
    for (int x = 0; x < fullWidth; ++x) {
      const double* s = &sum[4 * (size_t(y) * size_t(fullWidth) + size_t(x))];
      if (s[3] == 0) {
        ++gaps;
        continue;
      }
      out.Set(x, y, Color3(float(s[0] / s[3]), float(s[1] / s[3]), float(s[2] / s[3])));
    }
  if (uncovered) *uncovered = gaps;
  return out;
}

}  // namespace wf
