// Per-target bodies of Uniform4Batch (Highway's skeleton pattern, as core/warp_simd.cpp).

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/rng_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include <type_traits>

#include "core/rng_simd.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;

// Scalar Philox for tails and for one-lane targets, where 32x32 -> 64-bit lane products need
// the wide vector type that a single lane does not have.
void ScalarRange(uint64_t seed, const uint32_t* pixel, const uint32_t* sample, const uint32_t* group, size_t b,
                 size_t e, float* const out[4], RngStream stream) {
  for (size_t j = b; j < e; ++j) {
    const auto u = Uniform4(seed, pixel[j], sample[j], group[j], stream);
    for (int k = 0; k < 4; ++k)
      if (out[k]) out[k][j] = u[size_t(k)];
  }
}

#if HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128
// hi and lo 32 bits of a * m per u32 lane: even lanes through MulEven, odd lanes shifted down.
template <class D, class V = hn::Vec<D>>
HWY_INLINE void MulHiLo(D d, V a, V m, V& hi, V& lo) {
  const hn::RepartitionToWide<D> dw;
  const auto pe = hn::MulEven(a, m);
  const auto po = hn::MulEven(hn::BitCast(d, hn::ShiftRight<32>(hn::BitCast(dw, a))),
                              hn::BitCast(d, hn::ShiftRight<32>(hn::BitCast(dw, m))));
  hi = hn::OddEven(hn::BitCast(d, po), hn::BitCast(d, hn::ShiftRight<32>(pe)));
  lo = hn::Mul(a, m);
}

// Top 24 bits to a float in [0, 1), as BitsToUnitFloat.
template <class D, class V = hn::Vec<D>>
HWY_INLINE hn::Vec<hn::RebindToFloat<D>> ToUnit(D, V bits) {
  const hn::RebindToFloat<D> df;
  const hn::RebindToSigned<D> di;
  return hn::Mul(hn::ConvertTo(df, hn::BitCast(di, hn::ShiftRight<8>(bits))), hn::Set(df, 0x1p-24f));
}
#endif

}  // namespace

void Uniform4BatchImpl(uint64_t seed, const uint32_t* pixel, const uint32_t* sample, const uint32_t* group, size_t n,
                       float* out0, float* out1, float* out2, float* out3, RngStream stream) {
  float* const out[4] = {out0, out1, out2, out3};
  size_t j = 0;
#if HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128
  const hn::ScalableTag<uint32_t> d;
  const hn::RebindToFloat<decltype(d)> df;
  using V = hn::Vec<decltype(d)>;
  const size_t lanes = hn::Lanes(d);
  const V m0 = hn::Set(d, 0xD2511F53u), m1 = hn::Set(d, 0xCD9E8D57u);
  const V streamV = hn::Set(d, uint32_t(stream));
  // kV vectors of keys at a time: each round depends on the last, so independent vectors side
  // by side keep the multipliers busy.
  auto blocks = [&](auto vectors) {
    constexpr int kV = decltype(vectors)::value;
    for (; j + kV * lanes <= n; j += kV * lanes) {
      V c0[kV], c1[kV], c2[kV], c3[kV];
      for (int v = 0; v < kV; ++v) {
        c0[v] = hn::LoadU(d, pixel + j + v * lanes);
        c1[v] = hn::LoadU(d, sample + j + v * lanes);
        c2[v] = hn::LoadU(d, group + j + v * lanes);
        c3[v] = streamV;
      }
      uint32_t k0 = uint32_t(seed), k1 = uint32_t(seed >> 32);
      // The rounds of core/rng.h's Philox4x32, on every lane.
      for (int round = 0; round < 10; ++round) {
        for (int v = 0; v < kV; ++v) {
          V hi0, lo0, hi1, lo1;
          MulHiLo(d, c0[v], m0, hi0, lo0);
          MulHiLo(d, c2[v], m1, hi1, lo1);
          const V n0 = hn::Xor(hn::Xor(hi1, c1[v]), hn::Set(d, k0));
          const V n2 = hn::Xor(hn::Xor(hi0, c3[v]), hn::Set(d, k1));
          c0[v] = n0;
          c1[v] = lo1;
          c2[v] = n2;
          c3[v] = lo0;
        }
        k0 += 0x9E3779B9u;
        k1 += 0xBB67AE85u;
      }
      for (int v = 0; v < kV; ++v) {
        const size_t o = j + v * lanes;
        if (out0) hn::StoreU(ToUnit(d, c0[v]), df, out0 + o);
        if (out1) hn::StoreU(ToUnit(d, c1[v]), df, out1 + o);
        if (out2) hn::StoreU(ToUnit(d, c2[v]), df, out2 + o);
        if (out3) hn::StoreU(ToUnit(d, c3[v]), df, out3 + o);
      }
    }
  };
  blocks(std::integral_constant<int, 4>());  // four key vectors hide a round's latency; eight would spill
  blocks(std::integral_constant<int, 2>());
  blocks(std::integral_constant<int, 1>());
#endif
  ScalarRange(seed, pixel, sample, group, j, n, out, stream);
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {

HWY_EXPORT(Uniform4BatchImpl);

void Uniform4Batch(uint64_t seed, const uint32_t* pixel, const uint32_t* sample, const uint32_t* group, size_t n,
                   float* out0, float* out1, float* out2, float* out3, RngStream stream) {
  HWY_DYNAMIC_DISPATCH(Uniform4BatchImpl)(seed, pixel, sample, group, n, out0, out1, out2, out3, stream);
}

}  // namespace wf
#endif  // HWY_ONCE
