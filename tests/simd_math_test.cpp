// The SIMD maths knob (core/simd_math.h): every mode of exp, log, sin and cos against libm on
// dense sweeps of the call sites' domains (kExact is libm bit for bit, kHighway is Highway's own
// functions bit for bit and within their documented ulp, kApprox within the bounds that
// core/simd_math-inl.h documents), full vectors against one lane on every compiled target, and
// renders: the default mode is kHighway, and the other modes change images by far less than noise.

#include <gtest/gtest.h>
#include <hwy/highway.h>
#include <hwy/targets.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "tools/analysis/image_metrics.h"
#include "core/simd_math.h"
#include "core/simd_math_batch.h"
#include "kernels/renderer.h"
#include "scene/scene_loader.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

constexpr SimdMath kModes[] = {SimdMath::kExact, SimdMath::kHighway, SimdMath::kApprox};
constexpr MathFn kFns[] = {MathFn::kExp, MathFn::kLog, MathFn::kSin, MathFn::kCos};
constexpr float kTwoPi = 6.28318530717958647692f;

uint32_t Bits(float v) {
  uint32_t b;
  std::memcpy(&b, &v, 4);
  return b;
}
float FromBits(uint32_t b) {
  float v;
  std::memcpy(&v, &b, 4);
  return v;
}
// Floats mapped to integers in their order, so ulp distance is a difference.
int64_t Ordered(float v) {
  const int64_t b = Bits(v);
  return b & 0x80000000u ? -(b & 0x7fffffff) : b;
}
int64_t UlpDistance(float a, float b) { return std::llabs(Ordered(a) - Ordered(b)); }

// Every `stride`-th float from lo to hi (both positive, or both negative by bit pattern).
void AddFloats(std::vector<float>& v, float lo, float hi, uint32_t stride) {
  for (uint64_t b = Bits(lo); b <= Bits(hi); b += stride) v.push_back(FromBits(uint32_t(b)));
}
// n evenly spaced values in [lo, hi).
void AddGrid(std::vector<float>& v, double lo, double hi, int n) {
  for (int i = 0; i < n; ++i) v.push_back(float(lo + (hi - lo) * i / n));
}

// The call sites' domains, densely: Beckmann's exponent in (-87, 0] and the gaussian filter's
// [-alpha r^2, 0]; LogOneMinus's 1 - u in [2^-24, 1]; 2 pi u for u in [0, 1).
std::vector<float> Domain(MathFn fn) {
  std::vector<float> v;
  switch (fn) {
    case MathFn::kExp:
      AddGrid(v, -104.0, 88.0, 1 << 20);
      AddFloats(v, -1.0f, -1e-30f, 1 << 10);  // bit patterns of negative floats grow with magnitude
      for (float x : {0.0f, -0.0f, -87.0f, -87.33f, -87.34f, -88.0f, -200.0f, -1e30f, 88.0f})
        v.push_back(x);
      break;
    case MathFn::kLog:
      AddFloats(v, 0x1p-24f, 1.0f, 97);
      AddFloats(v, 1.0f, FLT_MAX, 4093);
      for (float x : {1.0f, 0x1.fffffep-1f, 0x1p-24f, 0.5f, FLT_MIN}) v.push_back(x);
      break;
    default:
      AddGrid(v, 0.0, kTwoPi, 1 << 21);
      // The float nearest each multiple of pi/2 and its neighbours (sin, cos near 0 or 1), and
      // the hard samples of the warps as the call site computes them.
      for (int k = 0; k <= 4; ++k)
        for (int j = -64; j <= 64; ++j) {
          const float m = float(k * 1.57079632679489661923);
          if (m > 0) v.push_back(FromBits(uint32_t(int64_t(Bits(m)) + j)));
        }
      for (float u : {0.0f, 0x1p-24f, 0.25f, 0.5f, 0.75f, 0x1.fffffep-1f}) v.push_back(u * kTwoPi);
      break;
  }
  return v;
}

double Reference(MathFn fn, float x) {
  switch (fn) {
    case MathFn::kExp:
      return std::exp(double(x));
    case MathFn::kLog:
      return std::log(double(x));
    case MathFn::kSin:
      return std::sin(double(x));
    default:
      return std::cos(double(x));
  }
}
float Libm(MathFn fn, float x) {
  switch (fn) {
    case MathFn::kExp:
      return std::exp(x);
    case MathFn::kLog:
      return std::log(x);
    case MathFn::kSin:
      return std::sin(x);
    default:
      return std::cos(x);
  }
}

