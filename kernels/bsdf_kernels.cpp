#include "kernels/bsdf_kernels.h"

#include "core/parallel.h"
#include "core/sampler.h"
#include "kernels/sample_dims.h"
#include "kernels/bsdf_vectors.h"

namespace wf {

void RunBsdfKernel(BsdfType type, const SceneTables& t, const PathMode& mode, const Sampler& sampler,
                   const uint32_t* entries, size_t n, RayQueue* q, ShadowQueue* shadows) {
  ParallelChunks(n, kBsdfChunk, [&](size_t begin, size_t end) {
    // Lanes [m, padded) repeat the last entry so whole vectors stay valid. The copies sit in
    // the same vector as the entry itself, so its read-modify-writes all start from its
    // values before the kernel.
    alignas(64) uint32_t lanes[kBsdfChunk];
    const size_t m = end - begin;
    const size_t padded = RoundUpToLanes(m);
    for (size_t j = 0; j < padded; ++j) lanes[j] = entries[begin + (j < m ? j : m - 1)];
    // The chunk's random numbers in one SIMD call (independent vectors side by side keep
    // Philox's multipliers busy), then the kernel's vectors.
    BsdfRngKeys keys;
    BsdfKeyLanes(lanes, m, *q, &keys);
    BsdfRandom u;
    // u3 only decides Whitted's continuation at delta vertices.
    float* const u3 = mode.deltaContinueProbability < 1.0f ? u.u3 : nullptr;
    SampleBatch(sampler, kBsdfLayout, keys.pixel, keys.sample, keys.group, padded, u.u1, u.u2, u3, nullptr);
    BsdfVectors(type, lanes, m, t, mode, u, q, shadows);
  });
}

}  // namespace wf
