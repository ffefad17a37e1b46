#pragma once
// Counter-based random numbers: every value is a pure function of
// (seed, pixel, sample index, dimension), so an image is bitwise identical for any thread count,
// chunk size or order of work, and any range of sample indices can be rendered on its own.
//
// Generator: Philox4x32-10 (Salmon et al. 2011, "Parallel random numbers: as easy as 1, 2, 3"),
// key = seed, counter = (pixel, sample, dimension group, stream). One call gives four 32-bit
// values: dimensions 4g .. 4g+3 of that (pixel, sample). Passes BigCrush per the paper.

#include <array>
#include <cstdint>

namespace wf {

/// Philox4x32 with 10 rounds. `ctr` is the counter, `key` the 64-bit key as two words.
inline std::array<uint32_t, 4> Philox4x32(std::array<uint32_t, 4> ctr, std::array<uint32_t, 2> key) {
  constexpr uint32_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;
  constexpr uint32_t kW0 = 0x9E3779B9u, kW1 = 0xBB67AE85u;
  for (int round = 0; round < 10; ++round) {
    const uint64_t p0 = uint64_t(kM0) * ctr[0];
    const uint64_t p1 = uint64_t(kM1) * ctr[2];
    ctr = {uint32_t(p1 >> 32) ^ ctr[1] ^ key[0], uint32_t(p1), uint32_t(p0 >> 32) ^ ctr[3] ^ key[1],
           uint32_t(p0)};
    key[0] += kW0;
    key[1] += kW1;
  }
  return ctr;
}

/// Maps 32 random bits to a float in [0, 1): the top 24 bits, so 1 is never returned.
inline float BitsToUnitFloat(uint32_t bits) { return float(bits >> 8) * 0x1p-24f; }

/// Which consumer a counter belongs to, so that independent uses never share values.
enum class RngStream : uint32_t {
  kPath = 0,       ///< camera and path sampling (dimension groups listed in kernels/sample_dims.h)
  kTest = 1,       ///< statistical tests and tools
};

/// Four uniform floats in [0,1): dimensions 4*group .. 4*group+3 of (pixel, sample).
inline std::array<float, 4> Uniform4(uint64_t seed, uint32_t pixel, uint32_t sample, uint32_t group,
                                     RngStream stream = RngStream::kPath) {
  const auto bits = Philox4x32({pixel, sample, group, uint32_t(stream)},
                               {uint32_t(seed), uint32_t(seed >> 32)});
  return {BitsToUnitFloat(bits[0]), BitsToUnitFloat(bits[1]), BitsToUnitFloat(bits[2]),
          BitsToUnitFloat(bits[3])};
}

/// A sequential generator for tests and tools (not for rendering): the n-th call returns
/// dimension n of a fixed (seed, pixel) counter, so sequences are reproducible.
class SequenceRng {
 public:
  explicit SequenceRng(uint64_t seed, uint32_t streamId = 0) : seed_(seed), id_(streamId) {}
  /// Next uniform float in [0, 1).
  float Next() {
    if (i_ == 4) {
      const auto bits = Philox4x32({id_, uint32_t(n_), uint32_t(n_ >> 32), uint32_t(RngStream::kTest)},
                                   {uint32_t(seed_), uint32_t(seed_ >> 32)});
      for (int k = 0; k < 4; ++k) buf_[k] = BitsToUnitFloat(bits[k]);
      ++n_;
      i_ = 0;
    }
    return buf_[i_++];
  }

 private:
  uint64_t seed_;
  uint32_t id_;
  uint64_t n_ = 0;
  int i_ = 4;
  std::array<float, 4> buf_{};
};

}  // namespace wf
