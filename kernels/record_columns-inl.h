// Per-target helper (Highway -inl.h, per-target include guard): the first 16 floats of 16
// records, one record per lane, as 16 vectors of one float each. On AVX-512 that is 16 loads
// and a 16x16 transpose (64 shuffles) instead of 16 gathers; light sampling reads its light
// records this way, hit resolution its triangle records.
#if defined(WF_KERNELS_RECORD_COLUMNS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_KERNELS_RECORD_COLUMNS_INL_H_
#undef WF_KERNELS_RECORD_COLUMNS_INL_H_
#else
#define WF_KERNELS_RECORD_COLUMNS_INL_H_
#endif

#include <cstdint>

#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_TARGET <= HWY_AVX3
// Lane l's record starts at records + offsets[l]; 16 floats are read from there (the caller's
// table has them).
HWY_INLINE void RecordColumns16(const float* records, hn::Vec512<uint32_t> offsets, hn::Vec512<float>* column) {
  HWY_ALIGN uint32_t offset[16];
  hn::Store(offsets, hn::Full512<uint32_t>(), offset);
  __m512 r[16], t[16], u[16], v[16];
  for (int l = 0; l < 16; ++l) r[l] = _mm512_loadu_ps(records + offset[l]);
  for (int k = 0; k < 16; k += 2) {  // pairs of rows, interleaved per 128-bit block
    t[k] = _mm512_unpacklo_ps(r[k], r[k + 1]);
    t[k + 1] = _mm512_unpackhi_ps(r[k], r[k + 1]);
  }
  for (int k = 0; k < 16; k += 4) {  // four rows: columns 4b + c of rows k .. k + 3 in block b
    const auto pd = [](__m512 x) { return _mm512_castps_pd(x); };
    u[k] = _mm512_castpd_ps(_mm512_unpacklo_pd(pd(t[k]), pd(t[k + 2])));
    u[k + 1] = _mm512_castpd_ps(_mm512_unpackhi_pd(pd(t[k]), pd(t[k + 2])));
    u[k + 2] = _mm512_castpd_ps(_mm512_unpacklo_pd(pd(t[k + 1]), pd(t[k + 3])));
    u[k + 3] = _mm512_castpd_ps(_mm512_unpackhi_pd(pd(t[k + 1]), pd(t[k + 3])));
  }
  for (int h = 0; h < 16; h += 8)  // rows h .. h + 7: columns c and c + 8, then c + 4 and c + 12
    for (int c = 0; c < 4; ++c) {
      v[h + c] = _mm512_shuffle_f32x4(u[h + c], u[h + 4 + c], 0x88);
      v[h + 4 + c] = _mm512_shuffle_f32x4(u[h + c], u[h + 4 + c], 0xdd);
    }
  for (int c = 0; c < 8; ++c) {  // the four blocks of rows together
    column[c] = hn::Vec512<float>{_mm512_shuffle_f32x4(v[c], v[8 + c], 0x88)};
    column[c + 8] = hn::Vec512<float>{_mm512_shuffle_f32x4(v[c], v[8 + c], 0xdd)};
  }
}
#endif

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_KERNELS_RECORD_COLUMNS_INL_H_
