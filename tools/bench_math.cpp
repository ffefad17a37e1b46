// bench's math/<fn>/<mode> benchmarks: exp, log, sin, cos and sincos of core/simd_math-inl.h in
// each SimdMath mode, on full vectors of the best target (16 lanes with AVX-512), over inputs
// from the call sites' domains. Counter `evals`: evaluations per second, so the README can
// say what each mode costs per call (the render-time cost is tools/speed_math.sh's table).
//
// Registered by a static initializer: this file is compiled into the bench executable itself
// (not a static library, where an unreferenced object would be dropped), and so the math
// benchmarks need no scene capture (`bench data/scenes/cbox/cbox.xml --benchmark_filter=^math/`).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/simd_math.h"
#include "core/simd_math_batch.h"

namespace wf {
namespace {

constexpr size_t kInputs = 4096;  // 16 KiB in, 32 KiB out: in L1/L2, so the maths is timed

// Inputs spread over the domain the kernels call fn on.
std::vector<float> Inputs(MathFn fn) {
  std::vector<float> x(kInputs);
  for (size_t i = 0; i < kInputs; ++i) {
    // The grid (k + 0.5) / kInputs in a scrambled order (an odd multiplier permutes it), so
    // neighbouring lanes are unalike as in the kernels.
    const float u = (float((i * 2654435761u) % kInputs) + 0.5f) / float(kInputs);
    switch (fn) {
      case MathFn::kExp:
        x[i] = -20.0f * u;  // Beckmann exponents and gaussian filter weights
        break;
      case MathFn::kExpNonPositive:
        x[i] = -8.0f * u;  // Nori's gaussian filter: alpha x^2 in [-8, 0]
        break;
      case MathFn::kLog:
        x[i] = 1.0f - u;  // LogOneMinus: 1 - u
        break;
      default:
        x[i] = 6.28318530717958647692f * u;  // 2 pi u
        break;
    }
  }
  return x;
}

void BenchMath(benchmark::State& state, MathFn fn, SimdMath mode) {
  const std::vector<float> x = Inputs(fn);
  std::vector<float> a(kInputs), b(kInputs);
  ScopedSimdMath scoped(mode);
  for (auto _ : state) {
    SimdMathBatch(fn, MathLanes::kFull, x.data(), kInputs, a.data(), b.data());
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  state.counters["evals"] =
      benchmark::Counter(double(kInputs), benchmark::Counter::kIsIterationInvariantRate);
}

bool RegisterMathBenchmarks() {
  for (MathFn fn : {MathFn::kExp, MathFn::kExpNonPositive, MathFn::kLog, MathFn::kSin, MathFn::kCos, MathFn::kSinCos})
    for (SimdMath mode : {SimdMath::kExact, SimdMath::kHighway, SimdMath::kApprox})
      benchmark::RegisterBenchmark(("math/" + std::string(MathFnName(fn)) + "/" + SimdMathName(mode)).c_str(),
                                   BenchMath, fn, mode)
          ->Unit(benchmark::kMicrosecond);
  return true;
}

[[maybe_unused]] const bool kRegistered = RegisterMathBenchmarks();

}  // namespace
}  // namespace wf