std::vector<float> Eval(MathFn fn, SimdMath mode, MathLanes lanes, const std::vector<float>& x) {
  ScopedSimdMath scoped(mode);
  std::vector<float> out(x.size());
  SimdMathBatch(fn, lanes, x.data(), x.size(), out.data());
  return out;
}

TEST(SimdMath, NamesAndDefault) {
  EXPECT_EQ(GetSimdMath(), SimdMath::kHighway);  // each test runs in its own process
  for (SimdMath m : kModes) {
    SimdMath parsed = SimdMath::kHighway;
    ASSERT_TRUE(ParseSimdMath(SimdMathName(m), &parsed));
    EXPECT_EQ(parsed, m);
    EXPECT_NE(std::string(SimdMathChoices()).find(SimdMathName(m)), std::string::npos);
  }
  SimdMath untouched = SimdMath::kApprox;
  EXPECT_FALSE(ParseSimdMath("fast", &untouched));
  EXPECT_FALSE(ParseSimdMath("", &untouched));
  EXPECT_EQ(untouched, SimdMath::kApprox);
  {
    ScopedSimdMath scoped(SimdMath::kExact);
    EXPECT_EQ(GetSimdMath(), SimdMath::kExact);
  }
  EXPECT_EQ(GetSimdMath(), SimdMath::kHighway);
}

TEST(SimdMath, ExactIsLibmBitwise) {
  for (MathFn fn : kFns) {
    const std::vector<float> x = Domain(fn);
    const std::vector<float> got = Eval(fn, SimdMath::kExact, MathLanes::kFull, x);
    size_t bad = 0;
    for (size_t i = 0; i < x.size() && bad < 5; ++i)
      if (Bits(got[i]) != Bits(Libm(fn, x[i]))) {
        ++bad;
        ADD_FAILURE() << MathFnName(fn) << "(" << x[i] << ") = " << got[i] << ", libm " << Libm(fn, x[i]);
      }
  }
}

// Highway documents its float errors as 1 ulp (exp), 4 (log), 3 (sin, cos). Measured here
// against the correctly rounded result; sin and cos near their zeros are measured in absolute
// error too, where an ulp of a tiny result says little.
TEST(SimdMath, HighwayIsHighwayBitwiseAndWithinItsUlpBound) {
  for (MathFn fn : kFns) {
    const std::vector<float> x = Domain(fn);
    const std::vector<float> got = Eval(fn, SimdMath::kHighway, MathLanes::kFull, x);
    const std::vector<float> direct = Eval(fn, SimdMath::kApprox, MathLanes::kHighwayDirect, x);
    const int64_t bound = fn == MathFn::kExp ? 1 : fn == MathFn::kLog ? 4 : 3;
    int64_t maxUlp = 0;
    size_t bad = 0;
    for (size_t i = 0; i < x.size() && bad < 5; ++i) {
      ASSERT_EQ(Bits(got[i]), Bits(direct[i])) << MathFnName(fn) << "(" << x[i] << ")";
      const double ref = Reference(fn, x[i]);
      if (std::fabs(ref) < FLT_MIN) continue;  // subnormal results: Highway flushes below FLT_MIN
      const int64_t ulp = UlpDistance(got[i], float(ref));
      maxUlp = std::max(maxUlp, ulp);
      if (ulp > bound) {
        ++bad;
        ADD_FAILURE() << MathFnName(fn) << "(" << x[i] << ") = " << got[i] << ", " << ulp << " ulp from " << ref;
      }
    }
    std::printf("highway %-4s max %lld ulp over %zu inputs (documented %lld)\n", MathFnName(fn),
                static_cast<long long>(maxUlp), x.size(), static_cast<long long>(bound));
  }
}

// The gaussian filter's exp (MathExpNonPositive) is every mode's MathExp bit for bit on its
// domain [kExpNonPositiveMin, 0]: every 509th negative float there (1.8e6 inputs, down to the
// smallest subnormals), the ends and both zeros; full vectors and one lane, on every target.
TEST(SimdMath, ExpNonPositiveIsExpBitwise) {
  std::vector<float> x;
  AddFloats(x, -0.0f, -87.33f, 509);
  for (float v : {0.0f, -0.0f, -87.33f, -87.0f, -8.0f, -1.0f, -0x1p-149f}) x.push_back(v);
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  for (int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    SCOPED_TRACE(hwy::TargetName(target));
    for (SimdMath mode : kModes)
      for (MathLanes lanes : {MathLanes::kFull, MathLanes::kOneLane}) {
        if (mode == SimdMath::kExact && lanes == MathLanes::kFull && target != targets.front()) continue;  // libm
        const std::vector<float> fast = Eval(MathFn::kExpNonPositive, mode, lanes, x);
        const std::vector<float> exp = Eval(MathFn::kExp, mode, lanes, x);
        size_t bad = 0;
        for (size_t i = 0; i < x.size() && bad < 5; ++i)
          if (Bits(fast[i]) != Bits(exp[i])) {
            ++bad;
            ADD_FAILURE() << SimdMathName(mode) << " exp(" << x[i] << "): " << fast[i] << " vs " << exp[i];
          }
      }
  }
  hwy::SetSupportedTargetsForTest(0);
}

