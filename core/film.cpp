#include "core/film.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "core/error.h"
#include "core/film_splat_simd.h"
#include "core/filter.h"

namespace wf {
namespace {

// Batches are processed in chunks of at most this many samples so that indices (a sample is
// listed in up to two bands) fit in 32 bits. Each pixel still sees the samples in batch order.
constexpr size_t kMaxChunk = size_t{1} << 30;
// Below this size a batch is splatted on the calling thread: the result is the same bitwise
// (that is the point of the band design) and tiny batches (scalar Splat) skip the task overhead.
constexpr size_t kSerialBelow = 256;
// A larger radius would make a band taller than any sensible image and each splat huge.
constexpr float kMaxRadius = 64.0f;

// Floats readable past the last weight (AccumulateSplats loads whole vectors of columns).
constexpr size_t kWeightPadding = 64;

constexpr int32_t kSkipped = -1;   // out of reach of every stored pixel: no contribution
constexpr int32_t kRejected = -2;  // invalid sample: counted

// ceil and floor for values well inside int range; std::ceil is a libm call on baseline x86-64.
inline int CeilToInt(float v) {
  const int t = static_cast<int>(v);
  return t < v ? t + 1 : t;
}
inline int FloorToInt(float v) {
  const int t = static_cast<int>(v);
  return t > v ? t - 1 : t;
}

// True for a usable radiance component: not NaN, not negative, not infinite.
inline bool ValidComponent(float v) { return v >= 0.0f && v <= FLT_MAX; }

}  // namespace

Film::Film(int width, int height, const FilterDesc& filter, FilmPrecision precision)
    : Film(width, height, CropWindow{0, 0, width, height}, filter, precision) {}

Film::Film(int fullWidth, int fullHeight, const CropWindow& crop, const FilterDesc& filter,
           FilmPrecision precision)
    : fullWidth_(fullWidth),
      fullHeight_(fullHeight),
      crop_(crop),
      filter_(filter),
      evalFilter_(filter),
      precision_(precision) {
  if (fullWidth <= 0 || fullHeight <= 0)
    throw Error(fmt::format("film size must be positive (got {}x{})", fullWidth, fullHeight));
  if (crop.x0 < 0 || crop.y0 < 0 || crop.x1 > fullWidth || crop.y1 > fullHeight || crop.x0 >= crop.x1 ||
      crop.y0 >= crop.y1)
    throw Error(fmt::format("crop window [{},{})x[{},{}) is empty or outside the {}x{} image", crop.x0,
                            crop.x1, crop.y0, crop.y1, fullWidth, fullHeight));
  ValidateFilter(filter);
  radius_ = FilterRadius(filter);
  if (radius_ > kMaxRadius)
    throw Error(fmt::format("filter radius {} is larger than the supported {}", radius_, kMaxRadius));
  bandHeight_ = std::max(16, 2 * static_cast<int>(std::ceil(radius_)) + 2);
  bandCount_ = (Height() + bandHeight_ - 1) / bandHeight_;
  const size_t values = 4 * static_cast<size_t>(Width()) * Height();
  if (precision_ == FilmPrecision::kDouble) sumsDouble_.assign(values, 0.0);
  else sumsFloat_.assign(values, 0.0f);
}

Film::Footprint Film::FootprintOf(float px, float py) const {
  // Far-away samples first, so that the conversions below stay within int range.
  if (px < crop_.x0 + 0.5f - radius_ || px > crop_.x1 - 0.5f + radius_ ||
      py < crop_.y0 + 0.5f - radius_ || py > crop_.y1 - 0.5f + radius_)
    return {0, -1, 0, -1};
  // Centre c = idx + 0.5 is within the radius iff ceil(p - 0.5 - r) <= idx <= floor(p - 0.5 + r).
  return {std::max(CeilToInt(px - 0.5f - radius_), crop_.x0),
          std::min(FloorToInt(px - 0.5f + radius_), crop_.x1 - 1),
          std::max(CeilToInt(py - 0.5f - radius_), crop_.y0),
          std::min(FloorToInt(py - 0.5f + radius_), crop_.y1 - 1)};
}

bool Film::ValidSample(const Batch& batch, size_t i) {
  return std::isfinite(batch.x[i]) && std::isfinite(batch.y[i]) && ValidComponent(batch.r[i]) &&
         ValidComponent(batch.g[i]) && ValidComponent(batch.b[i]);
}

SplatSpan Film::MakeSpan(const Footprint& fp, const Batch& batch, size_t i) const {
  return {static_cast<size_t>(fp.y0 - crop_.y0) * static_cast<size_t>(Width()) + static_cast<size_t>(fp.x0 - crop_.x0),
          fp.x0, fp.y0, static_cast<uint32_t>(fp.x1 - fp.x0 + 1), static_cast<uint32_t>(fp.y1 - fp.y0 + 1),
          batch.x[i], batch.y[i], batch.r[i], batch.g[i], batch.b[i]};
}

size_t Film::BucketByBand(const Batch& batch, size_t n) {
  // Classify every sample (independent per sample, so parallel and still deterministic).
  firstBand_.resize(n);
  lastBand_.resize(n);
  footprints_.resize(n);
  auto classify = [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      if (!ValidSample(batch, i)) {
        firstBand_[i] = kRejected;
        continue;
      }
      const Footprint fp = FootprintOf(batch.x[i], batch.y[i]);
      footprints_[i] = fp;
      if (fp.x0 > fp.x1 || fp.y0 > fp.y1) {
        firstBand_[i] = kSkipped;
        continue;
      }
      firstBand_[i] = (fp.y0 - crop_.y0) / bandHeight_;
      lastBand_[i] = (fp.y1 - crop_.y0) / bandHeight_;
    }
  };
  if (n < kSerialBelow) {
    classify(0, n);
  } else {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096),
                      [&](const tbb::blocked_range<size_t>& range) { classify(range.begin(), range.end()); });
  }

  // Stable counting sort of the sample indices into every band they reach.
  bandStart_.assign(bandCount_ + 1, 0);
  size_t rejected = 0;
  for (size_t i = 0; i < n; ++i) {
    if (firstBand_[i] == kRejected) ++rejected;
    for (int32_t band = firstBand_[i]; band >= 0 && band <= lastBand_[i]; ++band) ++bandStart_[band + 1];
  }
  for (int band = 0; band < bandCount_; ++band) bandStart_[band + 1] += bandStart_[band];
  order_.resize(bandStart_[bandCount_]);
  std::vector<uint32_t> next(bandStart_.begin(), bandStart_.end() - 1);
  for (size_t i = 0; i < n; ++i)
    for (int32_t band = firstBand_[i]; band >= 0 && band <= lastBand_[i]; ++band)
      order_[next[band]++] = static_cast<uint32_t>(i);
  return rejected;
}

