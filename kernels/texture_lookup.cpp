// Per-target body of the texture-lookup stage (Highway's skeleton pattern); see texture_lookup.h.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/texture_lookup.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "core/parallel.h"
#include "core/texture-inl.h"
#include "hwy/highway.h"
#include "kernels/intersect.h"
#include "kernels/texture_lookup.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void LookupTextureLanesImpl(const TextureTable& textures, size_t b, size_t e, RayQueue* q) {
  const hn::ScalableTag<float> d;
  const hn::RebindToSigned<decltype(d)> di;
  const hn::RebindToUnsigned<decltype(d)> du;
  const size_t N = hn::Lanes(d);
  for (size_t i = b; i < e; i += N) {
    // Misses (plans without compact-hits keep them) and lanes past the entries, which hold
    // stale ids, read mesh 0's triangle 0; nothing reads their colours.
    const auto g = hn::BitCast(di, hn::LoadU(du, q->geomId.data() + i));
    const auto live = hn::And(hn::FirstN(di, e - i), hn::Ne(g, hn::Set(di, int32_t(RayTracer::kInvalidId))));
    const auto geom = hn::IfThenElseZero(live, g);
    const auto prim = hn::IfThenElseZero(live, hn::BitCast(di, hn::LoadU(du, q->primId.data() + i)));
    const auto c =
        SurfaceColourLanes(d, textures, geom, prim, hn::LoadU(d, q->u.data() + i), hn::LoadU(d, q->v.data() + i));
    hn::StoreU(c.r, d, q->colourR.data() + i);
    hn::StoreU(c.g, d, q->colourG.data() + i);
    hn::StoreU(c.b, d, q->colourB.data() + i);
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(LookupTextureLanesImpl);

void LookupTextureLanes(const TextureTable& textures, size_t b, size_t e, RayQueue* q) {
  HWY_DYNAMIC_DISPATCH(LookupTextureLanesImpl)(textures, b, e, q);
}

void LookupTextures(const TextureTable& textures, RayQueue* q) {
  if (q->colourR.Capacity() < q->Capacity())
    for (Column<float>* c : {&q->colourR, &q->colourG, &q->colourB}) c->Reserve(q->Capacity());
  // Chunks of whole vectors: a chunk's last vector may run past its end, never into the next.
  ParallelChunks(q->size, 1024, [&](size_t b, size_t e) { LookupTextureLanes(textures, b, e, q); });
}
}  // namespace wf
#endif  // HWY_ONCE
