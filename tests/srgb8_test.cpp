// The PNG previews' table-driven sRGB bytes against the curve evaluated in double: the same
// byte for every threshold and its neighbours, a dense stride through all floats of (0, 1),
// and the values outside it.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/image.h"
#include "core/srgb8.h"

namespace wf {
namespace {

TEST(Srgb8Test, TablesGiveTheCurvesBytes) {
  // Every 61st float of [0, 1] (17 million values), every level's first float and the floats
  // around it.
  for (uint32_t bits = 0; bits <= 0x3F800000u; bits += 61) {
    const float v = std::bit_cast<float>(bits);
    ASSERT_EQ(EncodeSrgb8(v), EncodeSrgb8Exact(v)) << v;
  }
  int levels = 0;
  for (uint32_t bits = 1; bits < 0x3F800000u;) {
    // The next level's first float: the bisection the tables make, done here without them.
    const unsigned k = EncodeSrgb8Exact(std::bit_cast<float>(bits));
    if (k == 255) break;
    uint32_t lo = bits, hi = 0x3F800000u;
    while (lo < hi) {
      const uint32_t mid = lo + (hi - lo) / 2;
      if (EncodeSrgb8Exact(std::bit_cast<float>(mid)) > k) hi = mid;
      else lo = mid + 1;
    }
    for (uint32_t b = lo - 4; b <= lo + 4; ++b) {
      const float v = std::bit_cast<float>(b);
      ASSERT_EQ(EncodeSrgb8(v), EncodeSrgb8Exact(v)) << v;
    }
    bits = lo;
    ++levels;
  }
  EXPECT_EQ(levels, 255) << "every byte from 0 to 255 is some value's";
}

TEST(Srgb8Test, ValuesOutsideTheUnitInterval) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = HUGE_VALF;
  for (float v : {0.0f, -0.0f, -1e-30f, -1.0f, -inf, nan}) EXPECT_EQ(EncodeSrgb8(v), 0) << v;
  for (float v : {1.0f, 1.0000001f, 2.0f, 1e30f, inf}) EXPECT_EQ(EncodeSrgb8(v), 255) << v;
  EXPECT_EQ(EncodeSrgb8(std::numeric_limits<float>::denorm_min()), 0);
  EXPECT_EQ(EncodeSrgb8(0.18f), 118);  // mid grey: 0.4614 x 255 = 117.6
}

}  // namespace
}  // namespace wf