size_t Film::MaxFootprint() const {
  // A footprint spans at most 2r + 1 pixels, plus one at each end where float rounding moves a
  // ceil or floor.
  return static_cast<size_t>(2 * std::ceil(radius_) + 4);
}

template <typename T>
void Film::SplatSpans(T* sums, const SplatSpan* spans, size_t count) const {
  const size_t maxFootprint = MaxFootprint();
  if (filter_.type == FilterType::kGaussian) {
    // Offsets, exp and sums in one SIMD pass per sample.
    const GaussianParams g{evalFilter_.GaussAlpha(), evalFilter_.GaussOffset(), filter_.radius};
    AccumulateGaussianSplats(sums, static_cast<size_t>(Width()), spans, count, g, maxFootprint);
    return;
  }
  if (filter_.type == FilterType::kBox) {
    // A box weighs 0 or 1, and a footprint is one pixel but at exact edges: a direct add per
    // pixel (w * r with w = 1 is r, so the sums are those of the weighted path, bitwise).
    const size_t width = static_cast<size_t>(Width());
    auto box = [r = filter_.radius](float x) { return static_cast<T>(BoxFilterWeight(x, r)); };
    for (size_t k = 0; k < count; ++k) {
      const SplatSpan& sp = spans[k];
      for (uint32_t iy = 0; iy < sp.ny; ++iy) {
        const T wy = box((float(sp.y0 + int32_t(iy)) + 0.5f) - sp.py);
        T* row = sums + 4 * (sp.firstPixel + iy * width);
        for (uint32_t ix = 0; ix < sp.nx; ++ix) {
          const T w = box((float(sp.x0 + int32_t(ix)) + 0.5f) - sp.px) * wy;
          if (w == 0) continue;
          T* p = row + 4 * ix;
          p[0] += w * static_cast<T>(sp.r);
          p[1] += w * static_cast<T>(sp.g);
          p[2] += w * static_cast<T>(sp.b);
          p[3] += w;
        }
      }
    }
    return;
  }
  // Cheap filters (tent, Mitchell): a few flops per used slot, then the SIMD sums.
  const size_t stride = 2 * maxFootprint;
  thread_local std::vector<float> weights;
  weights.resize(count * stride + kWeightPadding);  // the SIMD sums read past a footprint
  for (size_t k = 0; k < count; ++k) {
    const SplatSpan& sp = spans[k];
    float* w = weights.data() + k * stride;
    for (uint32_t ix = 0; ix < sp.nx; ++ix) w[ix] = evalFilter_((float(sp.x0 + int32_t(ix)) + 0.5f) - sp.px);
    for (uint32_t iy = 0; iy < sp.ny; ++iy)
      w[maxFootprint + iy] = evalFilter_((float(sp.y0 + int32_t(iy)) + 0.5f) - sp.py);
  }
  AccumulateSplats(sums, static_cast<size_t>(Width()), spans, count, weights.data(), stride, maxFootprint);
}