// kApprox against the bounds of core/simd_math-inl.h on the current target.
void ApproxWithinBounds(const char* target) {
  SCOPED_TRACE(target);
  for (MathFn fn : kFns) {
    const std::vector<float> x = Domain(fn);
    const std::vector<float> got = Eval(fn, SimdMath::kApprox, MathLanes::kFull, x);
    double maxErr = 0;
    size_t bad = 0;
    for (size_t i = 0; i < x.size() && bad < 5; ++i) {
      const double ref = Reference(fn, x[i]);
      const double y = got[i];
      bool ok = std::isfinite(y);
      double err = 0;
      if (fn == MathFn::kExp) {
        if (x[i] > 88.0f) continue;
        // Relative where the result is a normal float, absolute below.
        err = ref >= FLT_MIN ? std::fabs(y - ref) / ref : 0;
        ok = ok && (ref >= FLT_MIN ? err <= 3.0e-6 : std::fabs(y - ref) < FLT_MIN);
      } else if (fn == MathFn::kLog) {
        err = ref != 0 ? std::fabs(y - ref) / std::fabs(ref) : std::fabs(y);
        ok = ok && (ref != 0 ? err <= 3.0e-7 : y == 0);
      } else {
        err = std::fabs(y - ref);
        ok = ok && err <= 1.1e-6;
      }
      maxErr = std::max(maxErr, err);
      if (!ok) {
        ++bad;
        ADD_FAILURE() << target << " " << MathFnName(fn) << "(" << x[i] << ") = " << got[i] << ", reference " << ref;
      }
    }
    std::printf("approx  %-6s %-4s max %s error %.3g over %zu inputs\n", target, MathFnName(fn),
                fn == MathFn::kSin || fn == MathFn::kCos ? "absolute" : "relative", maxErr, x.size());
  }
  // The edge cases the call sites rely on, and those the header documents.
  ScopedSimdMath scoped(SimdMath::kApprox);
  const std::vector<float> edges = {0.0f, -INFINITY, -1e30f, -88.0f, 89.0f};
  std::vector<float> e(edges.size());
  SimdMathBatch(MathFn::kExp, MathLanes::kFull, edges.data(), edges.size(), e.data());
  EXPECT_EQ(e[0], 1.0f);
  EXPECT_EQ(e[1], 0.0f);
  EXPECT_EQ(e[2], 0.0f);
  EXPECT_EQ(e[3], 0.0f);
  EXPECT_EQ(e[4], INFINITY);
  const std::vector<float> logIn = {1.0f, 0.0f, FLT_MIN / 8};
  std::vector<float> l(logIn.size());
  SimdMathBatch(MathFn::kLog, MathLanes::kFull, logIn.data(), logIn.size(), l.data());
  EXPECT_EQ(l[0], 0.0f);
  EXPECT_NEAR(l[1], std::log(FLT_MIN), 1e-4);
  EXPECT_NEAR(l[2], std::log(FLT_MIN), 1e-4);
  const float zero = 0.0f;
  float s, c;
  SimdMathBatch(MathFn::kSinCos, MathLanes::kFull, &zero, 1, &s, &c);
  EXPECT_EQ(Bits(s), Bits(0.0f));
  EXPECT_EQ(c, 1.0f);
}

// The bounds documented in core/simd_math-inl.h (the measured maxima rounded up), on every
// compiled target (those without FMA round the polynomials differently).
TEST(SimdMath, ApproxWithinDocumentedBounds) {
  for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    ApproxWithinBounds(hwy::TargetName(target));
  }
  hwy::SetSupportedTargetsForTest(0);
}

