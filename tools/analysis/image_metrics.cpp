#include "tools/analysis/image_metrics.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"

namespace wf {

ImageMetrics CompareImages(const Image& t, const Image& r) {
  if (t.Width() != r.Width() || t.Height() != r.Height())
    throw Error(fmt::format("images differ in size: {}x{} versus {}x{}", t.Width(), t.Height(), r.Width(), r.Height()));
  ImageMetrics m;
  const size_t n = t.PixelCount();
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      const double a = t.Data()[3 * i + c], b = r.Data()[3 * i + c], e = a - b;
      auto& v = m.channel[size_t(c)];
      v.mse += e * e;
      v.relMse += e * e / (b * b + 1e-2);
      v.mape += std::fabs(e) / (std::fabs(b) + 1e-2);
      v.maxError = std::max(v.maxError, std::fabs(e));
      v.meanTest += a;
      v.meanReference += b;
    }
  auto finish = [](ImageMetrics::Values& v, double count) {
    v.mse /= count;
    v.relMse /= count;
    v.mape /= count;
    v.meanTest /= count;
    v.meanReference /= count;
    v.rmse = std::sqrt(v.mse);
    v.psnr = v.mse > 0 ? 10.0 * std::log10(1.0 / v.mse) : INFINITY;
  };
  for (auto& v : m.channel) {
    m.all.mse += v.mse;
    m.all.relMse += v.relMse;
    m.all.mape += v.mape;
    m.all.maxError = std::max(m.all.maxError, v.maxError);
    m.all.meanTest += v.meanTest;
    m.all.meanReference += v.meanReference;
    finish(v, double(n));
  }
  finish(m.all, 3.0 * double(n));
  return m;
}

double BlurredMeanAbsDifference(const Image& a, const Image& b, int k) {
  if (a.Width() != b.Width() || a.Height() != b.Height()) throw Error("images differ in size");
  double sum = 0;
  int blocks = 0;
  for (int by = 0; by + k <= a.Height(); by += k)
    for (int bx = 0; bx + k <= a.Width(); bx += k) {
      for (int c = 0; c < 3; ++c) {
        double d = 0;
        for (int y = by; y < by + k; ++y)
          for (int x = bx; x < bx + k; ++x) d += double(a.At(x, y)[c]) - double(b.At(x, y)[c]);
        sum += std::fabs(d) / double(k * k);
      }
      ++blocks;
    }
  return blocks ? sum / (3.0 * blocks) : 0.0;
}

double MeanValue(const Image& image) {
  double s = 0;
  for (size_t i = 0; i < image.PixelCount() * 3; ++i) s += image.Data()[i];
  return image.PixelCount() ? s / double(image.PixelCount() * 3) : 0.0;
}

}  // namespace wf
