// Per-target helpers of the film's grid gather (Highway -inl.h, per-target include guard):
// a vector of a run's samples with their validity and footprints, computed with the float
// operations of Film::ValidSample and Film::FootprintOf so both paths see the same samples.
#if defined(WF_CORE_FILM_GRID_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_CORE_FILM_GRID_LANES_INL_H_
#undef WF_CORE_FILM_GRID_LANES_INL_H_
#else
#define WF_CORE_FILM_GRID_LANES_INL_H_
#endif

#include <hwy/highway.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "core/film_grid_simd.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// N lanes of col[i, i + N), reading nothing at or past col[n] (the lanes there are 0).
template <class D>
HWY_INLINE hn::Vec<D> LoadBounded(D d, const float* col, size_t i, size_t n) {
  const size_t N = hn::Lanes(d);
  if (i + N <= n) return hn::LoadU(d, col + i);
  HWY_ALIGN float tmp[HWY_MAX_BYTES / sizeof(float)] = {};
  std::copy(col + i, col + n, tmp);
  return hn::Load(d, tmp);
}

// Film.cpp's CeilToInt and FloorToInt on lanes: truncate, then step where the truncation went
// the wrong way (the int compared as a float, as the scalar comparison does).
template <class DF, class DI>
HWY_INLINE hn::Vec<DI> CeilLanes(DF df, DI di, hn::Vec<DF> v) {
  const auto t = hn::ConvertTo(di, v);
  return hn::Sub(t, hn::VecFromMask(di, hn::RebindMask(di, hn::Lt(hn::ConvertTo(df, t), v))));
}
template <class DF, class DI>
HWY_INLINE hn::Vec<DI> FloorLanes(DF df, DI di, hn::Vec<DF> v) {
  const auto t = hn::ConvertTo(di, v);
  return hn::Add(t, hn::VecFromMask(di, hn::RebindMask(di, hn::Gt(hn::ConvertTo(df, t), v))));
}

// One vector of a run's samples: position, radiance, whether it is a valid sample, and its
// footprint's bounds on each axis (full-image pixels; meaningful where valid).
template <class DF>
struct SampleLanes {
  using DI = hn::RebindToSigned<DF>;
  hn::Vec<DF> px, py, r, g, b;
  hn::Mask<DF> valid;
  hn::Vec<DI> x0, x1, y0, y1;

  SampleLanes(DF df, const GridRun& run, size_t i, size_t lanes, float radius) {
    const DI di;
    const size_t n = run.end - run.begin;
    px = LoadBounded(df, run.x, i, n);
    py = LoadBounded(df, run.y, i, n);
    r = LoadBounded(df, run.r, i, n);
    g = LoadBounded(df, run.g, i, n);
    b = LoadBounded(df, run.b, i, n);
    const auto inf = hn::Set(df, HUGE_VALF), zero = hn::Zero(df), big = hn::Set(df, FLT_MAX);
    auto component = [&](hn::Vec<DF> v) { return hn::And(hn::Ge(v, zero), hn::Le(v, big)); };
    valid = hn::And(hn::And(hn::FirstN(df, lanes), hn::And(hn::Lt(hn::Abs(px), inf), hn::Lt(hn::Abs(py), inf))),
                    hn::And(component(r), hn::And(component(g), component(b))));
    // As Film::FootprintOf: (p - 0.5) - radius and (p - 0.5) + radius. Lanes not valid may hold
    // anything; every use masks them.
    const auto half = hn::Set(df, 0.5f), rad = hn::Set(df, radius);
    const auto qx = hn::IfThenElseZero(valid, hn::Sub(px, half)), qy = hn::IfThenElseZero(valid, hn::Sub(py, half));
    x0 = CeilLanes(df, di, hn::Sub(qx, rad));
    x1 = FloorLanes(df, di, hn::Add(qx, rad));
    y0 = CeilLanes(df, di, hn::Sub(qy, rad));
    y1 = FloorLanes(df, di, hn::Add(qy, rad));
  }
};

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_CORE_FILM_GRID_LANES_INL_H_
