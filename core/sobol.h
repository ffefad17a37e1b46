#pragma once
// Owen-scrambled Sobol points, one 2D pair at a time (scalar reference; core/sobol_simd.h computes
// the same bits on SIMD lanes).
//
// A pair is the first two dimensions of the Sobol sequence, a (0,2)-sequence in base 2: every
// block of 2^m consecutive points aligned at a multiple of 2^m is a (0,m,2)-net, one point in
// every elementary interval of area 2^-m. Each pair of a sample gets its own randomisation
// (Burley 2020, "Practical Hash-based Owen Scrambling"):
// - the sample index is shuffled by a nested uniform (Owen) scramble of its bits, so each pair
//   walks the sequence in its own order: aligned blocks of indices still map to aligned blocks
//   of points (prefixes of 2^m samples stay nets), and pairs padded side by side are
//   decorrelated;
// - each coordinate is Owen-scrambled, which keeps every net a net and makes each point
//   uniform on [0,1)^2, so the estimate stays unbiased.
// The scrambles are hash-based: bit b of the value is flipped by a function of the bits below b
// (in the reversed order that makes them the more significant digits). The hash is Vegdahl's
// improved Laine-Karras permutation ("Building a better LK hash", 2022).

#include <cstdint>

namespace wf {

/// The bits of x in reverse order (bit 0 becomes bit 31).
inline uint32_t ReverseBits32(uint32_t x) {
  x = (x >> 16) | (x << 16);
  x = ((x & 0xFF00FF00u) >> 8) | ((x & 0x00FF00FFu) << 8);
  x = ((x & 0xF0F0F0F0u) >> 4) | ((x & 0x0F0F0F0Fu) << 4);
  x = ((x & 0xCCCCCCCCu) >> 2) | ((x & 0x33333333u) << 2);
  x = ((x & 0xAAAAAAAAu) >> 1) | ((x & 0x55555555u) << 1);
  return x;
}

/// A permutation of 32-bit words in which bit b of the result is bit b of x flipped by a
/// function of bits 0..b-1 of x and of the seed: on bit-reversed values, an Owen scramble.
inline uint32_t LaineKarrasPermutation(uint32_t x, uint32_t seed) {
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return x;
}

/// A 32-bit integer hash with good avalanche (two multiplies), for the scramble seeds.
inline uint32_t MixBits32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x21f0aaadu;
  x ^= x >> 15;
  x *= 0x735a2d97u;
  x ^= x >> 15;
  return x;
}

/// Sobol's second dimension, bit-reversed: reverse(x1) of index i given i itself. Its generator
/// matrix is Pascal's triangle mod 2 (bit j of i reaches digit k when k is a submask of j, by
/// Lucas's theorem), so reversed digit k is the XOR of the index bits whose positions are
/// supermasks of k: five masked shifts.
inline uint32_t SobolSecondReversed(uint32_t i) {
  i ^= (i >> 1) & 0x55555555u;
  i ^= (i >> 2) & 0x33333333u;
  i ^= (i >> 4) & 0x0F0F0F0Fu;
  i ^= (i >> 8) & 0x00FF00FFu;
  i ^= (i >> 16) & 0x0000FFFFu;
  return i;
}

/// The three seeds of one pair: the index shuffle's and each coordinate's scramble.
struct SobolPairSeeds {
  uint32_t shuffle, x, y;
};

/// Seeds of pair `pair` (0 or 1) of random-number group `group` at a pixel, from the render's
/// 32-bit key (SobolKey). Distinct (pixel, group, pair) give unrelated seeds.
inline SobolPairSeeds SobolSeeds(uint32_t key, uint32_t pixel, uint32_t group, uint32_t pair) {
  const uint32_t p = MixBits32(pixel ^ key);
  const uint32_t h = MixBits32(p + (2 * group + pair + 1) * 0x9E3779B9u);
  return {h, MixBits32(h ^ 0x2545F491u), MixBits32(h ^ 0x68E31DA4u)};
}

/// The 32-bit key of a render seed (all of its 64 bits count).
inline uint32_t SobolKey(uint64_t seed) { return MixBits32(uint32_t(seed) ^ MixBits32(uint32_t(seed >> 32) + 1u)); }

/// The scrambled pair of sample index `sample` as 32-bit fixed-point values (the top bits are
/// the coarse digits); `reversedSample` is ReverseBits32(sample), shared by a sample's pairs.
inline void SobolPairBits(uint32_t reversedSample, const SobolPairSeeds& s, uint32_t* x, uint32_t* y) {
  const uint32_t index = ReverseBits32(LaineKarrasPermutation(reversedSample, s.shuffle));
  // Owen scramble of a coordinate v: reverse(LK(reverse(v))). Dimension one is reverse(index),
  // and SobolSecondReversed gives dimension two already reversed.
  *x = ReverseBits32(LaineKarrasPermutation(index, s.x));
  *y = ReverseBits32(LaineKarrasPermutation(SobolSecondReversed(index), s.y));
}

}  // namespace wf
