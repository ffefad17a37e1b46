#pragma once
// The canonical order of a render's samples: sample-index major, then pixels of the crop window
// in row-major order. Wavefronts take consecutive ranges of this order, and splatting follows
// it, so the image depends only on the samples, never on threads or chunking.

#include <cstdint>

namespace wf {

/// A rectangle of pixels [x0,x1) x [y0,y1) of a width x height image, and the sample indices
/// [sampleBegin, sampleEnd) each of its pixels takes.
struct WorkRange {
  int width = 0, height = 0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  uint32_t sampleBegin = 0, sampleEnd = 0;

  uint64_t PixelCount() const { return uint64_t(x1 - x0) * uint64_t(y1 - y0); }
  uint64_t SampleCount() const { return PixelCount() * (sampleEnd - sampleBegin); }

  /// The k-th sample of the order: its pixel coordinates and sample index.
  void Item(uint64_t k, int& px, int& py, uint32_t& sample) const {
    const uint64_t pixels = PixelCount();
    sample = sampleBegin + uint32_t(k / pixels);
    const uint64_t p = k % pixels;
    const int cw = x1 - x0;
    px = x0 + int(p % uint64_t(cw));
    py = y0 + int(p / uint64_t(cw));
  }
  /// The RNG's pixel key: the pixel's index in the full image (so crops give the same samples).
  uint32_t PixelKey(int px, int py) const { return uint32_t(py) * uint32_t(width) + uint32_t(px); }
};

}  // namespace wf
