#include "kernels/continue_paths.h"

#include <algorithm>

#include "core/sampler.h"
#include "kernels/sample_dims.h"
#include "kernels/continue_lanes.h"

namespace wf {

void ContinuePaths(RayQueue* q, const PathMode& mode, const Sampler& sampler) {
  RayQueue& r = *q;
  size_t survivors = 0;
  for (size_t b = 0; b < r.size; b += kContinueChunk) {
    const size_t e = std::min(r.size, b + kContinueChunk);
    // Each entry's fate: 0 ends it (miss, no continuation, bounce cap, roulette), else the
    // factor its throughput is scaled by (1 / survival probability, 1 without roulette).
    alignas(64) float factor[kContinueChunk];
    alignas(64) RouletteLanes roulette;
    if (ContinueFates(r, b, e - b, mode, factor, &roulette)) {
      // Roulette's random numbers for the whole chunk in one SIMD call, keyed straight from the
      // queue's pixel and sample columns (whole vectors: the columns are padded to them).
      alignas(64) float u[kContinueChunk + 16];
      const size_t padded = RoundUpToLanes(e - b);
      SampleBatch(sampler, kBsdfLayout, r.pixel.data() + b, r.sample.data() + b, roulette.group, padded, nullptr,
                  nullptr, nullptr, u);
      RouletteFactors(roulette, u, e - b, factor);
    }
    survivors += ContinueLanes(factor, e - b, b, q);
  }
  // The ended paths stay in the queue until compact-hits; a queue with no survivor is empty.
  r.live = survivors;
  if (survivors == 0) r.size = 0;
}

}  // namespace wf
