#pragma once
// The SIMD maths wrappers of core/simd_math-inl.h over arrays, through Highway's dynamic
// dispatch: for the microbenchmark (tools/bench_math.cpp) and for the tests that compare every
// mode with libm and every compiled target's full vectors with its one-lane results.

#include <cstddef>
#include <cstdint>

namespace wf {

/// The functions the kernels call: exp, log, sin, cos, sin and cos from one call, and exp on
/// [kExpNonPositiveMin, 0] (the gaussian filter's).
enum class MathFn : uint8_t { kExp, kLog, kSin, kCos, kSinCos, kExpNonPositive };

/// How a batch is evaluated.
enum class MathLanes : uint8_t {
  kFull,           ///< full vectors of the target (the render kernels' tag)
  kOneLane,        ///< CappedTag<float, 1> of the same target (the scalar APIs' tag)
  kHighwayDirect,  ///< hn::Exp ... called directly on full vectors, bypassing the mode
};

/// "exp", "log", "sin", "cos", "sincos", "exp-".
const char* MathFnName(MathFn fn);

/// out[i] = fn(x[i]) for i < n in the current SimdMath mode (kSinCos: sin to out, cos to out2;
/// out2 is unused otherwise). Any n: the tail runs through a whole vector padded with ones.
/// Arrays need no alignment; outputs must not alias x.
void SimdMathBatch(MathFn fn, MathLanes lanes, const float* x, size_t n, float* out, float* out2 = nullptr);

/// The Highway target SimdMathBatch dispatches to (tests check that targets really switched).
int64_t SimdMathBatchTarget();

}  // namespace wf
