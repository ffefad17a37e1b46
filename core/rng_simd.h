#pragma once
// Philox4x32-10 on SIMD lanes through Highway's dynamic dispatch: the values of core/rng.h's
// Uniform4 for many counters per call. Kernels draw a chunk's random numbers with one call
// instead of one scalar Philox (10 rounds of 32x32-bit multiplies) per entry.

#include <cstddef>
#include <cstdint>

#include "core/rng.h"

namespace wf {

/// out[d][j] = Uniform4(seed, pixel[j], sample[j], group[j], stream)[d] for j in [0, n), d in
/// 0..3, bit for bit. Arrays need no alignment; outputs must not alias inputs. An output
/// pointer may be null when that dimension is not needed.
void Uniform4Batch(uint64_t seed, const uint32_t* pixel, const uint32_t* sample, const uint32_t* group, size_t n,
                   float* out0, float* out1, float* out2, float* out3, RngStream stream = RngStream::kPath);

}  // namespace wf
