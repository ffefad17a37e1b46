#pragma once
// The film's innermost loop on SIMD lanes (Highway dynamic dispatch): adding a band's samples
// to the (r, g, b, w) sums of the pixels they reach. One pixel's four sums are one vector, so a
// pixel costs one multiply and one add instead of four of each; the lanes round exactly as the
// scalar formula (sum += w * L, with L = 1 for the weight), so the sums are bitwise unchanged.

#include <cstddef>
#include <cstdint>

namespace wf {

/// One sample's part of a band: the first pixel (offset into the sums, in pixels, of the
/// top-left corner of its footprint), the footprint size, and its radiance.
struct SplatSpan {
  size_t firstPixel;
  uint32_t nx, ny;
  float r, g, b;
};

/// For every span s (in order): for each row y < ny and column x < nx, the pixel at
/// firstPixel + y * width + x gets sums += (wx * wy) * (r, g, b, 1), where wx = weights[s * stride
/// + x] and wy = weights[s * stride + yOffset + y]. The product wx * wy is formed in T: exact
/// for double, rounded once for float.
void AccumulateSplats(double* sums, size_t width, const SplatSpan* spans, size_t count, const float* weights,
                      size_t stride, size_t yOffset);
void AccumulateSplats(float* sums, size_t width, const SplatSpan* spans, size_t count, const float* weights,
                      size_t stride, size_t yOffset);

}  // namespace wf
