#pragma once
// The parameters of a reconstruction filter, as a scene's <rfilter> gives them.

#include <cstdint>

namespace wf {

enum class FilterType : uint8_t { kGaussian, kMitchell, kTent, kBox };

/// Reconstruction filter (Nori's defaults: gaussian radius 2 stddev 0.5; mitchell radius 2,
/// B = C = 1/3; tent radius 1; box radius 0.5).
struct FilterDesc {
  FilterType type = FilterType::kGaussian;
  float radius = 2.0f;
  float stddev = 0.5f;
  float B = 1.0f / 3.0f, C = 1.0f / 3.0f;
};

}  // namespace wf