template <typename T>
void Film::SplatBand(T* sums, const Batch& batch, int band) const {
  const uint32_t begin = bandStart_[band], end = bandStart_[band + 1];
  if (begin == end) return;
  // The rows this band owns, in full-image coordinates.
  const int bandY0 = crop_.y0 + band * bandHeight_;
  const int bandY1 = std::min(bandY0 + bandHeight_, crop_.y1) - 1;
  thread_local std::vector<SplatSpan> spans;
  spans.resize(end - begin);
  for (uint32_t k = begin; k < end; ++k) {
    const uint32_t i = order_[k];
    Footprint fp = footprints_[i];
    fp.y0 = std::max(fp.y0, bandY0);
    fp.y1 = std::min(fp.y1, bandY1);
    spans[k - begin] = MakeSpan(fp, batch, i);
  }
  SplatSpans(sums, spans.data(), spans.size());
}

template <typename T>
size_t Film::SplatInOrder(T* sums, const Batch& batch, size_t n) {
  // Whole footprints in batch order: what every band does with its rows, done at once.
  constexpr size_t kChunk = 1024;
  thread_local std::vector<SplatSpan> spans;
  spans.resize(kChunk);
  size_t rejected = 0;
  for (size_t start = 0; start < n; start += kChunk) {
    const size_t end = std::min(n, start + kChunk);
    size_t count = 0;
    for (size_t i = start; i < end; ++i) {
      if (!ValidSample(batch, i)) {
        ++rejected;
        continue;
      }
      const Footprint fp = FootprintOf(batch.x[i], batch.y[i]);
      if (fp.x0 <= fp.x1 && fp.y0 <= fp.y1) spans[count++] = MakeSpan(fp, batch, i);
    }
    SplatSpans(sums, spans.data(), count);
  }
  return rejected;
}

