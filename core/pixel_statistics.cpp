#include "core/pixel_statistics.h"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>

#include "core/error.h"
#include "core/t_test.h"

namespace wf {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

void CheckRenders(const std::vector<Image>& renders) {
  if (renders.size() < 2)
    throw Error(fmt::format("per-pixel variance needs at least 2 independent renders, got {}", renders.size()));
  for (const Image& r : renders)
    if (r.Width() != renders[0].Width() || r.Height() != renders[0].Height())
      throw Error(fmt::format("renders differ in size: {}x{} versus {}x{}", r.Width(), r.Height(), renders[0].Width(),
                              renders[0].Height()));
}

Image Reduce(const Image& image, int block, bool luminance) {
  const Image blocks = BlockAverage(image, block);
  return luminance ? LuminanceImage(blocks) : blocks;
}

// Per-value Welford over the images, in double: mean and unbiased sample variance.
void Moments(const std::vector<Image>& images, Image* mean, Image* variance) {
  const Image& first = images[0];
  *mean = Image(first.Width(), first.Height());
  *variance = Image(first.Width(), first.Height());
  for (size_t i = 0; i < 3 * first.PixelCount(); ++i) {
    double m = 0, m2 = 0;
    for (size_t k = 0; k < images.size(); ++k) {
      const double x = images[k].Data()[i], delta = x - m;
      m += delta / double(k + 1);
      m2 += delta * (x - m);
    }
    mean->Data()[i] = float(m);
    variance->Data()[i] = float(m2 / double(images.size() - 1));
  }
}

// Two-sided p-value of a t statistic with `dof` degrees of freedom (normal beyond 1e6).
double TwoSidedP(double t, double dof) {
  const double a = std::fabs(t);
  if (!(dof < 1e6)) return 2.0 * boost::math::cdf(boost::math::complement(boost::math::normal(), a));
  return 2.0 * boost::math::cdf(boost::math::complement(boost::math::students_t(dof), a));
}

// |z| of the normal with the same two-sided p-value (37.5 where p underflows).
double EquivalentAbsZ(double p) {
  if (!(p > 1e-300)) return 37.5;
  if (p >= 1.0) return 0.0;
  return boost::math::quantile(boost::math::complement(boost::math::normal(), p / 2.0));
}

// Welch's two-sided p-value for one cell; a side with infinite dof has a known variance.
double CellPValue(double diff, double vt, double dofT, double vr, double dofR, double reference) {
  const double v = vt + vr;
  if (!(v > 0)) return std::fabs(diff) <= 1e-6 * std::max(1.0, std::fabs(reference)) ? 1.0 : 0.0;
  const double denom = (dofT < kInfinity ? vt * vt / dofT : 0.0) + (dofR < kInfinity ? vr * vr / dofR : 0.0);
  return TwoSidedP(diff / std::sqrt(v), denom > 0 ? v * v / denom : kInfinity);
}

}  // namespace

Image BlockAverage(const Image& image, int k) {
  if (k <= 1) return image;
  const int w = (image.Width() + k - 1) / k, h = (image.Height() + k - 1) / k;
  Image out(w, h);
  for (int by = 0; by < h; ++by)
    for (int bx = 0; bx < w; ++bx) {
      double sum[3] = {0, 0, 0};
      const int x1 = std::min(image.Width(), (bx + 1) * k), y1 = std::min(image.Height(), (by + 1) * k);
      for (int y = by * k; y < y1; ++y)
        for (int x = bx * k; x < x1; ++x)
          for (int c = 0; c < 3; ++c) sum[c] += image.At(x, y)[c];
      const double count = double((x1 - bx * k) * (y1 - by * k));
      out.Set(bx, by, Color3(float(sum[0] / count), float(sum[1] / count), float(sum[2] / count)));
    }
  return out;
}

Image LuminanceImage(const Image& image) {
  Image out(image.Width(), image.Height());
  for (int y = 0; y < image.Height(); ++y)
    for (int x = 0; x < image.Width(); ++x) out.Set(x, y, Color3(Luminance(image.At(x, y))));
  return out;
}

PixelEstimate EstimateFromRenders(const std::vector<Image>& renders, int block, bool luminance) {
  CheckRenders(renders);
  // Reduce each render first: the moments of block means then carry the pixels' correlation.
  std::vector<Image> reduced;
  reduced.reserve(renders.size());
  for (const Image& r : renders) reduced.push_back(Reduce(r, block, luminance));
  PixelEstimate e;
  Moments(reduced, &e.mean, &e.variance);
  const float n = float(renders.size());
  for (size_t i = 0; i < 3 * e.variance.PixelCount(); ++i) e.variance.Data()[i] /= n;
  e.dof = double(renders.size() - 1);
  e.luminance = luminance;
  return e;
}

Image RenderVariance(const std::vector<Image>& renders) {
  CheckRenders(renders);
  Image mean, variance;
  Moments(renders, &mean, &variance);
  return variance;
}

PixelEstimate ExactEstimate(const Image& image, int block, bool luminance) {
  Image mean = Reduce(image, block, luminance);
  Image variance(mean.Width(), mean.Height());
  return {std::move(mean), std::move(variance), kInfinity, luminance};
}

