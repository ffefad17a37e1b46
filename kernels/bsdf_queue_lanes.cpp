// Per-target bodies of the BSDF kernels' gather and scatter (Highway's skeleton pattern). The
// formulas follow the scalar ones (core/frame.h, kernels/ray_offset.h) operation by operation.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/bsdf_queue_lanes.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include <algorithm>

#include "hwy/highway.h"
#include "kernels/bsdf_queue_lanes.h"
#include "kernels/entry_access-inl.h"
#include "kernels/index_column-inl.h"
#include "kernels/ray_offset-inl.h"
#include "kernels/sample_dims.h"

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

void BsdfGatherLanesImpl(BsdfType type, const uint32_t* entries, size_t n, const SceneTables& t, const RayQueue& q,
                         const ShadowQueue* shadows, BsdfLaneBuffers* b, BsdfRngKeys* keys) {
  // The parameters each type reads (core/bsdf_*-inl.h): a diffuse surface needs its albedo only.
  const bool colour = type == BsdfType::kDiffuse || type == BsdfType::kMicrofacet;
  const bool rough = type == BsdfType::kMicrofacet || type == BsdfType::kRoughDielectric;
  const bool ior = rough || type == BsdfType::kDielectric;
  const hn::ScalableTag<float> d;
  const hn::RebindToSigned<decltype(d)> di;
  const hn::RebindToUnsigned<decltype(d)> du;
  using V = hn::Vec<decltype(d)>;
  const size_t N = hn::Lanes(d);
  // Entries a two-vector window may read: every column of the queues has this many.
  const size_t capacity = shadows ? std::min(q.orgX.Capacity(), shadows->orgX.Capacity()) : q.orgX.Capacity();
  const IndexColumn<hn::ScalableTag<uint32_t>> meshBsdf(t.meshBsdf);
  using Params = IndexColumn<hn::ScalableTag<float>>;
  const Params colR(t.bsdfColour[0]), colG(t.bsdfColour[1]), colB(t.bsdfColour[2]), alpha(t.bsdfAlpha),
      intIOR(t.bsdfIntIOR), extIOR(t.bsdfExtIOR);
  for (size_t j = 0; j < n; j += N) {
    const EntryAccess<decltype(di)> a(di, entries, j, capacity);
    // The random-number keys: the path's pixel and sample, the bounce's group.
    hn::Store(Fetch(du, a, q.pixel.data()), du, keys->pixel + j);
    hn::Store(Fetch(du, a, q.sample.data()), du, keys->sample + j);
    const auto depth = Fetch(du, a, q.depth.data());
    static_assert(BsdfGroup(5) == BsdfGroup(0) + 2 * 5, "the group below is BsdfGroup(depth)");
    hn::Store(hn::Add(hn::Set(du, BsdfGroup(0)), hn::Add(depth, depth)), du, keys->group + j);
    // The parameters of the hit mesh's BSDF.
    // Lanes all on one mesh (the usual vector) broadcast its BSDF's parameters.
    // Other vectors read the mesh's BSDF and its parameters by lane (kernels/index_column-inl.h).
    // Lanes of a dense block that are not live (kernels/classify_hits.h) may lie past the
    // queue's entries: their mesh is the first live lane's, so every index read below is in
    // range (their results are never stored).
    auto live = [&](auto v) {
      if (a.allLive) return v;
      return hn::IfThenElse(a.live, v, hn::Set(di, hn::ExtractLane(v, hn::FindKnownFirstTrue(di, a.live))));
    };
    const auto geom = live(hn::BitCast(di, Fetch(du, a, q.geomId.data())));
    const bool oneMesh = hn::AllTrue(di, hn::Eq(geom, hn::Set(di, hn::GetLane(geom))));
    const int32_t bsdf0 = int32_t(meshBsdf[uint32_t(hn::GetLane(geom))]);
    const auto bsdf = oneMesh ? hn::Set(di, bsdf0) : hn::BitCast(di, meshBsdf.At(geom));
    auto param = [&](const Params& column) { return oneMesh ? hn::Set(d, column[size_t(bsdf0)]) : column.At(bsdf); };
    if (colour) {
      hn::Store(param(colR), d, b->colR + j);
      hn::Store(param(colG), d, b->colG + j);
      hn::Store(param(colB), d, b->colB + j);
    }
    if (rough) hn::Store(param(alpha), d, b->alpha + j);
    if (ior) {
      hn::Store(param(intIOR), d, b->intIOR + j);
      hn::Store(param(extIOR), d, b->extIOR + j);
    }
    const V nx = Fetch(d, a, q.nsX.data()), ny = Fetch(d, a, q.nsY.data()),
            nz = Fetch(d, a, q.nsZ.data());
    V s[3], t[3];
    FrameLanes(d, nx, ny, nz, s, t);
    const V vx = hn::Neg(Fetch(d, a, q.dirX.data())), vy = hn::Neg(Fetch(d, a, q.dirY.data())),
            vz = hn::Neg(Fetch(d, a, q.dirZ.data()));
    hn::Store(Dot3(vx, vy, vz, s[0], s[1], s[2]), d, b->wix + j);
    hn::Store(Dot3(vx, vy, vz, t[0], t[1], t[2]), d, b->wiy + j);
    hn::Store(Dot3(vx, vy, vz, nx, ny, nz), d, b->wiz + j);
    if (shadows) {
      const V lx = Fetch(d, a, shadows->dirX.data()), ly = Fetch(d, a, shadows->dirY.data()),
              lz = Fetch(d, a, shadows->dirZ.data());
      hn::Store(Dot3(lx, ly, lz, s[0], s[1], s[2]), d, b->wlx + j);
      hn::Store(Dot3(lx, ly, lz, t[0], t[1], t[2]), d, b->wly + j);
      hn::Store(Dot3(lx, ly, lz, nx, ny, nz), d, b->wlz + j);
    } else {
      hn::Store(hn::Zero(d), d, b->wlx + j);
      hn::Store(hn::Zero(d), d, b->wly + j);
      hn::Store(hn::Set(d, 1.0f), d, b->wlz + j);
    }
  }
}

