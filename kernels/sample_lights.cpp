// Stage sample-lights (kernels/sample_lights.h) on SIMD lanes: the random-number keys; which
// light and which of its triangles each entry samples; then the point on the light, the
// direction and distance to it, the solid-angle pdf, Le / pdf and the offset shadow-ray
// origin. Each in the same operations and order as the scalar formulas, so the lanes equal
// them bit for bit. Then the stage's parallel loop over chunks.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/sample_lights.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "core/warp-inl.h"
#include "hwy/highway.h"
#include "core/discrete_pdf.h"
#include "kernels/intersect.h"
#include "kernels/sample_lights.h"
#include "kernels/area_light_pdf-inl.h"
#include "kernels/index_column-inl.h"
#include "kernels/path_mode-inl.h"
#include "kernels/sample_dims-inl.h"
#include "kernels/ray_offset-inl.h"
#include "kernels/record_columns-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {

template <class D, class V = hn::Vec<D>>
HWY_INLINE V Dot3(V ax, V ay, V az, V bx, V by, V bz) {
  return hn::Add(hn::Add(hn::Mul(ax, bx), hn::Mul(ay, by)), hn::Mul(az, bz));
}

// (a b0 + b b1) + c b2, as the scalar Vec3 expression.
template <class V>
HWY_INLINE V Interpolate(V a, V b, V c, V b0, V b1, V b2) {
  return hn::Add(hn::Add(hn::Mul(a, b0), hn::Mul(b, b1)), hn::Mul(c, b2));
}

// SampleReuse's rewritten sample: (u - cdf[i]) / pmf(i), kept below 1 (0 for an empty interval).
template <class D, class V = hn::Vec<D>>
HWY_INLINE V ReusedSample(D d, V u, V lo, V w) {
  return hn::IfThenElseZero(hn::Gt(w, hn::Zero(d)), hn::Min(hn::Div(hn::Sub(u, lo), w), hn::Set(d, 0x1.fffffep-1f)));
}

// The light table's per-emitter columns the triangle choice reads, by each lane's emitter
// (kernels/index_column-inl.h: from registers for at most one vector of emitters; veach has 5).
template <class D>
struct ChoiceTables {
  using DU = hn::RebindToUnsigned<D>;
  explicit ChoiceTables(const LightTable& lt)
      : triangles(lt.triangles), cdfFirst(lt.cdfFirst), guideFirst(lt.guideFirst),
        guideLastCell(lt.guideLastCell), guideScale(lt.guideScale) {}
  IndexColumn<DU> triangles, cdfFirst, guideFirst, guideLastCell;
  IndexColumn<D> guideScale;
};

