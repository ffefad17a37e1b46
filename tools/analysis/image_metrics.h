#pragma once
// Error metrics between two images of the same size, over all pixels and per channel, and a
// box-blurred variant that separates sampling noise from a real difference.

#include <array>
#include <string>

#include "core/image.h"

namespace wf {

/// Metrics of `test` against `reference` (per channel r, g, b and over all three).
struct ImageMetrics {
  struct Values {
    double mse = 0, rmse = 0, relMse = 0, mape = 0, maxError = 0, psnr = 0;
    double meanTest = 0, meanReference = 0;
  };
  std::array<Values, 3> channel;  ///< r, g, b
  Values all;
};

/// relMSE = mean((t - r)^2 / (r^2 + 1e-2)), MAPE = mean(|t - r| / (|r| + 1e-2)); PSNR uses a
/// peak of 1 (sRGB-range images). Throws wf::Error when the sizes differ.
ImageMetrics CompareImages(const Image& test, const Image& reference);

/// Box-filters both images with a k x k box (k odd not required; blocks tile the image) and
/// returns the mean absolute difference of the blurred images.
double BlurredMeanAbsDifference(const Image& a, const Image& b, int k);

/// Mean of all channels of all pixels.
double MeanValue(const Image& image);

}  // namespace wf
