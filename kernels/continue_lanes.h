#pragma once
// The SIMD pass of continue-paths: given each entry's survival factor (0: the path ends; else
// 1 / survival probability, 1 where roulette does not apply), moves the survivors down to
// position j onwards with depth + 1, reset ray extents and scaled throughput, by
// compress-stores in place.

#include <cstddef>

#include "kernels/queues.h"

namespace wf {

/// Entries per pass.
inline constexpr size_t kContinueChunk = 256;

/// Compacts entries [base, base + n) of q (n <= kContinueChunk; factor[0, n)) to positions
/// j, j + 1, ... (j <= base); returns the next free position.
size_t ContinueLanes(const float* factor, size_t n, size_t base, size_t j, RayQueue* q);

}  // namespace wf
