// Per-target bodies of ContinueLanes (Highway's skeleton pattern).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/continue_lanes.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "kernels/continue_lanes.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The columns below are listed by hand (six of them change on the way); a ray or path column
// added to kernels/queues.h must be added here too, which this count enforces.
#define WF_COUNT_COLUMN(type, name) +1
static_assert(0 WF_RAY_COLUMNS(WF_COUNT_COLUMN) WF_PATH_COLUMNS(WF_COUNT_COLUMN) == 18,
              "continue-paths moves 18 ray and path columns: update ContinueLanesImpl");
#undef WF_COUNT_COLUMN

size_t ContinueLanesImpl(const float* factor, size_t n, size_t base, size_t j, RayQueue* q) {
  const hn::ScalableTag<float> d;
  const hn::RebindToUnsigned<decltype(d)> du;
  const size_t N = hn::Lanes(d);
  // Columns carried unchanged, as 32-bit words.
  uint32_t* same[] = {reinterpret_cast<uint32_t*>(q->orgX.data()), reinterpret_cast<uint32_t*>(q->orgY.data()),
                      reinterpret_cast<uint32_t*>(q->orgZ.data()), reinterpret_cast<uint32_t*>(q->dirX.data()),
                      reinterpret_cast<uint32_t*>(q->dirY.data()), reinterpret_cast<uint32_t*>(q->dirZ.data()),
                      q->slot.data(), q->pixel.data(), q->sample.data(), reinterpret_cast<uint32_t*>(q->eta.data()),
                      reinterpret_cast<uint32_t*>(q->prevPdf.data()), q->prevFlags.data()};
  float* beta[] = {q->betaR.data(), q->betaG.data(), q->betaB.data()};
  const auto zero = hn::Zero(d), inf = hn::Set(d, HUGE_VALF);
  for (size_t k = 0; k < n; k += N) {
    const size_t i = base + k;
    const auto f = hn::LoadU(d, factor + k);
    const auto keep = hn::And(hn::FirstN(d, n - k), hn::Gt(f, zero));
    const auto keepU = hn::RebindMask(du, keep);
    const size_t count = hn::CountTrue(d, keep);
    // j <= i: a compress-store writes at most a vector at j, never past this column's unread
    // entries (from i + N on).
    for (uint32_t* c : same) hn::CompressStore(hn::LoadU(du, c + i), keepU, du, c + j);
    for (float* c : beta) hn::CompressStore(hn::Mul(hn::LoadU(d, c + i), f), keep, d, c + j);
    const auto depth = hn::Add(hn::LoadU(du, q->depth.data() + i), hn::Set(du, 1u));
    hn::CompressStore(depth, keepU, du, q->depth.data() + j);
    hn::CompressStore(zero, keep, d, q->tnear.data() + j);
    hn::CompressStore(inf, keep, d, q->tfar.data() + j);
    j += count;
  }
  return j;
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(ContinueLanesImpl);
size_t ContinueLanes(const float* factor, size_t n, size_t base, size_t j, RayQueue* q) {
  return HWY_DYNAMIC_DISPATCH(ContinueLanesImpl)(factor, n, base, j, q);
}
}  // namespace wf
#endif  // HWY_ONCE