PixelEstimate EstimateFromVariance(const Image& mean, const Image& variance, double dof, bool luminance) {
  if (mean.Width() != variance.Width() || mean.Height() != variance.Height())
    throw Error(fmt::format("the variance image is {}x{} but its mean is {}x{}", variance.Width(), variance.Height(),
                            mean.Width(), mean.Height()));
  if (!luminance) return {mean, variance, dof, false};
  PixelEstimate e{LuminanceImage(mean), Image(mean.Width(), mean.Height()), dof, true};
  for (int y = 0; y < mean.Height(); ++y)
    for (int x = 0; x < mean.Width(); ++x) {
      const Color3 v = variance.At(x, y);
      const float sd = Luminance(
          Color3(std::sqrt(std::max(v.r, 0.0f)), std::sqrt(std::max(v.g, 0.0f)), std::sqrt(std::max(v.b, 0.0f))));
      e.variance.Set(x, y, Color3(sd * sd));
    }
  return e;
}

PixelEstimate PoolVariance(const PixelEstimate& estimate, int radius) {
  if (radius <= 0) return estimate;
  // Mean over the window clipped at the borders, per channel; the cell keeps its own if larger.
  PixelEstimate e = estimate;
  const Image& v = estimate.variance;
  for (int y = 0; y < v.Height(); ++y)
    for (int x = 0; x < v.Width(); ++x) {
      double sum[3] = {0, 0, 0};
      int count = 0;
      for (int j = std::max(0, y - radius); j <= std::min(v.Height() - 1, y + radius); ++j)
        for (int i = std::max(0, x - radius); i <= std::min(v.Width() - 1, x + radius); ++i, ++count)
          for (int c = 0; c < 3; ++c) sum[c] += v.At(i, j)[c];
      const Color3 own = v.At(x, y);
      e.variance.Set(x, y,
                     Color3(std::max(own.r, float(sum[0] / count)), std::max(own.g, float(sum[1] / count)),
                            std::max(own.b, float(sum[2] / count))));
    }
  return e;
}

PixelTestResult PerPixelTest(const PixelEstimate& test, const PixelEstimate& reference,
                             const PixelTestOptions& options) {
  const Image &mt = test.mean, &mr = reference.mean;
  if (mt.Width() != mr.Width() || mt.Height() != mr.Height() || test.variance.Width() != mt.Width() ||
      test.variance.Height() != mt.Height() || reference.variance.Width() != mr.Width() ||
      reference.variance.Height() != mr.Height())
    throw Error(fmt::format("estimates differ in size: test {}x{}, reference {}x{}", mt.Width(), mt.Height(),
                            mr.Width(), mr.Height()));
  if (test.luminance != reference.luminance) throw Error("one estimate holds luminance, the other colour");
  // Luminance estimates hold the same value in r, g and b: one cell per pixel, not three.
  const int channels = test.luminance ? 1 : 3;
  PixelTestResult r;
  r.width = mt.Width();
  r.height = mt.Height();
  r.cells = int(mt.PixelCount()) * channels;
  r.cellSignificance = SidakSignificance(options.alpha, r.cells);
  r.criticalZ = EquivalentAbsZ(r.cellSignificance);
  r.absZ.assign(mt.PixelCount(), 0.0f);
  // Per cell: Welch's p-value, its normal-equivalent z with the sign of test - reference, and
  // the tallies. A non-finite mean or variance (a NaN pixel) fails its cell with |z| infinite.
  double zSum = 0;
  for (size_t i = 0; i < mt.PixelCount(); ++i)
    for (int c = 0; c < channels; ++c) {
      const size_t j = 3 * i + size_t(c);
      const double diff = double(mt.Data()[j]) - double(mr.Data()[j]);
      const double vt = std::max(0.0f, test.variance.Data()[j]), vr = std::max(0.0f, reference.variance.Data()[j]);
      const bool finite = std::isfinite(diff) && std::isfinite(vt + vr);
      const double p = finite ? CellPValue(diff, vt, test.dof, vr, reference.dof, mr.Data()[j]) : 0.0;
      const double z = finite ? EquivalentAbsZ(p) : kInfinity;
      zSum += diff < 0 ? -z : z;
      if (z > r.absZ[i]) r.absZ[i] = float(z);
      if (z > std::fabs(r.worstZ) || (i == 0 && c == 0)) {
        r.worstZ = diff < 0 ? -z : z;
        r.worstX = int(i % size_t(r.width));
        r.worstY = int(i / size_t(r.width));
      }
      if (p >= r.cellSignificance) ++r.passed;
    }
  r.passFraction = r.cells ? double(r.passed) / double(r.cells) : 1.0;
  r.pass = r.passFraction >= options.passFraction;
  r.meanZ = r.cells ? zSum / double(r.cells) : 0.0;
  return r;
}

std::vector<float> ExpandBlocks(const std::vector<float>& cells, int block, int width, int height) {
  const int k = std::max(1, block), cellsWide = (width + k - 1) / k;
  std::vector<float> out(size_t(width) * size_t(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      out[size_t(y) * size_t(width) + size_t(x)] = cells[size_t(y / k) * size_t(cellsWide) + size_t(x / k)];
  return out;
}

}  // namespace wf
