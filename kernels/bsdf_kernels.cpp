// Stage: the BSDF kernels (kernels/bsdf_kernels.h), in chunks of one type's entries, two SIMD
// passes each (per-target bodies, Highway's skeleton pattern):
//  - BsdfKeyLanes: the random-number keys of the entries' BSDF samples, for one batched
//    call of the sampler over the chunk;
//  - BsdfVectors: per vector of entries, everything else in registers: the shading frame, wi
//    and the light sample's direction in it, the BSDF's parameters, its evaluation towards the
//    light sample and its sample (core/bsdf_*-inl.h), then the results back to the queues
//    (the finished light sample; the continuation, or the end of the path).
// Lanes index queue entries through `entries`, padded to whole vectors by repeating the last
// entry within its own vector: the copies read the same inputs and write the same values.
// Both passes walk the vectors that hold one of the first n entries, only: where a target's
// vector is narrower than the 16-lane padding, a vector of copies alone would apply the
// entry's update a second time (and may consist of lanes that are not live, kernels/queues.h).
// The formulas follow the scalar ones (core/frame.h, core/bsdf.cpp, kernels/ray_offset.h)
// operation by operation. A type left out of the build (WF_BSDF_TYPES, core/bsdf_types.h)
// has no loop instantiated.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/bsdf_kernels.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#ifndef WF_BSDF_KERNELS_LANES_
#define WF_BSDF_KERNELS_LANES_
#include <cstddef>
#include <cstdint>

#include "kernels/bsdf_kernels.h"

namespace wf {
/// Entries per BSDF-kernel chunk (their keys and random numbers stay in L1).
inline constexpr size_t kBsdfChunk = 128;

/// The random-number keys of the entries' BSDF samples (pixel, sample, dimension group).
struct BsdfRngKeys {
  alignas(64) uint32_t pixel[kBsdfChunk], sample[kBsdfChunk], group[kBsdfChunk];
};

/// The entries' random numbers: u1, u2 for the BSDF sample, u3 for Whitted's continuation at
/// delta vertices (drawn only when the plan's mode asks for it).
struct BsdfRandom {
  alignas(64) float u1[kBsdfChunk], u2[kBsdfChunk], u3[kBsdfChunk];
};
}  // namespace wf
#endif  // WF_BSDF_KERNELS_LANES_

#include <algorithm>

#include "core/bsdfs-inl.h"
#include "hwy/highway.h"
#include "kernels/entry_access-inl.h"
#include "kernels/index_column-inl.h"
#include "kernels/ray_offset-inl.h"
#include "kernels/sample_dims-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {

// Frame::FromNormal on lanes: tangents s and t of unit normal n (Duff et al. 2017).
template <class D, class V = hn::Vec<D>>
HWY_INLINE void FrameLanes(D d, V nx, V ny, V nz, V* s, V* t) {
  const V one = hn::Set(d, 1.0f);
  const V sign = hn::CopySign(one, nz);
  const V a = hn::Div(hn::Set(d, -1.0f), hn::Add(sign, nz));
  const V b = hn::Mul(hn::Mul(nx, ny), a);
  s[0] = hn::Add(one, hn::Mul(hn::Mul(hn::Mul(sign, nx), nx), a));
  s[1] = hn::Mul(sign, b);
  s[2] = hn::Neg(hn::Mul(sign, nx));
  t[0] = b;
  t[1] = hn::Add(sign, hn::Mul(hn::Mul(ny, ny), a));
  t[2] = hn::Neg(ny);
}

template <class V>
HWY_INLINE V Dot3(V ax, V ay, V az, V bx, V by, V bz) {
  return hn::Add(hn::Add(hn::Mul(ax, bx), hn::Mul(ay, by)), hn::Mul(az, bz));
}

