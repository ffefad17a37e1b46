// Per-target body of GridRunFits (Highway's skeleton pattern, as core/film_splat_simd.cpp).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/film_grid_fits_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include <algorithm>

#include "core/film_grid_lanes-inl.h"
#include "core/film_grid_simd.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

bool GridRunFitsImpl(const GridRun& run, const GridGeometry& geo, float radius, size_t* rejected) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const size_t N = hn::Lanes(df);
  const size_t W = size_t(geo.width);
  const auto iota = hn::Iota(di, 0);
  size_t bad = 0;
  // Row by row, so a vector's pixels share a row.
  for (size_t p = run.begin; p < run.end;) {
    const size_t row = p / W, rowEnd = std::min(run.end, (row + 1) * W);
    const auto sy = hn::Set(di, geo.y0 + int32_t(row));
    for (; p < rowEnd; p += std::min(N, rowEnd - p)) {
      const size_t lanes = std::min(N, rowEnd - p);
      const SampleLanes<decltype(df)> s(df, run, p - run.begin, lanes, radius);
      bad += lanes - hn::CountTrue(df, s.valid);
      // Compared with the window's ends (small numbers), never subtracted from the bounds, which
      // saturate for positions far away.
      const auto sx = hn::Add(hn::Set(di, geo.x0 + int32_t(p % W)), iota);
      const auto lo = hn::Set(di, geo.dmin), hi = hn::Set(di, geo.dmax);
      const auto outside = hn::Or(hn::Or(hn::Lt(s.x0, hn::Add(sx, lo)), hn::Gt(s.x1, hn::Add(sx, hi))),
                                  hn::Or(hn::Lt(s.y0, hn::Add(sy, lo)), hn::Gt(s.y1, hn::Add(sy, hi))));
      if (!hn::AllFalse(df, hn::And(s.valid, hn::RebindMask(df, outside)))) return false;
    }
  }
  *rejected += bad;
  return true;
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(GridRunFitsImpl);
bool GridRunFits(const GridRun& run, const GridGeometry& geo, float radius, size_t* rejected) {
  return HWY_DYNAMIC_DISPATCH(GridRunFitsImpl)(run, geo, radius, rejected);
}
}  // namespace wf
#endif  // HWY_ONCE
