// Stage: emission seen along the paths' rays, on SIMD lanes (Highway's skeleton pattern). A
// vector of rays costs a few operations when none of them hit an emitter, which after a bounce
// is most of them; where some do, their weights are computed on the lanes and only the adds
// to their samples' radiance are scalar (a stream's rays have distinct slots, so the order of
// the adds changes nothing).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/emitter_hits.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "core/parallel.h"
#include "hwy/highway.h"
#include "kernels/emitter_hits.h"
#include "kernels/area_light_pdf-inl.h"
#include "kernels/index_column-inl.h"
#include "kernels/intersect.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Rays [b, e) of q: cos = -((n.x d.x + n.y d.y) + n.z d.z), the light's solid-angle pdf as
// light sampling computes it (kernels/area_light_pdf-inl.h), and the contribution (beta Le) w
// per channel.
void EmitterHitsImpl(const SceneTables& t, const RayQueue& q, EmissionWeight weight, SampleSlots* slots, size_t b,
                     size_t e) {
  const hn::ScalableTag<float> d;
  const hn::RebindToUnsigned<decltype(d)> du;
  const hn::RebindToSigned<decltype(d)> di;
  using V = hn::Vec<decltype(d)>;
  const size_t N = hn::Lanes(d);
  const IndexColumn<decltype(du)> meshEmitter(t.meshEmitter);
  const IndexColumn<decltype(d)> leR(t.lights.le[0]), leG(t.lights.le[1]), leB(t.lights.le[2]);
  const IndexColumn<decltype(d)> area(t.lights.area);
  const auto invalid = hn::Set(du, RayTracer::kInvalidId), none = hn::Set(du, SceneTables::kNoEmitter);
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f), pick = hn::Set(d, t.emitterPickPdf);
  HWY_ALIGN float cr[hn::MaxLanes(d)], cg[hn::MaxLanes(d)], cb[hn::MaxLanes(d)];
  HWY_ALIGN uint32_t slot[hn::MaxLanes(d)];
  for (size_t i = b; i < e; i += N) {
    const auto lanes = hn::FirstN(du, e - i);
    const auto g = hn::LoadU(du, q.geomId.data() + i);
    const auto hit = hn::And(lanes, hn::Ne(g, invalid));
    const auto em = meshEmitter.At(hn::BitCast(di, hn::IfThenElseZero(hit, g)));
    const auto onEmitter = hn::And(hit, hn::Ne(em, none));
    if (hn::AllFalse(du, onEmitter)) continue;
    const auto emitter = hn::BitCast(di, hn::IfThenElseZero(onEmitter, em));
    const V dot = hn::Add(hn::Add(hn::Mul(hn::LoadU(d, q.nsX.data() + i), hn::LoadU(d, q.dirX.data() + i)),
                                  hn::Mul(hn::LoadU(d, q.nsY.data() + i), hn::LoadU(d, q.dirY.data() + i))),
                          hn::Mul(hn::LoadU(d, q.nsZ.data() + i), hn::LoadU(d, q.dirZ.data() + i)));
    const V cosLight = hn::Neg(dot);
    // Its emitting side only (a one-sided emitter's back adds nothing).
    auto add = hn::And(hn::RebindMask(d, onEmitter), hn::Gt(cosLight, zero));
    // Seen from the camera or through a delta lobe. Only the weights below read the previous
    // vertex's columns: kAlways leaves them unwritten (kernels/bsdf_kernels.cpp).
    auto direct = [&] {
      return hn::RebindMask(
          d, hn::Or(hn::Eq(hn::LoadU(du, q.depth.data() + i), hn::Zero(du)),
                    hn::Ne(hn::And(hn::LoadU(du, q.prevFlags.data() + i), hn::Set(du, kPrevDelta)), hn::Zero(du))));
    };
    V w = one;
    if (weight == EmissionWeight::kAfterDelta) {
      add = hn::And(add, direct());
    } else if (weight == EmissionWeight::kBalance) {
      const V pdfLight = AreaLightPdfLanes(d, pick, hn::LoadU(d, q.tfar.data() + i), area.At(emitter), cosLight);
      const V pdfBsdf = hn::LoadU(d, q.prevPdf.data() + i);
      const V sum = hn::Add(pdfBsdf, pdfLight);
      const V balance = hn::IfThenElseZero(hn::Gt(sum, zero), hn::Div(pdfBsdf, sum));
      w = hn::IfThenElse(direct(), one, balance);
    }
    if (hn::AllFalse(d, add)) continue;
    hn::Store(hn::Mul(hn::Mul(hn::LoadU(d, q.betaR.data() + i), leR.At(emitter)), w), d, cr);
    hn::Store(hn::Mul(hn::Mul(hn::LoadU(d, q.betaG.data() + i), leG.At(emitter)), w), d, cg);
    hn::Store(hn::Mul(hn::Mul(hn::LoadU(d, q.betaB.data() + i), leB.At(emitter)), w), d, cb);
    hn::Store(hn::LoadU(du, q.slot.data() + i), du, slot);
    uint64_t bits = 0;
    hn::StoreMaskBits(d, add, reinterpret_cast<uint8_t*>(&bits));
    for (; bits != 0; bits &= bits - 1) {
      const size_t l = size_t(__builtin_ctzll(bits));
      slots->radianceR[slot[l]] += cr[l];
      slots->radianceG[slot[l]] += cg[l];
      slots->radianceB[slot[l]] += cb[l];
    }
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(EmitterHitsImpl);

void AddEmitterHits(const SceneTables& t, const RayQueue& q, EmissionWeight weight, SampleSlots* slots) {
  if (t.meshes.empty()) return;  // nothing to hit
  ParallelChunks(q.size, kChunkSize,
                 [&](size_t b, size_t e) { HWY_DYNAMIC_DISPATCH(EmitterHitsImpl)(t, q, weight, slots, b, e); });
}
}  // namespace wf
#endif  // HWY_ONCE
