// Per-target body of ClassifyHits (Highway's skeleton pattern).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/classify_hits.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "kernels/classify_hits.h"
#include "kernels/intersect.h"
#include "kernels/index_column-inl.h"
#include "kernels/path_mode-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// One pass over the queue in entry order, a vector of entries at a time: each present type's
// entries are compress-stored to its list, or stored as a dense block where they are at least
// half the vector (classify_hits.h), on the calling thread (the scheduler runs one stream per
// thread). The type comes from the tables' per-mesh type (index_column-inl.h). A scalar loop
// appending one entry at a time waited on its own list counter through memory.
void ClassifyHitsImpl(const SceneTables& t, const RayQueue& q, const bool* present, const PathMode& mode,
                      BsdfQueues* out) {
  const hn::ScalableTag<uint32_t> du;
  const hn::RebindToSigned<decltype(du)> di;
  const size_t N = hn::Lanes(du);
  size_t n[kBsdfTypeCount] = {};
  int types[kBsdfTypeCount], count = 0;
  for (int k = 0; k < kBsdfTypeCount; ++k)
    if (present[k]) types[count++] = k;
  const auto invalid = hn::Set(du, RayTracer::kInvalidId);
  const IndexColumn<hn::ScalableTag<uint32_t>> meshType(t.meshBsdfType);
  const auto notLive = hn::Set(du, kEntryNotLive);
  // Lane offsets (Iota from a run-time first lane goes through memory in this Highway).
  const auto lane = hn::Iota(du, 0);
  for (size_t i = 0; i < q.size; i += N) {
    const auto g = hn::LoadU(du, q.geomId.data() + i);
    // A hit with bounces left (BouncesLeft) in the queue's range.
    auto keep = hn::And(hn::FirstN(du, q.size - i), hn::Ne(g, invalid));
    if (mode.maxDepth >= 0) keep = hn::And(keep, BouncesLeftLanes(du, mode.maxDepth, hn::LoadU(du, q.depth.data() + i)));
    if (hn::AllFalse(du, keep)) continue;
    const auto type = meshType.At(hn::BitCast(di, hn::IfThenElseZero(keep, g)));
    const auto entry = hn::Add(lane, hn::Set(du, uint32_t(i)));
    for (int c = 0; c < count; ++c) {
      const int k = types[c];
      const auto m = hn::And(keep, hn::Eq(type, hn::Set(du, uint32_t(k))));
      uint32_t* list = out->entries[size_t(k)].data();
      const size_t hits = hn::CountTrue(du, m);
      if (N > 1 && 2 * hits >= N) {
        // A dense block starts a vector of the list: the entries before it are padded to one
        // by repeating the last (as any vector's padding).
        for (; n[k] % N != 0; ++n[k]) list[n[k]] = list[n[k] - 1];
        hn::StoreU(hn::Or(hn::IfThenZeroElse(m, notLive), entry), du, list + n[k]);
        n[k] += N;
      } else {
        n[k] += hn::CompressBlendedStore(entry, m, du, list + n[k]);
      }
    }
  }
  for (size_t k = 0; k < size_t(kBsdfTypeCount); ++k) out->size[k] = n[k];
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(ClassifyHitsImpl);
void ClassifyHits(const SceneTables& t, const RayQueue& q, const std::array<bool, kBsdfTypeCount>& present,
                  const PathMode& mode, BsdfQueues* out) {
  HWY_DYNAMIC_DISPATCH(ClassifyHitsImpl)(t, q, present.data(), mode, out);
}
}  // namespace wf
#endif  // HWY_ONCE
