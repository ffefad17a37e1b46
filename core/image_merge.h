#pragma once
// Merging partial renders (crop windows and/or sample ranges of one image) into the image a
// single run gives: per pixel, sum(value * weight) / sum(weight) over the parts, where weight is
// the part's sum of filter weights (stored as channel "W" of a partial EXR). The sampler is per
// pixel and sample, so the merge equals a whole render to float rounding.

#include <string>
#include <vector>

#include "core/image.h"

namespace wf {

/// One partial render placed in the full image.
struct PartialImage {
  Image image;                 ///< the part's pixels (crop-sized)
  std::vector<float> weights;  ///< per pixel of `image`
  int x0 = 0, y0 = 0;          ///< where `image` starts in the full image
  std::string name;            ///< for error messages (file name)
};

/// Combines the parts into a fullWidth x fullHeight image. Throws wf::Error for a part outside
/// the image or with the wrong number of weights; `uncovered` (optional) receives the number
/// of pixels no part contributed to.
Image MergePartialImages(const std::vector<PartialImage>& parts, int fullWidth, int fullHeight,
                         size_t* uncovered = nullptr);

}  // namespace wf
