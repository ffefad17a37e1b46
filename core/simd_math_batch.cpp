// Per-target bodies of SimdMathBatch (Highway's skeleton pattern, as core/warp_simd.cpp).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/simd_math_batch.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include <algorithm>

#include "core/simd_math-inl.h"
#include "core/simd_math_batch.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;

// One vector of fn through the wrappers (direct: through Highway's functions).
template <MathFn F, bool kDirect, class D, class V = hn::Vec<D>>
HWY_INLINE void Apply(D d, V v, V& a, V& b) {
  if constexpr (F == MathFn::kExp) a = kDirect ? hn::Exp(d, v) : MathExp(d, v);
  else if constexpr (F == MathFn::kExpNonPositive) a = kDirect ? hn::Exp(d, v) : MathExpNonPositive(d, v);
  else if constexpr (F == MathFn::kLog) a = kDirect ? hn::Log(d, v) : MathLog(d, v);
  else if constexpr (F == MathFn::kSin) a = kDirect ? hn::Sin(d, v) : MathSin(d, v);
  else if constexpr (F == MathFn::kCos) a = kDirect ? hn::Cos(d, v) : MathCos(d, v);
  else if constexpr (kDirect) a = hn::Sin(d, v), b = hn::Cos(d, v);
  else MathSinCos(d, v, a, b);
}

// The whole array on tag D; the tail padded with ones (a valid input of every function but
// kExpNonPositive, whose padding lanes are never stored).
template <MathFn F, bool kDirect, class D>
void Run(D d, const float* x, size_t n, float* out, float* out2) {
  using V = hn::Vec<D>;
  const size_t N = hn::Lanes(d);
  V a = hn::Zero(d), b = hn::Zero(d);
  size_t i = 0;
  for (; i + N <= n; i += N) {
    Apply<F, kDirect>(d, hn::LoadU(d, x + i), a, b);
    hn::StoreU(a, d, out + i);
    if constexpr (F == MathFn::kSinCos) hn::StoreU(b, d, out2 + i);
  }
  if (i == n) return;
  HWY_ALIGN float in[HWY_MAX_BYTES / sizeof(float)], resA[HWY_MAX_BYTES / sizeof(float)],
      resB[HWY_MAX_BYTES / sizeof(float)];
  std::fill(in, in + N, 1.0f);
  std::copy(x + i, x + n, in);
  Apply<F, kDirect>(d, hn::Load(d, in), a, b);
  hn::Store(a, d, resA);
  hn::Store(b, d, resB);
  std::copy(resA, resA + (n - i), out + i);
  if constexpr (F == MathFn::kSinCos) std::copy(resB, resB + (n - i), out2 + i);
}

template <MathFn F>
void RunLanes(MathLanes lanes, const float* x, size_t n, float* out, float* out2) {
  switch (lanes) {
    case MathLanes::kFull:
      return Run<F, false>(hn::ScalableTag<float>(), x, n, out, out2);
    case MathLanes::kOneLane:
      return Run<F, false>(hn::CappedTag<float, 1>(), x, n, out, out2);
    case MathLanes::kHighwayDirect:
      return Run<F, true>(hn::ScalableTag<float>(), x, n, out, out2);
  }
}

}  // namespace

void SimdMathBatchImpl(MathFn fn, MathLanes lanes, const float* x, size_t n, float* out, float* out2) {
  switch (fn) {
    case MathFn::kExp:
      return RunLanes<MathFn::kExp>(lanes, x, n, out, out2);
    case MathFn::kLog:
      return RunLanes<MathFn::kLog>(lanes, x, n, out, out2);
    case MathFn::kSin:
      return RunLanes<MathFn::kSin>(lanes, x, n, out, out2);
    case MathFn::kCos:
      return RunLanes<MathFn::kCos>(lanes, x, n, out, out2);
    case MathFn::kSinCos:
      return RunLanes<MathFn::kSinCos>(lanes, x, n, out, out2);
    case MathFn::kExpNonPositive:
      return RunLanes<MathFn::kExpNonPositive>(lanes, x, n, out, out2);
  }
}

int64_t SimdMathBatchTargetImpl() { return HWY_TARGET; }

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(SimdMathBatchImpl);
HWY_EXPORT(SimdMathBatchTargetImpl);

const char* MathFnName(MathFn fn) {
  switch (fn) {
    case MathFn::kExp:
      return "exp";
    case MathFn::kLog:
      return "log";
    case MathFn::kSin:
      return "sin";
    case MathFn::kCos:
      return "cos";
    case MathFn::kSinCos:
      return "sincos";
    case MathFn::kExpNonPositive:
      return "exp-";
  }
  return "?";
}

void SimdMathBatch(MathFn fn, MathLanes lanes, const float* x, size_t n, float* out, float* out2) {
  HWY_DYNAMIC_DISPATCH(SimdMathBatchImpl)(fn, lanes, x, n, out, out2);
}

int64_t SimdMathBatchTarget() { return HWY_DYNAMIC_DISPATCH(SimdMathBatchTargetImpl)(); }

}  // namespace wf
#endif  // HWY_ONCE