void BsdfKeyLanesImpl(const uint32_t* entries, size_t n, const RayQueue& q, BsdfRngKeys* keys) {
  const hn::ScalableTag<uint32_t> du;
  const hn::RebindToSigned<decltype(du)> di;
  const size_t N = hn::Lanes(du);
  const size_t capacity = q.orgX.Capacity();
  for (size_t j = 0; j < n; j += N) {
    const EntryAccess<decltype(di)> a(di, entries, j, capacity);
    // The path's pixel and sample, the bounce's group.
    hn::Store(Fetch(du, a, q.pixel.data()), du, keys->pixel + j);
    hn::Store(Fetch(du, a, q.sample.data()), du, keys->sample + j);
    const auto depth = Fetch(du, a, q.depth.data());
    hn::Store(BsdfGroupLanes(du, depth), du, keys->group + j);
  }
}

template <BsdfType T>
void VectorsOfType(const uint32_t* entries, size_t n, const SceneTables& t, const PathMode& mode,
                   const BsdfRandom& u, RayQueue* q, ShadowQueue* sh) {
  // The parameters the type reads (its traits' kParams): a diffuse surface needs its albedo only.
  using Bsdf = BsdfOf<T>;
  constexpr bool kColour = ReadsSlot(Bsdf::kParams, BsdfSlot::kColour);
  constexpr bool kRough = ReadsSlot(Bsdf::kParams, BsdfSlot::kAlpha);
  constexpr bool kIor = ReadsSlot(Bsdf::kParams, BsdfSlot::kIor);
  constexpr bool kRefracts = IsTransmissiveBsdf(T);
  // Delta BSDFs are never evaluated towards a light sample (the kernel gets no shadow queue).
  const bool evalLight = sh != nullptr && !IsDeltaBsdf(T);
  const PathColumns columns = ReadColumns(mode);
  using D = hn::ScalableTag<float>;
  const D d;
  const hn::RebindToSigned<decltype(d)> di;
  const hn::RebindToUnsigned<decltype(d)> du;
  using V = hn::Vec<decltype(d)>;
  const size_t N = hn::Lanes(d);
  // Entries a two-vector window may read: every column of the queues has this many.
  const size_t capacity = sh ? std::min(q->orgX.Capacity(), sh->orgX.Capacity()) : q->orgX.Capacity();
  const IndexColumn<hn::ScalableTag<uint32_t>> meshBsdf(t.meshBsdf);
  using Params = IndexColumn<hn::ScalableTag<float>>;
  const Params colR(t.bsdfColour[0]), colG(t.bsdfColour[1]), colB(t.bsdfColour[2]), alpha(t.bsdfAlpha),
      intIOR(t.bsdfIntIOR), extIOR(t.bsdfExtIOR);
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f), inf = hn::Set(d, HUGE_VALF);
  auto finite = [&](V r, V g, V bl) {
    return hn::And(hn::And(hn::Lt(hn::Abs(r), inf), hn::Lt(hn::Abs(g), inf)), hn::Lt(hn::Abs(bl), inf));
  };
  auto black = [&](V r, V g, V bl) { return hn::And(hn::And(hn::Eq(r, zero), hn::Eq(g, zero)), hn::Eq(bl, zero)); };
  for (size_t j = 0; j < n; j += N) {
    const EntryAccess<decltype(di)> a(di, entries, j, capacity);
    // The parameters of the hit mesh's BSDF. Lanes all on one mesh (the usual vector)
    // broadcast its BSDF's parameters; other vectors read the mesh's BSDF and its parameters
    // by lane (kernels/index_column-inl.h). Lanes of a dense block that are not live
    // (kernels/classify_hits.h) may lie past the queue's entries: their mesh is the first live
    // lane's, so every index read below is in range (their results are never stored).
    BsdfParamLanes<D> p{zero, zero, zero, zero, zero, zero};
    if constexpr (kColour || kRough || kIor) {
      auto live = [&](auto v) {
        if (a.allLive) return v;
        return hn::IfThenElse(a.live, v, hn::Set(di, hn::ExtractLane(v, hn::FindKnownFirstTrue(di, a.live))));
      };
      const auto geom = live(hn::BitCast(di, Fetch(du, a, q->geomId.data())));
      const bool oneMesh = hn::AllTrue(di, hn::Eq(geom, hn::Set(di, hn::GetLane(geom))));
      const int32_t bsdf0 = int32_t(meshBsdf[uint32_t(hn::GetLane(geom))]);
      const auto bsdf = oneMesh ? hn::Set(di, bsdf0) : hn::BitCast(di, meshBsdf.At(geom));
      auto param = [&](const Params& column) { return oneMesh ? hn::Set(d, column[size_t(bsdf0)]) : column.At(bsdf); };
      if (kColour && mode.textures) {  // texture-lookup's colours (kernels/texture_lookup.h)
        p.r = Fetch(d, a, q->colourR.data());
        p.g = Fetch(d, a, q->colourG.data());
        p.b = Fetch(d, a, q->colourB.data());
      } else if (kColour) {
        p.r = param(colR);
        p.g = param(colG);
        p.b = param(colB);
      }
      if (kRough) p.alpha = param(alpha);
      if (kIor) {
        p.intIOR = param(intIOR);
        p.extIOR = param(extIOR);
      }
    }
    // The shading frame; wi (towards the previous vertex) and the light sample's direction in it.
    const V nx = Fetch(d, a, q->nsX.data()), ny = Fetch(d, a, q->nsY.data()), nz = Fetch(d, a, q->nsZ.data());
    V s[3], tt[3];
    FrameLanes(d, nx, ny, nz, s, tt);
    const V vx = hn::Neg(Fetch(d, a, q->dirX.data())), vy = hn::Neg(Fetch(d, a, q->dirY.data())),
            vz = hn::Neg(Fetch(d, a, q->dirZ.data()));
    const V wix = Dot3(vx, vy, vz, s[0], s[1], s[2]), wiy = Dot3(vx, vy, vz, tt[0], tt[1], tt[2]),
            wiz = Dot3(vx, vy, vz, nx, ny, nz);
    const V betaR = Fetch(d, a, q->betaR.data()), betaG = Fetch(d, a, q->betaG.data()),
            betaB = Fetch(d, a, q->betaB.data());
    // The light sample: beta f contrib |cos| w, where w is the MIS weight (1 for point lights).
    if (evalLight) {
      const V lx = Fetch(d, a, sh->dirX.data()), ly = Fetch(d, a, sh->dirY.data()), lz = Fetch(d, a, sh->dirZ.data());
      const V wlx = Dot3(lx, ly, lz, s[0], s[1], s[2]), wly = Dot3(lx, ly, lz, tt[0], tt[1], tt[2]),
              wlz = Dot3(lx, ly, lz, nx, ny, nz);
      const BsdfEvalLanes<D> e = Bsdf::EvalPdf(d, wix, wiy, wiz, wlx, wly, wlz, p);
      const auto active = hn::Le(Fetch(d, a, sh->tnear.data()), Fetch(d, a, sh->tfar.data()));
      const V pdfLight = Fetch(d, a, sh->lightPdf.data());
      V w = one;
      if (mode.misNextEvent)
        w = hn::IfThenElse(hn::Gt(pdfLight, zero), hn::Div(pdfLight, hn::Add(pdfLight, e.pdf)), one);
      const V k = hn::Mul(hn::Abs(wlz), w);
      const V oldR = Fetch(d, a, sh->contribR.data()), oldG = Fetch(d, a, sh->contribG.data()),
              oldB = Fetch(d, a, sh->contribB.data());
      const V cr = hn::Mul(hn::Mul(hn::Mul(betaR, e.fR), oldR), k);
      const V cg = hn::Mul(hn::Mul(hn::Mul(betaG, e.fG), oldG), k);
      const V cb = hn::Mul(hn::Mul(hn::Mul(betaB, e.fB), oldB), k);
      const auto bad = hn::And(active, hn::Or(black(cr, cg, cb), hn::Not(finite(cr, cg, cb))));
      const auto good = hn::AndNot(bad, active);
      // Active and useless: deactivated; inactive: written back unchanged.
      Put(d, a, hn::IfThenElse(good, cr, hn::IfThenElse(active, zero, oldR)), sh->contribR.data());
      Put(d, a, hn::IfThenElse(good, cg, hn::IfThenElse(active, zero, oldG)), sh->contribG.data());
      Put(d, a, hn::IfThenElse(good, cb, hn::IfThenElse(active, zero, oldB)), sh->contribB.data());
      if (!hn::AllFalse(d, bad)) {
        Put(d, a, hn::IfThenElse(bad, zero, Fetch(d, a, sh->tnear.data())), sh->tnear.data());
        Put(d, a, hn::IfThenElse(bad, hn::Set(d, -1.0f), Fetch(d, a, sh->tfar.data())), sh->tfar.data());
        Put(d, a, hn::IfThenElseZero(hn::Not(bad), pdfLight), sh->lightPdf.data());
      }
    }
    const BsdfSampleLanes<D> smp = Bsdf::Sample(d, wix, wiy, wiz, hn::Load(d, u.u1 + j), hn::Load(d, u.u2 + j), p);
    // The continuation, or the end of the path.
    const auto delta = smp.isDelta;
    auto go = mode.continueNonDelta ? hn::Eq(zero, zero) : hn::Ne(zero, zero);
    V scale = one;
    if (mode.deltaContinueProbability < 1.0f) {
      const auto take = hn::Lt(hn::Load(d, u.u3 + j), hn::Set(d, mode.deltaContinueProbability));
      go = hn::Or(hn::And(delta, take), hn::AndNot(delta, go));
      scale = hn::IfThenElse(delta, hn::Set(d, 1.0f / mode.deltaContinueProbability), one);
    } else {
      go = hn::Or(go, delta);
    }
    const V wr = hn::Mul(smp.weightR, scale), wg = hn::Mul(smp.weightG, scale), wb = hn::Mul(smp.weightB, scale);
    // A path whose throughput becomes exactly zero (a red wall after a green one) ends here: all
    // it could add later is zero, so tracing it on would only cost rays.
    const V nbR = hn::Mul(betaR, wr), nbG = hn::Mul(betaG, wg), nbB = hn::Mul(betaB, wb);
    const auto cont = hn::AndNot(hn::Or(black(nbR, nbG, nbB), hn::Not(finite(wr, wg, wb))), go);
    // The world direction: ToWorld(wo) normalised (s x + t y) + n z, times 1 / length.
    const V wxw = hn::Add(hn::Add(hn::Mul(s[0], smp.wox), hn::Mul(tt[0], smp.woy)), hn::Mul(nx, smp.woz));
    const V wyw = hn::Add(hn::Add(hn::Mul(s[1], smp.wox), hn::Mul(tt[1], smp.woy)), hn::Mul(ny, smp.woz));
    const V wzw = hn::Add(hn::Add(hn::Mul(s[2], smp.wox), hn::Mul(tt[2], smp.woy)), hn::Mul(nz, smp.woz));
    const V inv = hn::Div(one, hn::Sqrt(Dot3(wxw, wyw, wzw, wxw, wyw, wzw)));
    const V dx = hn::Mul(wxw, inv), dy = hn::Mul(wyw, inv), dz = hn::Mul(wzw, inv);
    const V px = Fetch(d, a, q->orgX.data()), py = Fetch(d, a, q->orgY.data()), pz = Fetch(d, a, q->orgZ.data());
    V rx, ry, rz;
    OffsetRayOriginLanes(d, px, py, pz, Fetch(d, a, q->ngX.data()), Fetch(d, a, q->ngY.data()),
                         Fetch(d, a, q->ngZ.data()), Fetch(d, a, q->pError.data()), dx, dy, dz, rx, ry, rz);
    // An ended path gets tfar -1, which continue-paths ends it by; nothing reads its other
    // columns after this, so they take the lanes' values as they are (no blend with the old
    // values, and no fetch of them).
    Put(d, a, rx, q->orgX.data());
    Put(d, a, ry, q->orgY.data());
    Put(d, a, rz, q->orgZ.data());
    Put(d, a, dx, q->dirX.data());
    Put(d, a, dy, q->dirY.data());
    Put(d, a, dz, q->dirZ.data());
    Put(d, a, hn::IfThenElse(cont, inf, hn::Set(d, -1.0f)), q->tfar.data());
    Put(d, a, nbR, q->betaR.data());
    Put(d, a, nbG, q->betaG.data());
    Put(d, a, nbB, q->betaB.data());
    // The path columns the mode reads (PathColumns; each a scatter where the entries are
    // sparse). Only a refraction changes eta: every other type's sample has eta exactly 1.
    if (kRefracts && columns.eta) Put(d, a, hn::Mul(Fetch(d, a, q->eta.data()), smp.eta), q->eta.data());
    if (columns.prevPdf) Put(d, a, smp.pdf, q->prevPdf.data());
    if (columns.prevFlags)
      Put(du, a, hn::IfThenElse(hn::RebindMask(du, delta), hn::Set(du, kPrevDelta), hn::Zero(du)), q->prevFlags.data());
  }
}

