// Ray origins leaving a surface: the float stepping matches std::nextafter, and error-bounded
// offsets put the origin strictly on the side the ray leaves on, at every scene scale.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "core/rng.h"
#include "kernels/ray_offset.h"

namespace wf {
namespace {

TEST(RayOffset, NextFloatMatchesNextafter) {
  const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, std::numeric_limits<float>::denorm_min(),
                           -std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::max(),
                           -std::numeric_limits<float>::max(), std::numeric_limits<float>::min(), 1e-30f, -3e7f};
  for (float v : special) {
    EXPECT_EQ(NextFloatUp(v), std::nextafter(v, INFINITY)) << v;
    EXPECT_EQ(NextFloatDown(v), std::nextafter(v, -INFINITY)) << v;
  }
  EXPECT_EQ(NextFloatUp(INFINITY), INFINITY);
  EXPECT_EQ(NextFloatDown(-INFINITY), -INFINITY);
  SequenceRng rng(7);
  for (int i = 0; i < 100000; ++i) {
    // Random bit patterns cover every exponent; NaN and infinities are skipped.
    const uint32_t bits = uint32_t(rng.Next() * 4294967296.0);
    float v;
    std::memcpy(&v, &bits, 4);
    if (!std::isfinite(v)) continue;
    ASSERT_EQ(NextFloatUp(v), std::nextafter(v, INFINITY)) << v;
    ASSERT_EQ(NextFloatDown(v), std::nextafter(v, -INFINITY)) << v;
  }
}

TEST(RayOffset, OriginLeavesOnTheRaysSideAtEveryScale) {
  SequenceRng rng(11);
  for (float scale : {1e-4f, 1e-2f, 1.0f, 1e2f, 1e4f, 1e6f}) {
    for (int i = 0; i < 2000; ++i) {
      // A random triangle far from the origin (large coordinates, small triangle: the hard case).
      const Vec3 c{scale * (rng.Next() - 0.5f) * 100, scale * (rng.Next() - 0.5f) * 100, scale * rng.Next() * 100};
      const Vec3 p0 = c, p1 = c + Vec3{scale * rng.Next(), 0, scale * rng.Next()},
                 p2 = c + Vec3{0, scale * rng.Next(), scale * rng.Next()};
      const Vec3 cr = Cross(p1 - p0, p2 - p0);
      if (!(Length(cr) > 0)) continue;
      const Vec3 n = cr / Length(cr);
      const float b1 = rng.Next() * 0.5f, b2 = rng.Next() * 0.5f, b0 = 1 - b1 - b2;
      const Vec3 p = p0 * b0 + p1 * b1 + p2 * b2;
      const float err = HitPointError(p0, p1, p2, b0, b1, b2, n);
      for (float side : {1.0f, -1.0f}) {
        const Vec3 dir = Normalize(n * side + Vec3{0.3f, -0.2f, 0.1f} * rng.Next());
        const Vec3 o = OffsetRayOrigin(p, n, err, dir);
        // Signed distance of o from the exact plane, computed in double.
        const double d = (double(o.x) - p0.x) * n.x + (double(o.y) - p0.y) * n.y + (double(o.z) - p0.z) * n.z;
        ASSERT_GT(d * side, 0.0) << "scale " << scale << " triangle " << i;
        ASSERT_TRUE(std::isfinite(o.x) && std::isfinite(o.y) && std::isfinite(o.z));
      }
    }
  }
}

}  // namespace
}  // namespace wf
