// Per-target bodies of CompactHits (Highway's skeleton pattern).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/compact_hits.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include <algorithm>
#include <iterator>

#include "hwy/highway.h"
#include "kernels/compact_hits.h"
#include "kernels/intersect.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#define WF_COUNT_COLUMN(type, name) +1
constexpr size_t kPathColumnCount = 0 WF_PATH_COLUMNS(WF_COUNT_COLUMN);
#undef WF_COUNT_COLUMN

size_t CompactHitsImpl(RayQueue* q, const PathColumns& read) {
  const hn::ScalableTag<uint32_t> d;
  const size_t N = hn::Lanes(d);
  // The columns moved, as 32-bit words (float columns are copied bit for bit): the ray's
  // direction and tfar, the hit, and every path column but the ones the integrator does not
  // read (PathColumns), which stay where they are. The origin, tnear and Embree's normal are
  // dead here (compact_hits.h).
  auto bits = [](auto& column) { return reinterpret_cast<uint32_t*>(column.data()); };
  const uint32_t* const unread[] = {read.eta ? nullptr : bits(q->eta), read.prevPdf ? nullptr : bits(q->prevPdf),
                                    read.prevFlags ? nullptr : bits(q->prevFlags)};
  uint32_t* columns[11 + kPathColumnCount];
  size_t moved = 0;
  for (uint32_t* c : {bits(q->dirX), bits(q->dirY), bits(q->dirZ), bits(q->tfar), bits(q->u), bits(q->v),
                      bits(q->primId), bits(q->geomId)})
    columns[moved++] = c;
  if (read.origin)  // scenes with spheres: resolve-sphere-hits reads it
    for (uint32_t* c : {bits(q->orgX), bits(q->orgY), bits(q->orgZ)}) columns[moved++] = c;
  auto path = [&](uint32_t* c) {
    if (std::find(std::begin(unread), std::end(unread), c) == std::end(unread)) columns[moved++] = c;
  };
#define WF_COLUMN_POINTER(type, name) path(bits(q->name));
  WF_PATH_COLUMNS(WF_COLUMN_POINTER)
#undef WF_COLUMN_POINTER
  const uint32_t* geomId = q->geomId.data();
  const auto invalid = hn::Set(d, RayTracer::kInvalidId);
  size_t j = 0;
  for (size_t i = 0; i < q->size; i += N) {
    const auto keep = hn::And(hn::FirstN(d, q->size - i), hn::Ne(hn::LoadU(d, geomId + i), invalid));
    const size_t count = hn::CountTrue(d, keep);
    if (count == N && i == j) {  // nothing dropped so far: the vector stays where it is
      j += N;
      continue;
    }
    if (count == 0) continue;  // all misses or ended paths: nothing to move
    // j <= i: a compress-store may write a whole vector at j, which never reaches entries of
    // this column not yet loaded (they start at i + N >= j + N).
    for (size_t c = 0; c < moved; ++c) hn::CompressStore(hn::LoadU(d, columns[c] + i), keep, d, columns[c] + j);
    j += count;
  }
  return j;
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(CompactHitsImpl);
void CompactHits(RayQueue* q, const PathColumns& columns) {
  q->size = q->live = HWY_DYNAMIC_DISPATCH(CompactHitsImpl)(q, columns);
}
}  // namespace wf
#endif  // HWY_ONCE
