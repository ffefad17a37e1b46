#pragma once
// Owen-scrambled Sobol pairs on SIMD lanes through Highway's dynamic dispatch: the values of
// core/sampler.h's Sobol4 for many keys per call.

#include <cstddef>
#include <cstdint>

#include "core/sampler.h"

namespace wf {

/// out[d][j] = Sobol4(seed, layout, pixel[j], sample[j], group[j])[d] for j in [0, n), d in
/// 0..3, bit for bit. Arrays need no alignment; outputs must not alias inputs. A null output is
/// not computed, and a pair with both outputs null costs nothing.
void SobolBatch(uint64_t seed, PairLayout layout, const uint32_t* pixel, const uint32_t* sample,
                const uint32_t* group, size_t n, float* out0, float* out1, float* out2, float* out3);

}  // namespace wf
