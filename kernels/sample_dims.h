#pragma once
// Which random dimensions each stage uses. Sample4(sampler, layout, pixel, sample, group)
// gives 4 values; every stage owns fixed groups so that changing one stage never shifts
// another's numbers and the wavefront engine and a scalar reference loop draw identical samples.
//
// The table (slot: use; the sobol sampler's 2D pairs in brackets, each its own padded
// Owen-scrambled Sobol (0,2)-sequence):
//   group 0             camera   0 film x, 1 film y [pair 0]; 2 lens u, 3 lens v [pair 1]
//   BsdfGroup(d)        bounce d 0 BSDF u1 (lobe, then direction), 1 BSDF u2 [pair 0];
//                                2 continue at a delta vertex (whitted), 3 roulette [pair 1]
//   LightGroup(d)       bounce d 1 light u1 (triangle, then point), 2 light u2 [pair 0];
//                                0 emitter choice, 3 spare [pair 1]
// Bounces 0 .. kSequenceDepth - 1 draw from the sequence, deeper ones Philox (the independent
// sampler's values): every pair is the sequence's best one, dimensions 1 and 2 of Sobol, so
// the table need not rank uses, only end where stratification stops paying.

#include <cstdint>

#include "core/sampler.h"

namespace wf {

/// Group 0: film jitter x, y and lens u, v.
inline constexpr uint32_t kCameraGroup = 0;
/// Per bounce (depth d = 0 at the camera hit): BSDF / direction sampling u1, u2, lobe choice,
/// russian roulette.
inline constexpr uint32_t BsdfGroup(uint32_t depth) { return 1 + 2 * depth; }
/// Per bounce: light sampling: emitter choice, u1, u2, spare.
inline constexpr uint32_t LightGroup(uint32_t depth) { return 2 + 2 * depth; }

/// The groups' slot pairs for the sobol sampler (the table above).
inline constexpr PairLayout kCameraLayout = PairLayout::k01_23;
inline constexpr PairLayout kBsdfLayout = PairLayout::k01_23;
inline constexpr PairLayout kLightLayout = PairLayout::k12_03;

/// Bounces whose groups draw from the Sobol sequence; deeper ones draw Philox.
inline constexpr uint32_t kSequenceDepth = 6;
/// The groups of those bounces (with the camera's): Sampler::sequenceGroups of a render.
inline constexpr uint32_t kSequenceGroups = LightGroup(kSequenceDepth - 1) + 1;

/// The path sampler of a render: `type` keyed by `seed`, with the table's sequence depth.
inline Sampler PathSampler(SamplerType type, uint64_t seed) { return {type, seed, kSequenceGroups}; }

}  // namespace wf
