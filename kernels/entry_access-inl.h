// A vector of queue entries reaching the queue's columns (Highway -inl.h, per-target include
// guard). The entries of one BSDF type are increasing but not always consecutive: where
// materials mix (veach's plates among diffuse hits, after a bounce), a vector of 16 diffuse
// entries is consecutive only if the 16 hits in a row are all diffuse. Three ways in and out:
//  - a run of consecutive entries: plain loads and stores;
//  - entries within two vectors of the first (AVX-512): the two vectors loaded and permuted
//    into place (vpermt2ps), and written back with expand + masked stores, never touching the
//    other entries in the window;
//  - otherwise a gather, and scalar stores (AVX-512's scatter is the slow part on Zen 5).
// Padding lanes repeat the last entry with its values, so duplicate positions are harmless.
// A run may also carry lanes that are not live (kEntryNotLive set: the dense blocks of
// classify-hits, where most of a vector's hits have the type): they are loaded and computed
// with the others, and never written.
#if defined(WF_KERNELS_ENTRY_ACCESS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_KERNELS_ENTRY_ACCESS_INL_H_
#undef WF_KERNELS_ENTRY_ACCESS_INL_H_
#else
#define WF_KERNELS_ENTRY_ACCESS_INL_H_
#endif

#include <cstddef>
#include <cstdint>

#include "hwy/highway.h"
#include "kernels/queues.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_TARGET <= HWY_AVX3
constexpr bool kWindowAccess = true;
#else
constexpr bool kWindowAccess = false;
#endif

/// How lanes [j, j + N) of an entry list reach columns with at least `capacity` readable
/// values. Entries increase strictly, then repeat the last one (padding); a run of N
/// consecutive positions may flag some lanes kEntryNotLive.
template <class DI>
struct EntryAccess {
  enum class Mode : uint8_t { kRun, kWindow, kGather };
  Mode mode;
  uint32_t e0;         ///< the first entry
  hn::Vec<DI> index;   ///< the entries (gather) or their positions e - e0 (window)
  uint32_t low, high;  ///< window: bit p set for an entry at e0 + p, resp. e0 + N + p
  uint32_t lowCount;   ///< entries in the low vector
  bool allLive = true;  ///< no lane flagged (only a run can have flagged lanes)
  hn::Mask<DI> live;    ///< the lanes not flagged

  EntryAccess(DI di, const uint32_t* entries, size_t j, size_t capacity) {
    const size_t N = hn::Lanes(di);
    const uint32_t* e = entries + j;
    const hn::RebindToUnsigned<DI> du;
    // Flags sit only in dense blocks, which are runs from a lane that is live or not: the
    // first and last positions decide the mode as for any run.
    const auto flags = hn::And(hn::LoadU(du, e), hn::Set(du, kEntryNotLive));
    live = hn::RebindMask(di, hn::Eq(flags, hn::Zero(du)));
    allLive = hn::AllTrue(di, live);
    e0 = e[0] & ~kEntryNotLive;
    const uint32_t last = e[N - 1] & ~kEntryNotLive;
    if (N == 1 || (last != (e[N - 2] & ~kEntryNotLive) && last - e0 == N - 1)) {
      mode = Mode::kRun;
    } else if (kWindowAccess && N == 16 && last - e0 < 2 * N && size_t(e0) + 2 * N <= capacity) {
      mode = Mode::kWindow;
      index = hn::BitCast(di, hn::Sub(hn::LoadU(du, e), hn::Set(du, e0)));
      low = high = 0;
      for (size_t l = 0; l < N; ++l) {
        const uint32_t p = e[l] - e0;
        if (p < N) low |= 1u << p;
        else high |= 1u << (p - N);
      }
      lowCount = uint32_t(__builtin_popcount(low));
      return;
    } else {
      mode = Mode::kGather;
    }
    index = hn::BitCast(di, hn::LoadU(du, e));
  }
};

#if HWY_TARGET <= HWY_AVX3
// Window permutes on float lanes (other 32-bit lanes go through BitCast).
HWY_INLINE hn::Vec512<float> WindowGet(const float* p, const hn::Vec512<int32_t>& pos) {
  return hn::Vec512<float>{_mm512_permutex2var_ps(_mm512_loadu_ps(p), pos.raw, _mm512_loadu_ps(p + 16))};
}
HWY_INLINE void WindowPut(float* p, uint32_t low, uint32_t high, uint32_t lowCount, hn::Vec512<float> v) {
  _mm512_mask_storeu_ps(p, __mmask16(low), _mm512_maskz_expand_ps(__mmask16(low), v.raw));
  const __m512 rest = _mm512_maskz_compress_ps(__mmask16(~((1u << lowCount) - 1u)), v.raw);
  _mm512_mask_storeu_ps(p + 16, __mmask16(high), _mm512_maskz_expand_ps(__mmask16(high), rest));
}
#endif

/// Column values at the lanes' entries.
template <class D, class DI, class T>
HWY_INLINE hn::Vec<D> Fetch(D d, const EntryAccess<DI>& a, const T* col) {
  using L = hn::TFromD<D>;
  static_assert(sizeof(L) == 4 && sizeof(T) == 4, "32-bit columns");
  const L* c = reinterpret_cast<const L*>(col);
  if (a.mode == EntryAccess<DI>::Mode::kRun) return hn::LoadU(d, c + a.e0);
#if HWY_TARGET <= HWY_AVX3
  if constexpr (hn::MaxLanes(D()) == 16) {
    if (a.mode == EntryAccess<DI>::Mode::kWindow)
      return hn::BitCast(d, WindowGet(reinterpret_cast<const float*>(c) + a.e0, a.index));
  }
#endif
  return hn::GatherIndex(d, c, a.index);
}

/// Writes v to the lanes' entries of a column, leaving every other entry as it was.
template <class D, class DI, class T>
HWY_INLINE void Put(D d, const EntryAccess<DI>& a, hn::Vec<D> v, T* col) {
  using L = hn::TFromD<D>;
  static_assert(sizeof(L) == 4 && sizeof(T) == 4, "32-bit columns");
  L* c = reinterpret_cast<L*>(col);
  if (a.mode == EntryAccess<DI>::Mode::kRun) {
    if (a.allLive) hn::StoreU(v, d, c + a.e0);
    else hn::BlendedStore(v, hn::RebindMask(d, a.live), d, c + a.e0);
    return;
  }
#if HWY_TARGET <= HWY_AVX3
  if constexpr (hn::MaxLanes(D()) == 16) {
    if (a.mode == EntryAccess<DI>::Mode::kWindow) {
      const hn::Repartition<float, D> df;
      WindowPut(reinterpret_cast<float*>(c) + a.e0, a.low, a.high, a.lowCount, hn::BitCast(df, v));
      return;
    }
  }
#endif
  const DI di;
  HWY_ALIGN int32_t e[HWY_MAX_BYTES / sizeof(int32_t)];
  HWY_ALIGN L lanes[HWY_MAX_BYTES / sizeof(L)];
  hn::Store(a.index, di, e);
  hn::Store(v, d, lanes);
  for (size_t l = 0; l < hn::Lanes(d); ++l) c[e[l]] = lanes[l];
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_KERNELS_ENTRY_ACCESS_INL_H_
