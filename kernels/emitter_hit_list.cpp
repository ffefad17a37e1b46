// Per-target body of ListEmitterHits (Highway's skeleton pattern).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/emitter_hit_list.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "kernels/emitter_hit_list.h"
#include "kernels/intersect.h"
#include "kernels/index_column-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

size_t ListEmitterHitsImpl(const SceneTables& t, const RayQueue& q, size_t begin, size_t end, uint32_t* out) {
  const hn::ScalableTag<uint32_t> du;
  const hn::RebindToSigned<decltype(du)> di;
  const size_t N = hn::Lanes(du);
  const auto invalid = hn::Set(du, RayTracer::kInvalidId), none = hn::Set(du, SceneTables::kNoEmitter);
  const IndexColumn<hn::ScalableTag<uint32_t>> meshEmitter(t.meshEmitter);
  size_t count = 0;
  for (size_t i = begin; i < end; i += N) {
    const auto g = hn::LoadU(du, q.geomId.data() + i);
    const auto hit = hn::And(hn::FirstN(du, end - i), hn::Ne(g, invalid));
    const auto em = meshEmitter.At(hn::BitCast(di, hn::IfThenElseZero(hit, g)));
    count += hn::CompressBlendedStore(hn::Iota(du, uint32_t(i)), hn::And(hit, hn::Ne(em, none)), du, out + count);
  }
  return count;
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(ListEmitterHitsImpl);
size_t ListEmitterHits(const SceneTables& t, const RayQueue& q, size_t begin, size_t end, uint32_t* out) {
  return HWY_DYNAMIC_DISPATCH(ListEmitterHitsImpl)(t, q, begin, end, out);
}
}  // namespace wf
#endif  // HWY_ONCE
