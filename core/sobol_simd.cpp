// Per-target bodies of SobolBatch (Highway's skeleton pattern, as core/rng_simd.cpp): the
// formulas of core/sobol.h on every lane, a vector of keys at a time.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/sobol_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include <type_traits>

#include "core/sobol_simd.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;

// The outputs of one pair (either may be null) in a group's layout.
struct PairOutputs {
  float* x;
  float* y;
};

// Scalar Sobol4 for tails and for targets without byte shuffles; only the asked-for outputs.
void ScalarRange(uint64_t seed, PairLayout layout, const uint32_t* pixel, const uint32_t* sample,
                 const uint32_t* group, size_t b, size_t e, float* const out[4]) {
  for (size_t j = b; j < e; ++j) {
    const auto u = Sobol4(seed, layout, pixel[j], sample[j], group[j]);
    for (int k = 0; k < 4; ++k)
      if (out[k]) out[k][j] = u[size_t(k)];
  }
}

#if HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128
// ReverseBits32 per lane: bytes reversed by one byte shuffle, then each byte's nibbles swapped
// and reversed by two 16-entry table lookups.
template <class D>
class LaneBitReverser {
 public:
  explicit LaneBitReverser(D d)
      : swap_(hn::LoadDup128(d8_, kByteSwap)),
        revHi_(hn::LoadDup128(d8_, kNibbleHigh)),
        revLo_(hn::LoadDup128(d8_, kNibbleLow)),
        nibbles_(hn::Set(d, 0x0F0F0F0Fu)) {}

  HWY_INLINE hn::Vec<D> operator()(hn::Vec<D> v) const {
    const D d;
    const auto b = hn::BitCast(d, hn::TableLookupBytes(hn::BitCast(d8_, v), swap_));
    const auto lo = hn::BitCast(d8_, hn::And(b, nibbles_));
    const auto hi = hn::BitCast(d8_, hn::And(hn::ShiftRight<4>(b), nibbles_));
    return hn::BitCast(d, hn::Or(hn::TableLookupBytes(revHi_, lo), hn::TableLookupBytes(revLo_, hi)));
  }

 private:
  static constexpr uint8_t kByteSwap[16] = {3, 2, 1, 0, 7, 6, 5, 4, 11, 10, 9, 8, 15, 14, 13, 12};
  // Nibble n reversed, in the high and in the low half of a byte.
  static constexpr uint8_t kNibbleHigh[16] = {0x00, 0x80, 0x40, 0xC0, 0x20, 0xA0, 0x60, 0xE0,
                                              0x10, 0x90, 0x50, 0xD0, 0x30, 0xB0, 0x70, 0xF0};
  static constexpr uint8_t kNibbleLow[16] = {0x0, 0x8, 0x4, 0xC, 0x2, 0xA, 0x6, 0xE,
                                             0x1, 0x9, 0x5, 0xD, 0x3, 0xB, 0x7, 0xF};
  hn::Repartition<uint8_t, D> d8_;
  hn::Vec<decltype(d8_)> swap_, revHi_, revLo_;
  hn::Vec<D> nibbles_;
};

template <class D, class V = hn::Vec<D>>
HWY_INLINE V MixLanes(D d, V x) {
  x = hn::Xor(x, hn::ShiftRight<16>(x));
  x = hn::Mul(x, hn::Set(d, 0x21f0aaadu));
  x = hn::Xor(x, hn::ShiftRight<15>(x));
  x = hn::Mul(x, hn::Set(d, 0x735a2d97u));
  return hn::Xor(x, hn::ShiftRight<15>(x));
}

template <class D, class V = hn::Vec<D>>
HWY_INLINE V LaineKarrasLanes(D d, V x, V seed) {
  x = hn::Xor(x, hn::Mul(x, hn::Set(d, 0x3d20adeau)));
  x = hn::Add(x, seed);
  x = hn::Mul(x, hn::Or(hn::ShiftRight<16>(seed), hn::Set(d, 1u)));
  x = hn::Xor(x, hn::Mul(x, hn::Set(d, 0x05526c56u)));
  return hn::Xor(x, hn::Mul(x, hn::Set(d, 0x53a22864u)));
}

