#include "kernels/bsdf_kernels.h"

#include <memory>

#include "core/parallel.h"
#include "core/rng_simd.h"
#include "kernels/bsdf_lanes.h"
#include "kernels/bsdf_queue_lanes.h"
#include "kernels/sample_dims.h"

namespace wf {
namespace {

// Gathers entries[0, m) of one chunk into the lane buffers; lanes [m, padded) repeat the
// last entry so whole vectors stay valid (`lanes` gets the padded entry list). The copies sit
// in the same vector as the entry itself, so the scatter's read-modify-writes of the entry all
// start from its values before the kernel.
void Gather(BsdfType type, const SceneTables& t, uint64_t seed, const uint32_t* entries, size_t m, size_t padded,
            const RayQueue& q, const ShadowQueue* shadows, uint32_t* lanes, float* u3,
            BsdfLaneBuffers& b) {
  for (size_t j = 0; j < padded; ++j) lanes[j] = entries[j < m ? j : m - 1];
  // Directions, parameters and random-number keys on lanes, then the chunk's random numbers
  // in one SIMD call.
  BsdfRngKeys keys;
  BsdfGatherLanes(type, lanes, m, t, q, shadows, &b, &keys);
  Uniform4Batch(seed, keys.pixel, keys.sample, keys.group, padded, b.u1, b.u2, u3, nullptr);
}

}  // namespace

void RunBsdfKernel(BsdfType type, const SceneTables& t, const PathMode& mode, uint64_t seed, const uint32_t* entries,
                   size_t n, RayQueue* q, ShadowQueue* shadows) {
  const bool evalLight = shadows != nullptr && !IsDeltaBsdf(type);
  ParallelChunks(n, kBsdfChunk, [&](size_t begin, size_t end) {
    // Lane buffers are per task: 30 KB, too big for some thread stacks.
    // Zeroed once: a type leaves the parameters it does not read as they were.
    thread_local std::unique_ptr<BsdfLaneBuffers> buffers(new BsdfLaneBuffers());
    BsdfLaneBuffers& b = *buffers;
    alignas(64) uint32_t lanes[kBsdfChunk];
    alignas(64) float u3[kBsdfChunk];
    const size_t m = end - begin;
    const size_t padded = RoundUpToLanes(m);
    ShadowQueue* light = evalLight ? shadows : nullptr;
    Gather(type, t, seed, entries + begin, m, padded, *q, light, lanes, u3, b);
    BsdfLanes(int(type), evalLight, padded, &b);
    BsdfScatterLanes(lanes, m, mode, u3, b, q, light);
  });
}

}  // namespace wf