// Full vectors against CappedTag<float, 1> of the same target, bit for bit, in every mode: the
// render kernels and the scalar APIs (statistical tests) must compute the same numbers. Also
// sincos against sin and cos alone.
TEST(SimdMath, LanesMatchOneLaneOnEveryTarget) {
  std::vector<std::vector<float>> domains;
  for (MathFn fn : kFns) domains.push_back(Domain(fn));
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  for (int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    EXPECT_EQ(SimdMathBatchTarget(), target) << hwy::TargetName(target);
    for (SimdMath mode : kModes) {
      for (size_t f = 0; f < std::size(kFns); ++f) {
        const std::vector<float>& x = domains[f];
        const std::vector<float> full = Eval(kFns[f], mode, MathLanes::kFull, x);
        const std::vector<float> one = Eval(kFns[f], mode, MathLanes::kOneLane, x);
        size_t differ = 0;
        for (size_t i = 0; i < x.size(); ++i) differ += Bits(full[i]) != Bits(one[i]);
        EXPECT_EQ(differ, 0u) << hwy::TargetName(target) << " " << SimdMathName(mode) << " "
                              << MathFnName(kFns[f]);
      }
      const std::vector<float>& x = domains[2];
      std::vector<float> s(x.size()), c(x.size());
      {
        ScopedSimdMath scoped(mode);
        SimdMathBatch(MathFn::kSinCos, MathLanes::kFull, x.data(), x.size(), s.data(), c.data());
      }
      const std::vector<float> sinAlone = Eval(MathFn::kSin, mode, MathLanes::kFull, x);
      const std::vector<float> cosAlone = Eval(MathFn::kCos, mode, MathLanes::kFull, x);
      size_t differ = 0;
      for (size_t i = 0; i < x.size(); ++i)
        differ += Bits(s[i]) != Bits(sinAlone[i]) || Bits(c[i]) != Bits(cosAlone[i]);
      EXPECT_EQ(differ, 0u) << hwy::TargetName(target) << " " << SimdMathName(mode) << " sincos";
    }
  }
  hwy::SetSupportedTargetsForTest(0);
}

RenderSettings SmallRender(uint64_t seed) {
  RenderSettings s;
  s.width = 32;
  s.height = 24;
  s.spp = 8;
  s.seed = seed;
  return s;
}

// The default mode renders bitwise what kHighway renders; kExact and kApprox perturb directions
// and weights by ~1e-6 relative, which moves a path only where it grazes an edge or a roulette
// threshold. With the same seed their images must then differ from kHighway's by under a tenth
// of the difference between two seeds of kHighway (the render's own noise): maths error far
// below what the samples cost. The cbox has the gaussian filter and diffuse warps (exp, sin,
// cos); the tori add Beckmann sampling and densities (exp, log).
TEST(SimdMath, RenderModesDifferByLessThanNoise) {
  for (const char* file : {"/scenes/cbox/cbox.xml", "/scenes/microfacet/microfacet-tori.xml"}) {
    const SceneDesc scene = LoadScene(test::DataDir() + file);
    ASSERT_EQ(GetSimdMath(), SimdMath::kHighway);
    const Image byDefault = RenderScene(scene, SmallRender(1)).image;
    Image image[3];
    for (SimdMath mode : kModes) {
      ScopedSimdMath scoped(mode);
      image[int(mode)] = RenderScene(scene, SmallRender(1)).image;
    }
    const Image& highway = image[int(SimdMath::kHighway)];
    EXPECT_TRUE(byDefault.BitwiseEqual(highway)) << file;
    const Image otherSeed = RenderScene(scene, SmallRender(2)).image;
    const double noise = CompareImages(otherSeed, highway).all.relMse;
    ASSERT_GT(noise, 0.0) << file;
    for (SimdMath mode : {SimdMath::kExact, SimdMath::kApprox}) {
      const ImageMetrics m = CompareImages(image[int(mode)], highway);
      std::printf("%s %-7s relMSE to highway %.3g (two seeds: %.3g), mean %.6g vs %.6g\n", file, SimdMathName(mode),
                  m.all.relMse, noise, m.all.meanTest, m.all.meanReference);
      EXPECT_GT(m.all.relMse, 0.0) << file << " " << SimdMathName(mode) << ": the mode did not reach the kernels";
      EXPECT_LT(m.all.relMse, 0.1 * noise) << file << " " << SimdMathName(mode);
      EXPECT_NEAR(m.all.meanTest, m.all.meanReference, 1e-3 * m.all.meanReference) << file;
      for (size_t i = 0; i < 3 * image[int(mode)].PixelCount(); ++i)
        ASSERT_TRUE(std::isfinite(image[int(mode)].Data()[i])) << file << " " << SimdMathName(mode);
    }
  }
}

}  // namespace
}  // namespace wf
