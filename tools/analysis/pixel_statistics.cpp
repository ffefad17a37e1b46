#include "tools/analysis/pixel_statistics.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "tools/analysis/t_test.h"
#include "tools/analysis/zero_variance_cells.h"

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

// Per-value Welford over the images, in double: mean and unbiased sample variance; with
// `noise`, also each image's deviation from the mean over sqrt(n (n - 1)).
void Moments(const std::vector<Image>& images, Image* mean, Image* variance, std::vector<Image>* noise = nullptr) {
  const Image& first = images[0];
  const size_t n = images.size();
  *mean = Image(first.Width(), first.Height());
  *variance = Image(first.Width(), first.Height());
  if (noise) noise->assign(n, Image(first.Width(), first.Height()));
  const double noiseScale = 1.0 / std::sqrt(double(n) * double(n - 1));
  for (size_t i = 0; i < 3 * first.PixelCount(); ++i) {
    double m = 0, m2 = 0;
    for (size_t k = 0; k < n; ++k) {
      const double x = images[k].Data()[i], delta = x - m;
      m += delta / double(k + 1);
      m2 += delta * (x - m);
    }
    mean->Data()[i] = float(m);
    variance->Data()[i] = float(m2 / double(n - 1));
    if (noise)
      for (size_t k = 0; k < n; ++k) (*noise)[k].Data()[i] = float((double(images[k].Data()[i]) - m) * noiseScale);
  }
}

// Welch-Satterthwaite degrees of freedom of one cell's t (a side with infinite
// dof has a known variance). v > 0.
double WelchDof(double vt, double dofT, double vr, double dofR) {
  const double v = vt + vr;
  const double denom = (dofT < kInfinity ? vt * vt / dofT : 0.0) + (dofR < kInfinity ? vr * vr / dofR : 0.0);
  return denom > 0 ? v * v / denom : kInfinity;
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
  Moments(reduced, &e.mean, &e.variance, &e.noise);
  const float n = float(renders.size());
  for (size_t i = 0; i < 3 * e.variance.PixelCount(); ++i) e.variance.Data()[i] /= n;
  e.dof = double(renders.size() - 1);
  e.luminance = luminance;
  return e;
}

PixelEstimate ScaledNoise(const PixelEstimate& estimate, double factor) {
  PixelEstimate e = estimate;
  const float v = float(std::max(0.0, factor)), sd = std::sqrt(v);
  for (size_t i = 0; i < 3 * e.variance.PixelCount(); ++i) e.variance.Data()[i] *= v;
  for (Image& im : e.noise)
    for (size_t i = 0; i < 3 * im.PixelCount(); ++i) im.Data()[i] *= sd;
  return e;
}

PixelEstimate WithReferenceNoise(const PixelEstimate& test, double testSamples, double referenceSamples) {
  if (!(testSamples > 0) || !(referenceSamples > 0))
    throw Error(fmt::format("a noisy reference needs positive sample counts, got test {} and reference {}",
                            testSamples, referenceSamples));
  return ScaledNoise(test, 1.0 + testSamples / referenceSamples);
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
  return {std::move(mean), std::move(variance), kInfinity, luminance, {}};
}

PixelEstimate EstimateFromVariance(const Image& mean, const Image& variance, double dof, bool luminance) {
  if (mean.Width() != variance.Width() || mean.Height() != variance.Height())
    throw Error(fmt::format("the variance image is {}x{} but its mean is {}x{}", variance.Width(), variance.Height(),
                            mean.Width(), mean.Height()));
  if (!luminance) return {mean, variance, dof, false, {}};
  PixelEstimate e{LuminanceImage(mean), Image(mean.Width(), mean.Height()), dof, true, {}};
  for (int y = 0; y < mean.Height(); ++y)
    for (int x = 0; x < mean.Width(); ++x) {
      const Color3 v = variance.At(x, y);
      const float sd = Luminance(
          Color3(std::sqrt(std::max(v.r, 0.0f)), std::sqrt(std::max(v.g, 0.0f)), std::sqrt(std::max(v.b, 0.0f))));
      e.variance.Set(x, y, Color3(sd * sd));
    }
  return e;
}

bool SimilarBrightness(double a, double b) {
  a = std::fabs(a), b = std::fabs(b);
  return a <= kSimilarBrightness * b && b <= kSimilarBrightness * a;
}

