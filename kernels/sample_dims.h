#pragma once
// Which random dimensions each stage uses. Uniform4(seed, pixel, sample, group) gives 4 values;
// every stage owns fixed groups so that changing one stage never shifts another's numbers and
// the wavefront engine and a scalar reference loop draw identical samples.

#include <cstdint>

namespace wf {

/// Group 0: film jitter x, y and lens u, v.
inline constexpr uint32_t kCameraGroup = 0;
/// Per bounce (depth d = 0 at the camera hit): BSDF / direction sampling u1, u2, lobe choice,
/// russian roulette.
inline constexpr uint32_t BsdfGroup(uint32_t depth) { return 1 + 2 * depth; }
/// Per bounce: light sampling: emitter choice, u1, u2, spare.
inline constexpr uint32_t LightGroup(uint32_t depth) { return 2 + 2 * depth; }

}  // namespace wf