template <typename T>
void Film::SplatAllBands(T* sums, const Batch& batch) {
  auto run = [&](int band) { SplatBand(sums, batch, band); };
  if (schedule_ == BandSchedule::kParallel && order_.size() >= kSerialBelow) {
    tbb::parallel_for(tbb::blocked_range<int>(0, bandCount_, 1), [&](const tbb::blocked_range<int>& range) {
      for (int band = range.begin(); band < range.end(); ++band) run(band);
    });
  } else if (schedule_ == BandSchedule::kSerialReverse) {
    for (int band = bandCount_ - 1; band >= 0; --band) run(band);
  } else {
    for (int band = 0; band < bandCount_; ++band) run(band);
  }
}

bool Film::ParallelBands(size_t n) const {
  return n >= kSerialBelow && tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism) > 1;
}

size_t Film::SplatBatch(const float* x, const float* y, const float* r, const float* g, const float* b,
                        size_t n) {
  size_t rejected = 0;
  for (size_t start = 0; start < n; start += kMaxChunk) {
    const size_t count = std::min(kMaxChunk, n - start);
    const Batch batch{x + start, y + start, r + start, g + start, b + start};
    // One thread, or too few samples for tasks: no bands (the same sums, bitwise).
    const bool inOrder =
        schedule_ == BandSchedule::kInOrder || (schedule_ == BandSchedule::kParallel && !ParallelBands(count));
    if (inOrder) {
      rejected += precision_ == FilmPrecision::kDouble ? SplatInOrder(sumsDouble_.data(), batch, count)
                                                      : SplatInOrder(sumsFloat_.data(), batch, count);
      continue;
    }
    rejected += BucketByBand(batch, count);
    if (precision_ == FilmPrecision::kDouble) SplatAllBands(sumsDouble_.data(), batch);
    else SplatAllBands(sumsFloat_.data(), batch);
  }
  rejected_ += rejected;
  return rejected;
}

bool Film::Splat(float x, float y, Color3 radiance) {
  return SplatBatch(&x, &y, &radiance.r, &radiance.g, &radiance.b, 1) == 0;
}

template <typename T>
PixelSums Film::SumsAtT(const T* sums, size_t pixel) const {
  const T* p = sums + 4 * pixel;
  return {static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2]),
          static_cast<double>(p[3])};
}

PixelSums Film::SumsAt(int x, int y) const {
  const size_t pixel = static_cast<size_t>(y) * Width() + x;
  return precision_ == FilmPrecision::kDouble ? SumsAtT(sumsDouble_.data(), pixel)
                                              : SumsAtT(sumsFloat_.data(), pixel);
}

Image Film::Develop() const {
  Image image(Width(), Height());
  float* out = image.Data();
  for (size_t pixel = 0; pixel < image.PixelCount(); ++pixel) {
    // Divide in the accumulation precision, round once at the end.
    auto develop = [&](const auto* sums) {
      const auto* p = sums + 4 * pixel;
      if (p[3] == 0) return;  // no sample reached this pixel: stays black
      for (int c = 0; c < 3; ++c) out[3 * pixel + c] = static_cast<float>(p[c] / p[3]);
    };
    if (precision_ == FilmPrecision::kDouble) develop(sumsDouble_.data());
    else develop(sumsFloat_.data());
  }
  return image;
}

Image Film::WeightedSum() const {
  Image image(Width(), Height());
  for (int y = 0; y < Height(); ++y)
    for (int x = 0; x < Width(); ++x) {
      const PixelSums s = SumsAt(x, y);
      image.Set(x, y, Color3(static_cast<float>(s.r), static_cast<float>(s.g), static_cast<float>(s.b)));
    }
  return image;
}

std::vector<float> Film::WeightSum() const {
  std::vector<float> weights(static_cast<size_t>(Width()) * Height());
  for (int y = 0; y < Height(); ++y)
    for (int x = 0; x < Width(); ++x) weights[static_cast<size_t>(y) * Width() + x] = static_cast<float>(SumsAt(x, y).w);
  return weights;
}

void Film::Clear() {
  std::fill(sumsDouble_.begin(), sumsDouble_.end(), 0.0);
  std::fill(sumsFloat_.begin(), sumsFloat_.end(), 0.0f);
  rejected_ = 0;
}

}  // namespace wf