void BsdfScatterLanesImpl(const uint32_t* entries, size_t n, const PathMode& mode, const float* u3,
                          const BsdfLaneBuffers& b, RayQueue* q, ShadowQueue* sh) {
  const hn::ScalableTag<float> d;
  const hn::RebindToSigned<decltype(d)> di;
  const hn::RebindToUnsigned<decltype(d)> du;
  using V = hn::Vec<decltype(d)>;
  const size_t N = hn::Lanes(d);
  const size_t capacity = sh ? std::min(q->orgX.Capacity(), sh->orgX.Capacity()) : q->orgX.Capacity();
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f), inf = hn::Set(d, HUGE_VALF);
  auto finite = [&](V r, V g, V bl) {
    return hn::And(hn::And(hn::Lt(hn::Abs(r), inf), hn::Lt(hn::Abs(g), inf)), hn::Lt(hn::Abs(bl), inf));
  };
  auto black = [&](V r, V g, V bl) { return hn::And(hn::And(hn::Eq(r, zero), hn::Eq(g, zero)), hn::Eq(bl, zero)); };
  for (size_t j = 0; j < n; j += N) {
    const EntryAccess<decltype(di)> a(di, entries, j, capacity);
    const V betaR = Fetch(d, a, q->betaR.data()), betaG = Fetch(d, a, q->betaG.data()),
            betaB = Fetch(d, a, q->betaB.data());
    // The light sample: beta f contrib |cos| w, where w is the MIS weight (1 for point lights).
    if (sh) {
      const auto active = hn::Le(Fetch(d, a, sh->tnear.data()), Fetch(d, a, sh->tfar.data()));
      const V pdfLight = Fetch(d, a, sh->lightPdf.data());
      const V bsdfPdf = hn::Load(d, b.pdfLight + j);
      V w = one;
      if (mode.misNextEvent)
        w = hn::IfThenElse(hn::Gt(pdfLight, zero), hn::Div(pdfLight, hn::Add(pdfLight, bsdfPdf)), one);
      const V k = hn::Mul(hn::Abs(hn::Load(d, b.wlz + j)), w);
      const V oldR = Fetch(d, a, sh->contribR.data()), oldG = Fetch(d, a, sh->contribG.data()),
              oldB = Fetch(d, a, sh->contribB.data());
      const V cr = hn::Mul(hn::Mul(hn::Mul(betaR, hn::Load(d, b.fR + j)), oldR), k);
      const V cg = hn::Mul(hn::Mul(hn::Mul(betaG, hn::Load(d, b.fG + j)), oldG), k);
      const V cb = hn::Mul(hn::Mul(hn::Mul(betaB, hn::Load(d, b.fB + j)), oldB), k);
      const auto bad = hn::And(active, hn::Or(black(cr, cg, cb), hn::Not(finite(cr, cg, cb))));
      const auto good = hn::AndNot(bad, active);
      // Active and useless: deactivated; inactive: written back unchanged.
      Put(d, a, hn::IfThenElse(good, cr, hn::IfThenElse(active, zero, oldR)), sh->contribR.data());
      Put(d, a, hn::IfThenElse(good, cg, hn::IfThenElse(active, zero, oldG)), sh->contribG.data());
      Put(d, a, hn::IfThenElse(good, cb, hn::IfThenElse(active, zero, oldB)), sh->contribB.data());
      if (!hn::AllFalse(d, bad)) {
        Put(d, a, hn::IfThenElse(bad, zero, Fetch(d, a, sh->tnear.data())), sh->tnear.data());
        Put(d, a, hn::IfThenElse(bad, hn::Set(d, -1.0f), Fetch(d, a, sh->tfar.data())),
            sh->tfar.data());
        Put(d, a, hn::IfThenElseZero(hn::Not(bad), pdfLight), sh->lightPdf.data());
      }
    }
    // The continuation, or the end of the path.
    const auto delta = hn::Ne(hn::Load(d, b.delta + j), zero);
    auto go = mode.continueNonDelta ? hn::Eq(zero, zero) : hn::Ne(zero, zero);
    V scale = one;
    if (mode.deltaContinueProbability < 1.0f) {
      const auto take = hn::Lt(hn::Load(d, u3 + j), hn::Set(d, mode.deltaContinueProbability));
      go = hn::Or(hn::And(delta, take), hn::AndNot(delta, go));
      scale = hn::IfThenElse(delta, hn::Set(d, 1.0f / mode.deltaContinueProbability), one);
    } else {
      go = hn::Or(go, delta);
    }
    const V wr = hn::Mul(hn::Load(d, b.wR + j), scale), wg = hn::Mul(hn::Load(d, b.wG + j), scale),
            wb = hn::Mul(hn::Load(d, b.wB + j), scale);
    // A path whose throughput becomes exactly zero (a red wall after a green one) ends here: all
    // it could add later is zero, so tracing it on would only cost rays.
    const V nbR = hn::Mul(betaR, wr), nbG = hn::Mul(betaG, wg), nbB = hn::Mul(betaB, wb);
    const auto cont = hn::AndNot(hn::Or(black(nbR, nbG, nbB), hn::Not(finite(wr, wg, wb))), go);
    // The world direction: ToWorld(wo) normalised (s x + t y) + n z, times 1 / length.
    const V nx = Fetch(d, a, q->nsX.data()), ny = Fetch(d, a, q->nsY.data()),
            nz = Fetch(d, a, q->nsZ.data());
    V s[3], t[3];
    FrameLanes(d, nx, ny, nz, s, t);
    const V ox = hn::Load(d, b.wox + j), oy = hn::Load(d, b.woy + j), oz = hn::Load(d, b.woz + j);
    const V wxw = hn::Add(hn::Add(hn::Mul(s[0], ox), hn::Mul(t[0], oy)), hn::Mul(nx, oz));
    const V wyw = hn::Add(hn::Add(hn::Mul(s[1], ox), hn::Mul(t[1], oy)), hn::Mul(ny, oz));
    const V wzw = hn::Add(hn::Add(hn::Mul(s[2], ox), hn::Mul(t[2], oy)), hn::Mul(nz, oz));
    const V inv = hn::Div(one, hn::Sqrt(Dot3(wxw, wyw, wzw, wxw, wyw, wzw)));
    const V dx = hn::Mul(wxw, inv), dy = hn::Mul(wyw, inv), dz = hn::Mul(wzw, inv);
    const V px = Fetch(d, a, q->orgX.data()), py = Fetch(d, a, q->orgY.data()),
            pz = Fetch(d, a, q->orgZ.data());
    V rx, ry, rz;
    OffsetRayOriginLanes(d, px, py, pz, Fetch(d, a, q->ngX.data()), Fetch(d, a, q->ngY.data()),
                         Fetch(d, a, q->ngZ.data()), Fetch(d, a, q->pError.data()), dx, dy,
                         dz, rx, ry, rz);
    // An ended path gets tfar -1, which continue-paths drops it by; nothing reads its other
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
    Put(d, a, hn::Mul(Fetch(d, a, q->eta.data()), hn::Load(d, b.eta + j)), q->eta.data());
    Put(d, a, hn::Load(d, b.pdf + j), q->prevPdf.data());
    Put(du, a, hn::IfThenElse(hn::RebindMask(du, delta), hn::Set(du, kPrevDelta), hn::Zero(du)), q->prevFlags.data());
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace wf {
HWY_EXPORT(BsdfGatherLanesImpl);
HWY_EXPORT(BsdfScatterLanesImpl);

void BsdfGatherLanes(BsdfType type, const uint32_t* entries, size_t n, const SceneTables& t, const RayQueue& q,
                     const ShadowQueue* shadows, BsdfLaneBuffers* b, BsdfRngKeys* keys) {
  HWY_DYNAMIC_DISPATCH(BsdfGatherLanesImpl)(type, entries, n, t, q, shadows, b, keys);
}
void BsdfScatterLanes(const uint32_t* entries, size_t n, const PathMode& mode, const float* u3,
                      const BsdfLaneBuffers& b, RayQueue* q, ShadowQueue* shadows) {
  HWY_DYNAMIC_DISPATCH(BsdfScatterLanesImpl)(entries, n, mode, u3, b, q, shadows);
}
}  // namespace wf
#endif  // HWY_ONCE