// DiscretePdf::SampleReuse on lanes, for the lanes in `area` (emitter em, sample u): the
// triangle index, returned, and the reused sample, stored to u1out for those lanes. The same
// float operations as the scalar function, so the same answers: count the bounds below u for
// up to kCountBelow triangles, else walk the guide table up to three steps (the rare longer
// range finishes in the scalar function).
template <class D, class VI>
HWY_INLINE hn::Vec<hn::RebindToUnsigned<D>> ChooseTriangle(D d, const SceneTables& t, const ChoiceTables<D>& ct,
                                                           VI em, hn::Mask<D> area, hn::Vec<D> u, float* u1out) {
  const LightTable& lt = t.lights;
  const hn::RebindToUnsigned<D> du;
  const hn::RebindToSigned<D> di;
  const size_t N = hn::Lanes(d);
  const auto areaU = hn::RebindMask(du, area);
  // Every area lane on one emitter of few triangles (a scene with one small light): its cdf
  // fits a register, so the bounds broadcast and the reuse permutes instead of gathering.
  const uint32_t em0 = uint32_t(hn::GetLane(hn::MaxOfLanes(di, hn::IfThenElseZero(hn::RebindMask(di, area), em))));
  const bool uniform = hn::AllTrue(du, hn::Or(hn::Not(areaU), hn::Eq(hn::BitCast(du, em), hn::Set(du, em0))));
  if (uniform && N == 16 && lt.triangles[em0] < 16) {
    const uint32_t count = lt.triangles[em0], base = lt.cdfFirst[em0];
    const auto cdf = hn::LoadU(d, lt.cdf.data() + base);  // count + 1 <= 16 values (padded table)
    auto i = hn::Zero(du);
    for (uint32_t k = 1; k < count; ++k)
      i = hn::Add(i, hn::IfThenElseZero(hn::RebindMask(du, hn::Not(hn::Lt(u, hn::Set(d, lt.cdf[base + k])))), hn::Set(du, 1u)));
    i = hn::IfThenElseZero(areaU, i);
    const auto lo = hn::TableLookupLanes(cdf, hn::IndicesFromVec(d, hn::BitCast(di, i)));
    const auto w = hn::Sub(hn::TableLookupLanes(cdf, hn::IndicesFromVec(d, hn::BitCast(di, hn::Add(i, hn::Set(du, 1u))))), lo);
    hn::Store(hn::IfThenElse(area, ReusedSample(d, u, lo, w), u), d, u1out);
    return i;
  }
  const auto n = hn::IfThenElseZero(areaU, ct.triangles.At(em));
  const auto cdf0 = hn::BitCast(di, ct.cdfFirst.At(em));
  auto cdfAt = [&](hn::Vec<decltype(du)> k) { return hn::GatherIndex(d, lt.cdf.data(), hn::Add(cdf0, hn::BitCast(di, k))); };
  const auto one = hn::Set(du, 1u);
  auto i = hn::Zero(du);
  const auto counted = hn::And(areaU, hn::Lt(n, hn::Set(du, uint32_t(DiscretePdf::kCountBelow + 1))));
  if (!hn::AllFalse(du, counted)) {
    const uint32_t most = hn::GetLane(hn::MaxOfLanes(du, hn::IfThenElseZero(counted, n)));
    for (uint32_t k = 1; k < most; ++k) {
      const auto kk = hn::Set(du, k);
      const auto use = hn::And(counted, hn::Lt(kk, n));
      const auto c = hn::GatherIndex(d, lt.cdf.data(), hn::Add(cdf0, hn::BitCast(di, hn::IfThenElseZero(use, kk))));
      i = hn::Add(i, hn::IfThenElseZero(hn::And(use, hn::RebindMask(du, hn::Not(hn::Lt(u, c)))), one));
    }
  }
  const auto guided = hn::AndNot(counted, areaU);
  if (!hn::AllFalse(du, guided)) {
    const auto g0 = hn::BitCast(di, ct.guideFirst.At(em));
    const auto x = hn::Mul(u, ct.guideScale.At(em));
    const auto last = ct.guideLastCell.At(em);
    // A table without a guide (not normalised) is left to the scalar function.
    const auto noGuide = hn::And(guided, hn::Eq(last, hn::Set(du, LightTable::kNoGuide)));
    // CellOf: floor(x) clamped to the last cell, 0 for negative and NaN x.
    const auto cell = hn::IfThenElseZero(hn::AndNot(noGuide, hn::RebindMask(du, hn::Ge(x, hn::Zero(d)))),
                                         hn::Min(hn::BitCast(du, hn::ConvertTo(di, x)), last));
    const auto k = hn::BitCast(di, hn::IfThenElseZero(guided, cell));
    auto gi = hn::GatherIndex(du, lt.guide.data(), hn::Add(g0, k));
    const auto hi = hn::GatherIndex(du, lt.guide.data(), hn::Add(hn::Add(g0, k), hn::Set(di, 1)));
    // Up to three steps, each a dependent gather; a step that moves no lane ends the walk (the
    // test after the loop would find nothing either).
    auto more = [&](hn::Vec<decltype(du)> at) {
      return hn::And(guided, hn::And(hn::Lt(at, hi), hn::RebindMask(du, hn::Not(hn::Lt(u, cdfAt(hn::Add(at, one)))))));
    };
    auto step = more(gi);
    for (int k = 0; k < 3 && !hn::AllFalse(du, step); ++k) {
      gi = hn::Add(gi, hn::IfThenElseZero(step, one));
      step = more(gi);
    }
    const auto longer = hn::Or(noGuide, step);
    if (!hn::AllFalse(du, longer)) {
      HWY_ALIGN uint32_t lanes[hn::MaxLanes(du)], ems[hn::MaxLanes(du)];
      HWY_ALIGN float us[hn::MaxLanes(d)];
      hn::Store(gi, du, lanes);
      hn::Store(hn::BitCast(du, em), du, ems);
      hn::Store(u, d, us);
      for (size_t l = 0; l < N; ++l)
        if (hn::ExtractLane(hn::VecFromMask(du, longer), l)) lanes[l] = uint32_t(t.emitters[ems[l]].triangles->Sample(us[l]));
      gi = hn::Load(du, lanes);
    }
    i = hn::IfThenElse(guided, gi, i);
  }
  const auto lo = cdfAt(i), w = hn::Sub(cdfAt(hn::Add(i, one)), lo);
  hn::Store(hn::IfThenElse(area, ReusedSample(d, u, lo, w), u), d, u1out);
  return i;
}

