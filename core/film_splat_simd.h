#pragma once
// The film's innermost loops on SIMD lanes (Highway dynamic dispatch): adding samples to the
// (r, g, b, w) sums of the pixels they reach. One pixel's four sums are one vector, so a pixel
// costs one multiply and one add instead of four of each; the lanes round exactly as the scalar
// formula (sum += (wx * wy) * L, with L = 1 for the weight), so the sums are bitwise those of
// a scalar loop. For the gaussian, a sample's row and column weights are one vector of offsets
// through one exp, fused with the sums (no weight table in memory).

#include <cstddef>
#include <cstdint>

namespace wf {

/// One sample's part of the film: its footprint (first pixel in full-image coordinates, clipped
/// to the stored rows it may touch), where that is in the sums, its position and radiance.
struct SplatSpan {
  size_t firstPixel;  ///< offset (in pixels) into the sums of pixel (x0, y0)
  int32_t x0, y0;     ///< footprint's first column and row, full-image pixels
  uint32_t nx, ny;    ///< footprint's size (>= 1 each)
  float px, py;       ///< sample position, full-image pixels
  float r, g, b;      ///< radiance
};

/// For every span s (in order): each pixel (x0 + x, y0 + y), x < nx, y < ny, at firstPixel + y *
/// width + x gets sums += (wx * wy) * (r, g, b, 1), with wx = weights[s * stride + x] and wy =
/// weights[s * stride + yOffset + y]. The product wx * wy is formed in T: exact for double,
/// rounded once for float. weights must be readable 16 floats past the last span's columns.
void AccumulateSplats(double* sums, size_t width, const SplatSpan* spans, size_t count, const float* weights,
                      size_t stride, size_t yOffset);
void AccumulateSplats(float* sums, size_t width, const SplatSpan* spans, size_t count, const float* weights,
                      size_t stride, size_t yOffset);

/// The gaussian filter's constants (core/filter.h): weight(x) = |x| <= radius ?
/// max(0, exp(alpha x^2) - offset) : 0.
struct GaussianParams {
  float alpha, offset, radius;
};

/// As AccumulateSplats with wx = weight(x0 + x + 0.5 - px) and wy = weight(y0 + y + 0.5 - py),
/// computed here on lanes. maxFootprint bounds nx and ny (at most 132).
void AccumulateGaussianSplats(double* sums, size_t width, const SplatSpan* spans, size_t count,
                              const GaussianParams& g, size_t maxFootprint);
void AccumulateGaussianSplats(float* sums, size_t width, const SplatSpan* spans, size_t count,
                              const GaussianParams& g, size_t maxFootprint);

}  // namespace wf
