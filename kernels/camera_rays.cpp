// Stage: camera rays. Random numbers per (pixel, sample) first, then the ray maths on full SIMD
// vectors of the best target this CPU has (Highway dynamic dispatch).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/camera_rays.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "kernels/camera_rays-inl.h"
#include "kernels/camera_rays.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {

// Rays for entries [begin, end) of q, whose film positions are in slots and lens samples in
// lensU/lensV (indexed like q). `end` may run into the padding: capacity is a lane multiple.
void CameraRaysChunk(const CameraModel& cam, const SampleSlots& slots, const float* lensU,
                     const float* lensV, size_t begin, size_t end, RayQueue& q) {
  const hn::ScalableTag<float> d;
  const size_t N = hn::Lanes(d);
  for (size_t i = begin; i < end; i += N) {
    hn::Vec<decltype(d)> ox, oy, oz, dx, dy, dz, tn, tf;
    CameraRayLanes(d, cam, hn::LoadU(d, slots.filmX.data() + i), hn::LoadU(d, slots.filmY.data() + i),
                   hn::LoadU(d, lensU + i), hn::LoadU(d, lensV + i), ox, oy, oz, dx, dy, dz, tn, tf);
    hn::StoreU(ox, d, q.orgX.data() + i);
    hn::StoreU(oy, d, q.orgY.data() + i);
    hn::StoreU(oz, d, q.orgZ.data() + i);
    hn::StoreU(dx, d, q.dirX.data() + i);
    hn::StoreU(dy, d, q.dirY.data() + i);
    hn::StoreU(dz, d, q.dirZ.data() + i);
    hn::StoreU(tn, d, q.tnear.data() + i);
    hn::StoreU(tf, d, q.tfar.data() + i);
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <algorithm>

#include "core/parallel.h"
#include "core/rng_simd.h"
#include "kernels/sample_dims.h"

namespace wf {
HWY_EXPORT(CameraRaysChunk);

void GenerateCameraRays(const CameraModel& cam, const WorkRange& work, uint64_t seed,
                        uint64_t first, size_t count, RayQueue* q, SampleSlots* slots) {
  // The lens samples live only until the rays exist: borrow the hit columns u/v, which
  // intersection overwrites anyway.
  float* lensU = q->u.data();
  float* lensV = q->v.data();
  ParallelChunks(count, kChunkSize, [&](size_t b, size_t e) {
    // The chunk's pixels and sample indices, stepping through the canonical order (one
    // division per chunk, not per sample).
    int px, py;
    uint32_t s;
    work.Item(first + b, px, py, s);
    // The coordinates kept for the film positions below (no division per sample).
    float fx[kChunkSize], fy[kChunkSize];
    uint32_t* __restrict pixel = slots->pixel.data() + b;
    uint32_t* __restrict sample = slots->sample.data() + b;
    const int x0 = work.x0, x1 = work.x1, y0 = work.y0, y1 = work.y1;
    for (size_t j = 0; j < e - b; ++j) {
      fx[j] = float(px);
      fy[j] = float(py);
      pixel[j] = work.PixelKey(px, py);
      sample[j] = s;
      if (++px == x1) {
        px = x0;
        if (++py == y1) {
          py = y0;
          ++s;
        }
      }
    }
    // Their random numbers in one SIMD call; film positions need the pixel coordinates back.
    uint32_t group[kChunkSize];
    float u0[kChunkSize], u1[kChunkSize];
    for (size_t j = 0; j < e - b; ++j) group[j] = kCameraGroup;
    Uniform4Batch(seed, slots->pixel.data() + b, slots->sample.data() + b, group, e - b, u0, u1, lensU + b, lensV + b);
    {
      // Column pointers in locals: stores through them cannot change them, so the loops
      // vectorise (through the queue objects every store reloads every pointer).
      float* __restrict filmX = slots->filmX.data() + b;
      float* __restrict filmY = slots->filmY.data() + b;
      for (size_t j = 0; j < e - b; ++j) {
        filmX[j] = fx[j] + u0[j];
        filmY[j] = fy[j] + u1[j];
      }
      for (Column<float>* c : {&slots->radianceR, &slots->radianceG, &slots->radianceB, &q->prevPdf})
        std::fill(c->data() + b, c->data() + e, 0.0f);
      for (Column<float>* c : {&q->betaR, &q->betaG, &q->betaB, &q->eta}) std::fill(c->data() + b, c->data() + e, 1.0f);
      std::fill(q->depth.data() + b, q->depth.data() + e, 0u);
      std::fill(q->prevFlags.data() + b, q->prevFlags.data() + e, 0u);
      uint32_t* __restrict slot = q->slot.data();
      for (size_t i = b; i < e; ++i) slot[i] = uint32_t(i);
    }
    // Whole vectors: the last chunk's tail reads padding lanes, which is harmless.
    const size_t eVec = (e == count) ? RoundUpToLanes(e) : e;
    for (size_t i = e; i < eVec; ++i) {
      slots->filmX[i] = slots->filmY[i] = 0.5f;
      lensU[i] = lensV[i] = 0.0f;
    }
    HWY_DYNAMIC_DISPATCH(CameraRaysChunk)(cam, *slots, lensU, lensV, b, eVec, *q);
  });
  q->size = count;
  slots->size = count;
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