void LightRngKeyLanesImpl(const RayQueue& q, size_t base, size_t n, uint32_t* pixel, uint32_t* sample,
                          uint32_t* group) {
  const hn::ScalableTag<uint32_t> du;
  const size_t N = hn::Lanes(du);
  for (size_t j = 0; j < n; j += N) {
    hn::Store(hn::LoadU(du, q.pixel.data() + base + j), du, pixel + j);
    hn::Store(hn::LoadU(du, q.sample.data() + base + j), du, sample + j);
    const auto depth = hn::LoadU(du, q.depth.data() + base + j);
    hn::Store(LightGroupLanes(du, depth), du, group + j);
  }
}

void LightChoiceLanesImpl(const RayQueue& q, size_t base, size_t n, const float* u0, const SceneTables& t,
                          int maxDepth, LightLaneBuffers* b) {
  const hn::ScalableTag<float> d;
  const hn::RebindToUnsigned<decltype(d)> du;
  const hn::RebindToSigned<decltype(d)> di;
  const size_t N = hn::Lanes(d);
  const uint32_t emitters = uint32_t(t.emitters.size());
  if (emitters == 0) {  // nothing to sample: every lane inactive
    for (size_t j = 0; j < n; j += N) {
      hn::Store(hn::Zero(du), du, b->emitter + j);
      hn::Store(hn::Zero(du), du, b->flags + j);
      hn::Store(hn::Zero(du), du, b->record + j);
    }
    return;
  }
  const ChoiceTables<hn::ScalableTag<float>> ct(t.lights);
  const IndexColumn<hn::ScalableTag<uint32_t>> flags(t.lights.flags), first(t.lights.first);
  const auto invalid = hn::Set(du, RayTracer::kInvalidId);
  const IndexColumn<hn::ScalableTag<uint32_t>> meshDelta(t.meshDelta);
  const auto lastEmitter = hn::Set(di, int32_t(emitters) - 1);
  const auto count = hn::Set(d, float(emitters));
  for (size_t j = 0; j < n; j += N) {
    const size_t i = base + j;
    const auto inRange = hn::FirstN(du, n - j);
    const auto geom = hn::LoadU(du, q.geomId.data() + i);
    const auto hit = hn::And(inRange, hn::Ne(geom, invalid));
    const auto safeGeom = hn::BitCast(di, hn::IfThenElseZero(hit, geom));
    auto active = hn::And(hit, hn::Eq(meshDelta.At(safeGeom), hn::Zero(du)));
    if (maxDepth >= 0) active = hn::And(active, BouncesLeftLanes(du, maxDepth, hn::LoadU(du, q.depth.data() + i)));
    // min(size_t(u0 * emitters), emitters - 1), as the scalar pick.
    const auto pick = hn::Min(hn::ConvertTo(di, hn::Mul(hn::Load(d, u0 + j), count)), lastEmitter);
    const auto em = hn::BitCast(du, hn::IfThenElseZero(hn::RebindMask(di, active), pick));
    const auto emFlags = flags.At(hn::BitCast(di, em));
    hn::Store(em, du, b->emitter + j);
    hn::Store(hn::IfThenElseZero(active, hn::Or(emFlags, hn::Set(du, kLightActive))), du, b->flags + j);
    auto record = first.At(hn::BitCast(di, em));
    const auto area = hn::AndNot(hn::TestBit(emFlags, hn::Set(du, kLightPoint)), active);
    if (!hn::AllFalse(du, area)) {
      const auto u = hn::Load(d, b->u1 + j);
      const auto tri = ChooseTriangle(d, t, ct, hn::BitCast(di, em), hn::RebindMask(d, area), u, b->u1 + j);
      record = hn::Add(record, hn::IfThenElseZero(area, tri));
    }
    hn::Store(record, du, b->record + j);
  }
}

