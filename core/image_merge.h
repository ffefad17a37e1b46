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

/// A merge's result: the pixels and their weight sums (so that it can be merged again).
struct MergedImage {
  Image image;
  std::vector<float> weights;  ///< per pixel of `image`, row-major
  size_t uncovered = 0;        ///< pixels no part added weight to (left black, weight 0)
};

/// Combines the parts into the window [x0, x0 + width) x [y0, y0 + height) of the full image
/// (the whole image for merge; one crop for a resumed render). Throws wf::Error for a part
/// outside the window or with the wrong number of weights.
MergedImage MergePartialImages(const std::vector<PartialImage>& parts, int x0, int y0, int width, int height);

}  // namespace wf
