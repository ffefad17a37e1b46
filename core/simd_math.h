#pragma once
// Which exp/log/sin/cos the SIMD kernels use: a process-wide mode, like the MXCSR rounding
// mode. The maths helpers (core/simd_math-inl.h) are called deep inside -inl.h code (warps,
// BSDF terms, camera rays, filter weights) that takes no settings argument, and the same code
// also runs on one lane for the statistical tests; threading a flag through every signature would
// touch every kernel for one accuracy experiment. A render sets the mode before it starts and
// leaves it alone while it runs, so every lane of every thread sees the same mode.

#include <atomic>
#include <cstdint>
#include <string_view>

namespace wf {

/// The implementation behind MathExp, MathLog, MathSin and MathCos.
enum class SimdMath : uint8_t {
  kExact,    ///< libm (std::exp, ... in float) lane by lane: slowest, the accuracy reference
  kHighway,  ///< Highway's contrib/math (1-4 ulp): the default; images are as before the knob
  kApprox,   ///< shorter polynomials (core/simd_math-inl.h states their measured errors)
};

/// "exact", "highway" or "approx".
const char* SimdMathName(SimdMath mode);
/// The names SimdMathName gives, for usage messages: "exact, highway, approx".
const char* SimdMathChoices();
/// Parses a name of SimdMathName; false (and *mode untouched) for anything else.
bool ParseSimdMath(std::string_view name, SimdMath* mode);

namespace detail {
/// The mode itself (defined in simd_math.cpp): relaxed, since it only changes between renders.
extern std::atomic<SimdMath> gSimdMath;
}  // namespace detail

/// Sets the process-wide mode (call before a render starts, not during one).
void SetSimdMath(SimdMath mode);
/// The process-wide mode; kHighway unless SetSimdMath said otherwise. Inline: it is read once
/// per maths call, in the kernels' inner loops.
inline SimdMath GetSimdMath() { return detail::gSimdMath.load(std::memory_order_relaxed); }

/// Sets a mode for a scope and restores the previous one (tests, benchmarks).
class ScopedSimdMath {
 public:
  explicit ScopedSimdMath(SimdMath mode) : previous_(GetSimdMath()) { SetSimdMath(mode); }
  ~ScopedSimdMath() { SetSimdMath(previous_); }
  ScopedSimdMath(const ScopedSimdMath&) = delete;
  ScopedSimdMath& operator=(const ScopedSimdMath&) = delete;

 private:
  SimdMath previous_;
};

}  // namespace wf