void LightLanesImpl(const LightLaneBuffers& b, size_t n, const LightTable& lights, float emitterPickPdf,
                    const RayQueue& q, size_t base, ShadowQueue* s) {
  const hn::ScalableTag<float> d;
  const hn::RebindToUnsigned<decltype(d)> du;
  const hn::RebindToSigned<decltype(d)> di;
  using V = hn::Vec<decltype(d)>;
  const size_t N = hn::Lanes(d);
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f), pick = hn::Set(d, emitterPickPdf);
  // Per-emitter values by each lane's emitter (kernels/index_column-inl.h).
  using Column = IndexColumn<hn::ScalableTag<float>>;
  const Column area(lights.area), leR(lights.le[0]), leG(lights.le[1]), leB(lights.le[2]);
  for (size_t j = 0; j < n; j += N) {
    const size_t i = base + j;  // queue entry of lane 0 (capacity is a lane multiple)
    const auto flags = hn::Load(du, b.flags + j);
    const auto isPoint = hn::RebindMask(d, hn::TestBit(flags, hn::Set(du, kLightPoint)));
    const auto hasNormals = hn::RebindMask(d, hn::TestBit(flags, hn::Set(du, kLightNormals)));
    const auto active = hn::RebindMask(d, hn::TestBit(flags, hn::Set(du, kLightActive)));
    // The lane's record (vertices, normals) and its emitter's values, gathered (on AVX-512,
    // records loaded whole and transposed).
    const auto record = hn::Mul(hn::BitCast(di, hn::Load(du, b.record + j)), hn::Set(di, int32_t(LightTable::kRecordFloats)));
    const auto emitter = hn::BitCast(di, hn::Load(du, b.emitter + j));
    V p[9], nn[9];
    // Point lights need only p0: a vector without area lights gathers 3 values, not 9.
    const bool anyArea = !hn::AllFalse(d, hn::AndNot(isPoint, active));
    bool transposed = false;
#if HWY_TARGET <= HWY_AVX3
    if constexpr (hn::MaxLanes(d) == 16) {
      const bool anyNormals = anyArea && !hn::AllFalse(d, hasNormals);
      if (anyArea) {  // 9 or 18 floats per lane: the first 16 loaded whole and transposed
        V column[16];
        RecordColumns16(lights.records.data(), hn::BitCast(du, record), column);
        for (int k = 0; k < 9; ++k) p[k] = column[k];
        for (int k = 0; k < 7; ++k) nn[k] = column[9 + k];
        if (anyNormals) {
          nn[7] = hn::GatherIndex(d, lights.records.data() + 16, record);
          nn[8] = hn::GatherIndex(d, lights.records.data() + 17, record);
        }
        transposed = true;
      }
    }
#endif
    if (!transposed)
      for (int k = 0; k < 9; ++k)
        p[k] = k < 3 || anyArea ? hn::GatherIndex(d, lights.records.data() + k, record) : p[k % 3];
    // The point: uniform barycentrics on the triangle, or the point light itself.
    V b0, b1;
    SquareToUniformTriangle(d, hn::Load(d, b.u1 + j), hn::Load(d, b.u2 + j), b0, b1);
    const V b2 = hn::Sub(hn::Sub(one, b0), b1);
    const V yx = hn::IfThenElse(isPoint, p[0], Interpolate(p[0], p[3], p[6], b0, b1, b2));
    const V yy = hn::IfThenElse(isPoint, p[1], Interpolate(p[1], p[4], p[7], b0, b1, b2));
    const V yz = hn::IfThenElse(isPoint, p[2], Interpolate(p[2], p[5], p[8], b0, b1, b2));
    // Its unit normal: interpolated vertex normals, else the face normal.
    const V e1x = hn::Sub(p[3], p[0]), e1y = hn::Sub(p[4], p[1]), e1z = hn::Sub(p[5], p[2]);
    const V e2x = hn::Sub(p[6], p[0]), e2y = hn::Sub(p[7], p[1]), e2z = hn::Sub(p[8], p[2]);
    V nx = hn::Sub(hn::Mul(e1y, e2z), hn::Mul(e1z, e2y));
    V ny = hn::Sub(hn::Mul(e1z, e2x), hn::Mul(e1x, e2z));
    V nz = hn::Sub(hn::Mul(e1x, e2y), hn::Mul(e1y, e2x));
    if (!hn::AllFalse(d, hasNormals)) {  // no gathers for lights without vertex normals
      if (!transposed)
        for (int k = 0; k < 9; ++k) nn[k] = hn::GatherIndex(d, lights.records.data() + 9 + k, record);
      nx = hn::IfThenElse(hasNormals, Interpolate(nn[0], nn[3], nn[6], b0, b1, b2), nx);
      ny = hn::IfThenElse(hasNormals, Interpolate(nn[1], nn[4], nn[7], b0, b1, b2), ny);
      nz = hn::IfThenElse(hasNormals, Interpolate(nn[2], nn[5], nn[8], b0, b1, b2), nz);
    }
    const V len = hn::Sqrt(Dot3<decltype(d)>(nx, ny, nz, nx, ny, nz));
    const auto lenOk = hn::Gt(len, zero);
    const V invLen = hn::Div(one, len);
    nx = hn::IfThenElseZero(lenOk, hn::Mul(nx, invLen));
    ny = hn::IfThenElseZero(lenOk, hn::Mul(ny, invLen));
    nz = hn::IfThenElseZero(lenOk, hn::Mul(nz, invLen));
    // Towards the light from the hit point x.
    const V xx = hn::LoadU(d, q.orgX.data() + i), xy = hn::LoadU(d, q.orgY.data() + i),
            xz = hn::LoadU(d, q.orgZ.data() + i);
    const V vx = hn::Sub(yx, xx), vy = hn::Sub(yy, xy), vz = hn::Sub(yz, xz);
    const V dist = hn::Sqrt(Dot3<decltype(d)>(vx, vy, vz, vx, vy, vz));
    const auto distOk = hn::Gt(dist, zero);
    // Area lights: solid-angle pdf, zero when the light faces away (one-sided emitters).
    const V cosLight = hn::IfThenElseZero(distOk, hn::Div(hn::Neg(Dot3<decltype(d)>(nx, ny, nz, vx, vy, vz)), dist));
    const V pdfArea = AreaLightPdfLanes(d, pick, dist, area.At(emitter), cosLight);
    const auto pdfOk = hn::And(hn::Gt(pdfArea, zero), hn::Lt(hn::Abs(pdfArea), hn::Set(d, HUGE_VALF)));
    const V scaleArea = hn::IfThenElseZero(pdfOk, hn::Div(one, pdfArea));
    // Point lights: intensity / (dist^2 pick pdf); the buffer holds the intensity.
    const V scalePoint = hn::Div(one, hn::Mul(hn::Mul(dist, dist), pick));
    const V scale = hn::IfThenElse(isPoint, scalePoint, scaleArea);
    const V pdf = hn::IfThenElseZero(hn::Not(isPoint), pdfArea);
    const V cr = hn::Mul(leR.At(emitter), scale), cg = hn::Mul(leG.At(emitter), scale),
            cb = hn::Mul(leB.At(emitter), scale);
    const V inf = hn::Set(d, HUGE_VALF);
    const auto finite = hn::And(hn::And(hn::Lt(hn::Abs(cr), inf), hn::Lt(hn::Abs(cg), inf)), hn::Lt(hn::Abs(cb), inf));
    const auto black = hn::And(hn::And(hn::Eq(cr, zero), hn::Eq(cg, zero)), hn::Eq(cb, zero));
    const auto valid = hn::And(hn::And(active, distOk), hn::AndNot(black, finite));
    // The shadow ray: unit direction, offset origin, stopping just short of the light point.
    const V invDist = hn::Div(one, dist);
    const V dx = hn::Mul(vx, invDist), dy = hn::Mul(vy, invDist), dz = hn::Mul(vz, invDist);
    V ox, oy, oz;
    OffsetRayOriginLanes(d, xx, xy, xz, hn::LoadU(d, q.ngX.data() + i), hn::LoadU(d, q.ngY.data() + i),
                         hn::LoadU(d, q.ngZ.data() + i), hn::LoadU(d, q.pError.data() + i), dx, dy, dz, ox, oy, oz);
    const V wx = hn::Sub(yx, ox), wy = hn::Sub(yy, oy), wz = hn::Sub(yz, oz);
    const V tfar = hn::Mul(hn::Sqrt(Dot3<decltype(d)>(wx, wy, wz, wx, wy, wz)), hn::Set(d, 1.0f - 0x1p-12f));
    // Inactive lanes: tnear 0 > tfar -1 (Embree skips them) and nothing to add.
    hn::StoreU(hn::IfThenElseZero(valid, ox), d, s->orgX.data() + i);
    hn::StoreU(hn::IfThenElseZero(valid, oy), d, s->orgY.data() + i);
    hn::StoreU(hn::IfThenElseZero(valid, oz), d, s->orgZ.data() + i);
    hn::StoreU(hn::IfThenElseZero(valid, dx), d, s->dirX.data() + i);
    hn::StoreU(hn::IfThenElseZero(valid, dy), d, s->dirY.data() + i);
    hn::StoreU(hn::IfThenElse(valid, dz, one), d, s->dirZ.data() + i);
    hn::StoreU(zero, d, s->tnear.data() + i);
    hn::StoreU(hn::IfThenElse(valid, tfar, hn::Set(d, -1.0f)), d, s->tfar.data() + i);
    hn::StoreU(hn::IfThenElseZero(valid, cr), d, s->contribR.data() + i);
    hn::StoreU(hn::IfThenElseZero(valid, cg), d, s->contribG.data() + i);
    hn::StoreU(hn::IfThenElseZero(valid, cb), d, s->contribB.data() + i);
    hn::StoreU(hn::IfThenElseZero(valid, pdf), d, s->lightPdf.data() + i);
    hn::StoreU(hn::LoadU(du, q.slot.data() + i), du, s->slot.data() + i);
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <algorithm>

#include "core/parallel.h"
#include "core/sampler.h"
#include "kernels/sample_dims.h"
#include "kernels/sphere_lanes.h"

namespace wf {
HWY_EXPORT(LightLanesImpl);
HWY_EXPORT(LightChoiceLanesImpl);
HWY_EXPORT(LightRngKeyLanesImpl);

void LightChoiceLanes(const RayQueue& q, size_t base, size_t n, const float* u0, const SceneTables& t,
                      int maxDepth, LightLaneBuffers* b) {
  HWY_DYNAMIC_DISPATCH(LightChoiceLanesImpl)(q, base, n, u0, t, maxDepth, b);
}

void SampleLights(const SceneTables& t, const RayQueue& q, const PathMode& mode, const Sampler& sampler,
                  ShadowQueue* s) {
  const size_t nEmitters = t.emitters.size();
  // One point light (the common benchmark case) needs no random numbers: the choice of light
  // and the point on it are fixed. The numbers are keyed by pixel, sample and dimension, so
  // not drawing them changes no other value.
  const bool random = nEmitters > 1 || std::any_of(t.lights.flags.begin(), t.lights.flags.end(),
                                                   [](uint32_t f) { return !(f & kLightPoint); });
  ParallelChunks(q.size, kLightChunk, [&](size_t b, size_t e) {
    LightLaneBuffers lb;  // 5 KB: the choices per entry, not the vertices
    alignas(64) float u0[kLightChunk];
    // Lanes past the chunk's entries, and every lane without random numbers, sample at 0.
    const size_t drawn = random ? e - b : 0;
    if (random) {
      // The chunk's random numbers in one SIMD call (entries that need none draw them too).
      alignas(64) uint32_t pixel[kLightChunk], sample[kLightChunk], group[kLightChunk];
      HWY_DYNAMIC_DISPATCH(LightRngKeyLanesImpl)(q, b, e - b, pixel, sample, group);
      SampleBatch(sampler, kLightLayout, pixel, sample, group, e - b, u0, lb.u1, lb.u2, nullptr);
    }
    for (size_t j = drawn; j < RoundUpToLanes(e - b); ++j) u0[j] = lb.u1[j] = lb.u2[j] = 0.0f;
    // Per entry on lanes: which light (or none) and, for an area light, which of its
    // triangles (u1 reused for the point on it). Then the lanes gather the records.
    HWY_DYNAMIC_DISPATCH(LightChoiceLanesImpl)(q, b, e - b, u0, t, mode.maxDepth, &lb);
    HWY_DYNAMIC_DISPATCH(LightLanesImpl)(lb, e - b, t.lights, t.emitterPickPdf, q, b, s);
    if (t.lights.sphereLights) SphereLightLanes(lb, e - b, t.lights, t.emitterPickPdf, q, b, s);
  });
  s->size = q.size;
}
}  // namespace wf
#endif  // HWY_ONCE