template <class D, class V = hn::Vec<D>>
HWY_INLINE V SobolSecondReversedLanes(D d, V i) {
  i = hn::Xor(i, hn::And(hn::ShiftRight<1>(i), hn::Set(d, 0x55555555u)));
  i = hn::Xor(i, hn::And(hn::ShiftRight<2>(i), hn::Set(d, 0x33333333u)));
  i = hn::Xor(i, hn::And(hn::ShiftRight<4>(i), hn::Set(d, 0x0F0F0F0Fu)));
  i = hn::Xor(i, hn::And(hn::ShiftRight<8>(i), hn::Set(d, 0x00FF00FFu)));
  return hn::Xor(i, hn::And(hn::ShiftRight<16>(i), hn::Set(d, 0x0000FFFFu)));
}

// Top 24 bits to a float in [0, 1), as BitsToUnitFloat.
template <class D, class V = hn::Vec<D>>
HWY_INLINE void StoreUnit(D, V bits, float* out) {
  const hn::RebindToFloat<D> df;
  const hn::RebindToSigned<D> di;
  hn::StoreU(hn::Mul(hn::ConvertTo(df, hn::BitCast(di, hn::ShiftRight<8>(bits))), hn::Set(df, 0x1p-24f)), df, out);
}
#endif

}  // namespace

void SobolBatchImpl(uint64_t seed, PairLayout layout, const uint32_t* pixel, const uint32_t* sample,
                    const uint32_t* group, size_t n, float* out0, float* out1, float* out2, float* out3) {
  float* const out[4] = {out0, out1, out2, out3};
  size_t j = 0;
#if HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128
  const hn::ScalableTag<uint32_t> d;
  const size_t lanes = hn::Lanes(d);
  const LaneBitReverser<decltype(d)> reverse(d);
  const auto key = hn::Set(d, SobolKey(seed));
  PairOutputs pairs[2];
  for (int p = 0; p < 2; ++p)
    pairs[p] = {out[PairSlot(layout, p, 0)], out[PairSlot(layout, p, 1)]};
  // kV vectors of keys at a time: each hash is a chain of dependent multiplies, so independent
  // vectors side by side keep the multipliers busy (as Philox in core/rng_simd.cpp).
  auto blocks = [&](auto vectors) {
    constexpr int kV = decltype(vectors)::value;
    for (; j + kV * lanes <= n; j += kV * lanes) {
      // SobolSeeds and SobolPairBits of core/sobol.h, per lane.
      hn::Vec<decltype(d)> pix[kV], g2[kV], reversed[kV];
      for (int v = 0; v < kV; ++v) {
        const size_t o = j + v * lanes;
        pix[v] = MixLanes(d, hn::Xor(hn::LoadU(d, pixel + o), key));
        const auto g = hn::LoadU(d, group + o);
        g2[v] = hn::Add(g, g);
        reversed[v] = reverse(hn::LoadU(d, sample + o));
      }
      for (int p = 0; p < 2; ++p) {
        const PairOutputs& po = pairs[p];
        if (!po.x && !po.y) continue;
        for (int v = 0; v < kV; ++v) {
          const size_t o = j + v * lanes;
          const auto mult = hn::Add(g2[v], hn::Set(d, uint32_t(p + 1)));
          const auto h = MixLanes(d, hn::Add(pix[v], hn::Mul(mult, hn::Set(d, 0x9E3779B9u))));
          const auto index = reverse(LaineKarrasLanes(d, reversed[v], h));
          if (po.x) {
            const auto sx = MixLanes(d, hn::Xor(h, hn::Set(d, 0x2545F491u)));
            StoreUnit(d, reverse(LaineKarrasLanes(d, index, sx)), po.x + o);
          }
          if (po.y) {
            const auto sy = MixLanes(d, hn::Xor(h, hn::Set(d, 0x68E31DA4u)));
            StoreUnit(d, reverse(LaineKarrasLanes(d, SobolSecondReversedLanes(d, index), sy)), po.y + o);
          }
        }
      }
    }
  };
  blocks(std::integral_constant<int, 4>());
  blocks(std::integral_constant<int, 1>());
#endif
  ScalarRange(seed, layout, pixel, sample, group, j, n, out);
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {

HWY_EXPORT(SobolBatchImpl);

void SobolBatch(uint64_t seed, PairLayout layout, const uint32_t* pixel, const uint32_t* sample,
                const uint32_t* group, size_t n, float* out0, float* out1, float* out2, float* out3) {
  HWY_DYNAMIC_DISPATCH(SobolBatchImpl)(seed, layout, pixel, sample, group, n, out0, out1, out2, out3);
}

}  // namespace wf
#endif  // HWY_ONCE