void BsdfVectorsImpl(BsdfType type, const uint32_t* entries, size_t n, const SceneTables& t, const PathMode& mode,
                     const BsdfRandom& u, RayQueue* q, ShadowQueue* sh) {
  // A type left out of the build has no loop (MakePlan gives it no stage).
  VisitBsdf<true>(
      type, [&](auto tag) { VectorsOfType<decltype(tag)::value>(entries, n, t, mode, u, q, sh); }, [] {});
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "core/parallel.h"
#include "core/sampler.h"
#include "kernels/sample_dims.h"

namespace wf {
HWY_EXPORT(BsdfKeyLanesImpl);
HWY_EXPORT(BsdfVectorsImpl);

void RunBsdfKernel(BsdfType type, const SceneTables& t, const PathMode& mode, const Sampler& sampler,
                   const uint32_t* entries, size_t n, RayQueue* q, ShadowQueue* shadows) {
  ParallelChunks(n, kBsdfChunk, [&](size_t begin, size_t end) {
    // Lanes [m, padded) repeat the last entry so whole vectors stay valid. The copies sit in
    // the same vector as the entry itself, so its read-modify-writes all start from its
    // values before the kernel.
    alignas(64) uint32_t lanes[kBsdfChunk];
    const size_t m = end - begin;
    const size_t padded = RoundUpToLanes(m);
    for (size_t j = 0; j < padded; ++j) lanes[j] = entries[begin + (j < m ? j : m - 1)];
    // The chunk's random numbers in one SIMD call (independent vectors side by side keep
    // Philox's multipliers busy), then the kernel's vectors.
    BsdfRngKeys keys;
    HWY_DYNAMIC_DISPATCH(BsdfKeyLanesImpl)(lanes, m, *q, &keys);
    BsdfRandom u;
    // u3 only decides Whitted's continuation at delta vertices.
    float* const u3 = mode.deltaContinueProbability < 1.0f ? u.u3 : nullptr;
    SampleBatch(sampler, kBsdfLayout, keys.pixel, keys.sample, keys.group, padded, u.u1, u.u2, u3, nullptr);
    HWY_DYNAMIC_DISPATCH(BsdfVectorsImpl)(type, lanes, m, t, mode, u, q, shadows);
  });
}
}  // namespace wf
#endif  // HWY_ONCE
