#pragma once
// The path sampler: which generator gives the four values of random-number group `group` of
// (seed, pixel, sample index). Both samplers are pure functions of those keys, so any range of
// samples renders on its own and images do not depend on threads or order of work.
// - independent: Philox (core/rng.h), Nori's `independent` sampler.
// - sobol: groups [0, sequenceGroups) from Owen-scrambled Sobol pairs (core/sobol.h), each of
//   the group's two pairs with its own index shuffle and scrambles (padding); later groups from
//   Philox, the independent sampler's values. Which uses share a pair is the caller's table
//   (kernels/sample_dims.h), given as a PairLayout.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/rng.h"
#include "core/sobol.h"

namespace wf {

enum class SamplerType : uint8_t { kIndependent, kSobol };

/// "independent" or "sobol" (the scene file's and render's names).
const char* SamplerName(SamplerType t);
/// The type of a name; false for an unknown one.
bool ParseSamplerName(const std::string& name, SamplerType* type);

/// Which of a group's four values form the two 2D pairs of the sequence: slots (0,1) and (2,3),
/// or (1,2) and (0,3). The independent sampler ignores it.
enum class PairLayout : uint8_t { k01_23, k12_03 };

/// A render's sampler: its type, seed and how many leading groups come from the sequence.
struct Sampler {
  SamplerType type = SamplerType::kIndependent;
  uint64_t seed = 0;
  uint32_t sequenceGroups = 0;  ///< sobol: groups [0, sequenceGroups) from the sequence
  /// Whether group `group` draws from the Sobol sequence.
  bool FromSequence(uint32_t group) const { return type == SamplerType::kSobol && group < sequenceGroups; }
};

/// Slot of coordinate c (0 or 1) of pair p (0 or 1) in a group laid out as `layout`.
constexpr int PairSlot(PairLayout layout, int p, int c) {
  return layout == PairLayout::k01_23 ? 2 * p + c : (p == 0 ? 1 + c : 3 * c);
}

/// The Sobol sampler's four values of a group (every group, whatever sequenceGroups says).
inline std::array<float, 4> Sobol4(uint64_t seed, PairLayout layout, uint32_t pixel, uint32_t sample,
                                   uint32_t group) {
  const uint32_t key = SobolKey(seed), reversed = ReverseBits32(sample);
  std::array<float, 4> u{};
  for (int p = 0; p < 2; ++p) {
    uint32_t x, y;
    SobolPairBits(reversed, SobolSeeds(key, pixel, group, uint32_t(p)), &x, &y);
    u[size_t(PairSlot(layout, p, 0))] = BitsToUnitFloat(x);
    u[size_t(PairSlot(layout, p, 1))] = BitsToUnitFloat(y);
  }
  return u;
}

/// How many independently scrambled replicates a statistical test splits a sobol estimate
/// into: the points of one sequence are not independent, so the spread of single samples is
/// not the error of their mean, while the replicates' means are independent.
inline constexpr uint32_t kSobolReplicates = 16;

/// Four uniform floats in [0, 1) of group `group` of (pixel, sample) under `sampler`.
inline std::array<float, 4> Sample4(const Sampler& sampler, PairLayout layout, uint32_t pixel, uint32_t sample,
                                    uint32_t group) {
  if (sampler.FromSequence(group)) return Sobol4(sampler.seed, layout, pixel, sample, group);
  return Uniform4(sampler.seed, pixel, sample, group);
}

/// out[d][j] = Sample4(sampler, layout, pixel[j], sample[j], group[j])[d] for j in [0, n), bit
/// for bit, on SIMD lanes. As Uniform4Batch: no alignment needed, outputs must not alias
/// inputs, and a null output is not computed.
void SampleBatch(const Sampler& sampler, PairLayout layout, const uint32_t* pixel, const uint32_t* sample,
                 const uint32_t* group, size_t n, float* out0, float* out1, float* out2, float* out3);

}  // namespace wf
