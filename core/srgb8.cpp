#include "core/srgb8.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>

#include "core/image.h"

namespace wf {

unsigned char EncodeSrgb8Exact(float linear) {
  if (!(linear > 0.0f)) return 0;  // negative, zero and NaN
  if (linear >= 1.0f) return 255;
  const float e = LinearToSrgb(linear) * 255.0f + 0.5f;
  return static_cast<unsigned char>(std::min(e, 255.0f));
}

namespace {

// The encoding grows with the value, so byte k starts at a threshold: the least float whose
// exact encoding is at least k, found by bisection over the bit patterns of (0, 1) (positive
// floats order as their bits). A value's byte is then the number of thresholds at or below
// it. The floats of (0, 1) fall into buckets by their top 16 bits (exponent and 7 mantissa
// bits); each bucket's entry is the byte at its first float, and the few thresholds inside a
// bucket (at most one on this curve) are compared one by one.
struct Srgb8Tables {
  std::array<uint32_t, 256> threshold{};  // bit patterns; [0] unused
  std::array<uint8_t, (0x3F800000u >> 16)> bucket{};

  Srgb8Tables() {
    for (int k = 1; k < 256; ++k) {
      uint32_t lo = 1, hi = 0x3F800000u;  // encode(hi) = 255 >= k
      while (lo < hi) {
        const uint32_t mid = lo + (hi - lo) / 2;
        if (EncodeSrgb8Exact(std::bit_cast<float>(mid)) >= k) hi = mid;
        else lo = mid + 1;
      }
      threshold[size_t(k)] = lo;
    }
    for (uint32_t b = 0; b < bucket.size(); ++b)
      bucket[b] = EncodeSrgb8Exact(std::bit_cast<float>(std::max(b << 16, 1u)));
  }
};

const Srgb8Tables& Tables() {
  static const Srgb8Tables tables;
  return tables;
}

}  // namespace

unsigned char EncodeSrgb8(float linear) {
  if (!(linear > 0.0f)) return 0;
  if (linear >= 1.0f) return 255;
  const Srgb8Tables& t = Tables();
  const uint32_t bits = std::bit_cast<uint32_t>(linear);
  unsigned k = t.bucket[bits >> 16];
  while (k < 255 && bits >= t.threshold[k + 1]) ++k;
  return static_cast<unsigned char>(k);
}

}  // namespace wf