PixelEstimate PoolVariance(const PixelEstimate& estimate, int radius) {
  if (radius <= 0) return estimate;
  // Mean over the similar cells of the window clipped at the borders, per channel; the cell
  // keeps its own if larger. The cell itself always counts, so the mean is defined.
  PixelEstimate e = estimate;
  const Image &v = estimate.variance, &m = estimate.mean;
  for (int y = 0; y < v.Height(); ++y)
    for (int x = 0; x < v.Width(); ++x) {
      double sum[3] = {0, 0, 0};
      int count[3] = {0, 0, 0};
      for (int j = std::max(0, y - radius); j <= std::min(v.Height() - 1, y + radius); ++j)
        for (int i = std::max(0, x - radius); i <= std::min(v.Width() - 1, x + radius); ++i)
          for (int c = 0; c < 3; ++c)
            if (SimilarBrightness(m.At(i, j)[c], m.At(x, y)[c])) sum[c] += v.At(i, j)[c], ++count[c];
      const Color3 own = v.At(x, y);
      e.variance.Set(x, y,
                     Color3(std::max(own.r, float(sum[0] / count[0])), std::max(own.g, float(sum[1] / count[1])),
                            std::max(own.b, float(sum[2] / count[2]))));
    }
  return e;
}

void CheckComparable(const PixelEstimate& test, const PixelEstimate& reference) {
  const Image &mt = test.mean, &mr = reference.mean;
  const auto sameSize = [&](const Image& im) { return im.Width() == mt.Width() && im.Height() == mt.Height(); };
  bool ok = sameSize(mr) && sameSize(test.variance) && sameSize(reference.variance);
  for (const auto* e : {&test, &reference})
    for (const Image& im : e->noise) ok = ok && sameSize(im);
  if (!ok)
    throw Error(fmt::format("estimates differ in size: test {}x{}, reference {}x{}", mt.Width(), mt.Height(),
                            mr.Width(), mr.Height()));
  if (test.luminance != reference.luminance) throw Error("one estimate holds luminance, the other colour");
}

PixelTestResult PerPixelTest(const PixelEstimate& test, const PixelEstimate& reference,
                             const PixelTestOptions& options, const std::vector<uint8_t>* zeroVariance) {
  CheckComparable(test, reference);
  std::vector<uint8_t> own;
  if (!zeroVariance) own = FindZeroVarianceCells(test, reference).mask, zeroVariance = &own;
  const Image &mt = test.mean, &mr = reference.mean;
  // Luminance estimates hold the same value in r, g and b: one cell per pixel, not three.
  const int channels = test.luminance ? 1 : 3;
  PixelTestResult r;
  r.width = mt.Width();
  r.height = mt.Height();
  // Zero-variance cells count as cells, passed or failed by the rounding check.
  for (size_t j = 0; j < zeroVariance->size(); ++j) {
    r.zeroVariance += (*zeroVariance)[j] != 0;
    r.passed += (*zeroVariance)[j] == 1;
  }
  r.cells = int(mt.PixelCount()) * channels;
  r.cellSignificance = SidakSignificance(options.alpha, std::max(1, r.cells - r.zeroVariance));
  r.criticalZ = TwoSidedCriticalZ(r.cellSignificance);
  r.z.assign(mt.PixelCount(), 0.0f);
  // Per cell: Welch's t, its normal-equivalent z with the sign of test - reference, and the
  // tallies. A non-finite mean or variance (a NaN pixel) fails its cell, which has no z.
  double worst = -1;
  for (size_t i = 0; i < mt.PixelCount(); ++i)
    for (int c = 0; c < channels; ++c) {
      const size_t j = 3 * i + size_t(c);
      if ((*zeroVariance)[j]) continue;
      const double diff = double(mt.Data()[j]) - double(mr.Data()[j]);
      const double vt = std::max(0.0f, test.variance.Data()[j]), vr = std::max(0.0f, reference.variance.Data()[j]);
      if (!std::isfinite(diff) || !std::isfinite(vt + vr) || !(vt + vr > 0)) {
        ++r.nonFinite;
        r.z[i] = NAN;
        continue;
      }
      const double absZ = NormalEquivalentZ(diff / std::sqrt(vt + vr), WelchDof(vt, test.dof, vr, reference.dof));
      const double z = diff < 0 ? -absZ : absZ;
      if (!std::isnan(r.z[i]) && absZ > std::fabs(r.z[i])) r.z[i] = float(z);
      if (absZ > worst) {
        worst = absZ;
        r.worstZ = z;
        r.worstX = int(i % size_t(r.width));
        r.worstY = int(i / size_t(r.width));
      }
      if (absZ <= r.criticalZ) ++r.passed;
    }
  r.passFraction = r.cells > 0 ? double(r.passed) / double(r.cells) : 1.0;
  r.pass = r.passFraction >= options.passFraction;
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
