// Stage: camera rays. Random numbers per (pixel, sample) first, then the ray maths on full SIMD
// vectors of the best target this CPU has (Highway dynamic dispatch).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/camera_rays.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include <algorithm>

#include "core/parallel.h"
#include "core/sampler.h"
#include "hwy/highway.h"
#include "kernels/camera_rays-inl.h"
#include "kernels/camera_rays.h"
#include "kernels/sample_dims.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {

// Samples [b, e) of the stream (its first sample is `first` of the canonical order; `count`
// samples in all): their pixels, sample indices and random numbers, then per vector the film
// position, the ray and the initial path state. All on this target's lanes: the scalar
// version's row-stepping and fills were as costly as the ray maths.
void CameraChunk(const CameraModel& cam, const WorkRange& work, const Sampler& sampler, uint64_t first, size_t b,
                 size_t e, size_t count, size_t slotBase, RayQueue& q, SampleSlots& slots) {
  const hn::ScalableTag<float> d;
  const hn::RebindToUnsigned<decltype(d)> du;
  const hn::RebindToSigned<decltype(d)> di;
  const size_t N = hn::Lanes(d);
  const size_t n = e - b;
  // Pixels and sample indices, a row's run of the canonical order at a time (one division per
  // chunk, in Item), into scratch arrays with a vector of room past the chunk: a run's last
  // vector may spill over, and only whole vectors of the chunk's own entries reach the columns.
  // The pixel coordinates stay for the film positions.
  constexpr size_t kRoom = kChunkSize + hn::MaxLanes(d);
  HWY_ALIGN float fx[kRoom], fy[kRoom];
  HWY_ALIGN uint32_t pixel[kRoom], sample[kRoom], group[kRoom];
  int px, py;
  uint32_t s;
  work.Item(first + b, px, py, s);
  // Lane offsets 0, 1, ...: Iota with a first lane known only at run time stores its lanes one
  // by one and loads them back (this Highway), a stalled store forwarding per vector.
  const auto lane = hn::Iota(di, 0);
  for (size_t j = 0; j < n;) {
    const size_t run = std::min(n - j, size_t(work.x1 - px));
    const auto row = hn::Set(du, uint32_t(py) * uint32_t(work.width));
    for (size_t k = 0; k < run; k += N) {
      const auto x = hn::Add(lane, hn::Set(di, int32_t(px) + int32_t(k)));
      hn::StoreU(hn::Add(row, hn::BitCast(du, x)), du, pixel + j + k);
      hn::StoreU(hn::Set(du, s), du, sample + j + k);
      hn::StoreU(hn::ConvertTo(d, x), d, fx + j + k);
      hn::StoreU(hn::Set(d, float(py)), d, fy + j + k);
    }
    j += run;
    px += int(run);
    if (px == work.x1) {
      px = work.x0;
      if (++py == work.y1) {
        py = work.y0;
        ++s;
      }
    }
  }
  for (size_t j = 0; j < n; j += N) hn::Store(hn::Set(du, kCameraGroup), du, group + j);
  // The lens samples live only until the rays exist: they borrow the hit columns u/v, which
  // intersection overwrites anyway. A pinhole reads none: they are not converted or stored.
  const bool lens = cam.apertureRadius > 0;
  float* const lensU = q.u.data();
  float* const lensV = q.v.data();
  HWY_ALIGN float u0[kRoom], u1[kRoom];
  // GCC cannot see that the loops above fill [0, n) (every run is at least one pixel long).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
  SampleBatch(sampler, kCameraLayout, pixel, sample, group, n, u0, u1, lens ? lensU + b : nullptr,
              lens ? lensV + b : nullptr);
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
  for (size_t j = n; j < RoundUpToLanes(n); ++j) {  // the last chunk's padding lanes: defined values
    pixel[j] = sample[j] = 0;
    fx[j] = fy[j] = u0[j] = u1[j] = 0.0f;
  }
  // Whole vectors: the last chunk's tail lanes (padding past `count`) get a harmless film
  // position and lens sample.
  const size_t eVec = e == count ? b + RoundUpToLanes(n) : e;
  const auto zero = hn::Zero(d), one = hn::Set(d, 1.0f), half = hn::Set(d, 0.5f);
  for (size_t i = b; i < eVec; i += N) {
    const size_t j = i - b;
    const auto valid = hn::FirstN(d, e - i);
    const auto filmX = hn::IfThenElse(valid, hn::Add(hn::Load(d, fx + j), hn::Load(d, u0 + j)), half);
    const auto filmY = hn::IfThenElse(valid, hn::Add(hn::Load(d, fy + j), hn::Load(d, u1 + j)), half);
    const auto lu = lens ? hn::IfThenElseZero(valid, hn::LoadU(d, lensU + i)) : zero;
    const auto lv = lens ? hn::IfThenElseZero(valid, hn::LoadU(d, lensV + i)) : zero;
    const size_t k = slotBase + i;  // the sample's slot
    // The slots past the stream's last sample are the next stream's: a partial vector stores
    // only its own lanes (a lane copy, not a blend, which would rewrite the others' lanes).
    auto toSlots = [&](auto tag, auto v, auto* column) {
      if (i + N <= e) return hn::StoreU(v, tag, column + k);
      HWY_ALIGN hn::TFromD<decltype(tag)> lanes[hn::MaxLanes(tag)];
      hn::Store(v, tag, lanes);
      std::copy(lanes, lanes + (e - i), column + k);
    };
    toSlots(d, filmX, slots.filmX.data());
    toSlots(d, filmY, slots.filmY.data());
    hn::Vec<decltype(d)> ox, oy, oz, dx, dy, dz, tn, tf;
    CameraRayLanes(d, cam, filmX, filmY, lu, lv, ox, oy, oz, dx, dy, dz, tn, tf);
    hn::StoreU(ox, d, q.orgX.data() + i);
    hn::StoreU(oy, d, q.orgY.data() + i);
    hn::StoreU(oz, d, q.orgZ.data() + i);
    hn::StoreU(dx, d, q.dirX.data() + i);
    hn::StoreU(dy, d, q.dirY.data() + i);
    hn::StoreU(dz, d, q.dirZ.data() + i);
    hn::StoreU(tn, d, q.tnear.data() + i);
    hn::StoreU(tf, d, q.tfar.data() + i);
    // The path state: depth 0, throughput 1, eta 1, previous pdf 0, no radiance yet.
    for (float* c : {slots.radianceR.data(), slots.radianceG.data(), slots.radianceB.data()}) toSlots(d, zero, c);
    hn::StoreU(zero, d, q.prevPdf.data() + i);
    for (float* c : {q.betaR.data(), q.betaG.data(), q.betaB.data(), q.eta.data()}) hn::StoreU(one, d, c + i);
    hn::StoreU(hn::Zero(du), du, q.depth.data() + i);
    hn::StoreU(hn::Zero(du), du, q.prevFlags.data() + i);
    hn::StoreU(hn::Add(hn::BitCast(du, lane), hn::Set(du, uint32_t(k))), du, q.slot.data() + i);
    hn::StoreU(hn::Load(du, pixel + j), du, q.pixel.data() + i);
    hn::StoreU(hn::Load(du, sample + j), du, q.sample.data() + i);
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(CameraChunk);

void GenerateCameraRays(const CameraModel& cam, const WorkRange& work, const Sampler& sampler, uint64_t first,
                        size_t count, RayQueue* q, SampleSlots* slots, size_t slotBase) {
  ParallelChunks(count, kChunkSize, [&](size_t b, size_t e) {
    HWY_DYNAMIC_DISPATCH(CameraChunk)(cam, work, sampler, first, b, e, count, slotBase, *q, *slots);
  });
  q->size = count;
  q->live = count;
}

}  // namespace wf
#endif  // HWY_ONCE

// The one-lane version for tests and scalar code, on the static target (the namespace
// HWY_NAMESPACE names in the HWY_ONCE pass).
#if HWY_ONCE
#include "core/one_lane.h"

namespace wf {
CameraRay GenerateCameraRay(const CameraModel& cam, Vec2 film, Vec2 lens) {
  using namespace one_lane;
  V1 ox, oy, oz, dx, dy, dz, tn, tf;
  wf::HWY_NAMESPACE::CameraRayLanes(D1(), cam, Lane(film.x), Lane(film.y), Lane(lens.x), Lane(lens.y), ox,
                                    oy, oz, dx, dy, dz, tn, tf);
  CameraRay r;
  r.origin = {Get(ox), Get(oy), Get(oz)};
  r.direction = {Get(dx), Get(dy), Get(dz)};
  r.tnear = Get(tn);
  r.tfar = Get(tf);
  return r;
}
}  // namespace wf
#endif  // HWY_ONCE
