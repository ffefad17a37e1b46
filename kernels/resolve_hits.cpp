// Stage resolve-hits (kernels/resolve_hits.h): the per-target body on SIMD lanes (Highway's
// skeleton pattern), then the stage's parallel loop over chunks.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/resolve_hits.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include <vector>

#include "hwy/highway.h"
#include "kernels/index_column-inl.h"
#include "kernels/record_columns-inl.h"
#include "kernels/resolve_hits.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Each lane's triangle: vertices p[0..8] and, where *withNormals (set here), vertex normals
// n[0..8]; lanes outside `live` read record 0 (their results are not stored).
template <class D, class V = hn::Vec<D>>
HWY_INLINE void FetchTriangles(D d, const TriangleRecords& t, const IndexColumn<hn::RebindToUnsigned<D>>& first,
                               const IndexColumn<hn::RebindToUnsigned<D>>& stride, const RayQueue& q, size_t i,
                               hn::Mask<D> live, V* p, V* n, hn::Mask<D>* withNormals) {
  const hn::RebindToUnsigned<D> du;
  const auto liveU = hn::RebindMask(du, live);
  const auto g = hn::BitCast(hn::RebindToSigned<D>(), hn::IfThenElseZero(liveU, hn::LoadU(du, q.geomId.data() + i)));
  const auto strides = stride.At(g);
  const auto offset =
      hn::IfThenElseZero(liveU, hn::Add(first.At(g), hn::Mul(hn::LoadU(du, q.primId.data() + i), strides)));
  *withNormals = hn::RebindMask(d, hn::And(liveU, hn::Eq(strides, hn::Set(du, 18u))));
  const bool anyNormals = !hn::AllFalse(d, *withNormals);
  const float* records = t.floats.data();
  // Every live lane on one triangle (camera rays across a floor or a wall, mostly): its record
  // broadcast, instead of a load per lane and a transpose.
  if (!hn::AllFalse(du, liveU)) {
    const uint32_t o = hn::ExtractLane(offset, hn::FindKnownFirstTrue(du, liveU));
    if (hn::AllTrue(du, hn::Or(hn::Not(liveU), hn::Eq(offset, hn::Set(du, o))))) {
      for (int k = 0; k < 9; ++k) p[k] = hn::Set(d, records[o + uint32_t(k)]);
      if (anyNormals)
        for (int k = 0; k < 9; ++k) n[k] = hn::Set(d, records[o + 9 + uint32_t(k)]);
      return;
    }
  }
#if HWY_TARGET <= HWY_AVX3
  if constexpr (hn::MaxLanes(d) == 16) {
    V column[16];
    RecordColumns16(records, offset, column);
    for (int k = 0; k < 9; ++k) p[k] = column[k];
    if (anyNormals) {
      for (int k = 0; k < 7; ++k) n[k] = column[9 + k];
      // The last two normal floats, gathered for the lanes with normals only (usually few:
      // small lights on large walls).
      const __mmask16 m = withNormals->raw;
      const __m512i o = hn::BitCast(hn::RebindToSigned<D>(), offset).raw;
      n[7] = V{_mm512_mask_i32gather_ps(_mm512_setzero_ps(), m, o, records + 16, 4)};
      n[8] = V{_mm512_mask_i32gather_ps(_mm512_setzero_ps(), m, o, records + 17, 4)};
    }
    return;
  }
#endif
  constexpr size_t kMax = hn::MaxLanes(d);
  const size_t N = hn::Lanes(d);
  HWY_ALIGN uint32_t at[kMax];
  HWY_ALIGN float lanes[18][kMax];
  hn::Store(offset, du, at);
  const size_t floats = anyNormals ? 18 : 9;  // lanes without normals read the next record: unused
  for (size_t l = 0; l < N; ++l)
    for (size_t k = 0; k < floats; ++k) lanes[k][l] = records[at[l] + k];
  for (int k = 0; k < 9; ++k) p[k] = hn::Load(d, lanes[k]);
  if (anyNormals)
    for (int k = 0; k < 9; ++k) n[k] = hn::Load(d, lanes[9 + k]);
}

void ResolveLanesImpl(const TriangleRecords& triangles, const std::vector<uint32_t>& skip, size_t begin, size_t end,
                      RayQueue* q) {
  const hn::ScalableTag<float> d;
  const hn::RebindToUnsigned<decltype(d)> du;
  using V = hn::Vec<decltype(d)>;
  const size_t N = hn::Lanes(d);
  constexpr float kU = 0x1p-24f;
  constexpr float kGamma7 = 7 * kU / (1 - 7 * kU);
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f), g7 = hn::Set(d, kGamma7), inf = hn::Set(d, HUGE_VALF);
  // Each mesh's first record and stride (kernels/index_column-inl.h).
  const IndexColumn<hn::RebindToUnsigned<hn::ScalableTag<float>>> first(triangles.first), stride(triangles.stride);
  const IndexColumn<decltype(du)> skipped(skip);
  const bool anySkipped = !skip.empty();
  for (size_t i = begin; i < end; i += N) {
    // Misses (plans without compact-hits have them) keep their columns untouched.
    auto hit = hn::And(hn::FirstN(d, end - i),
                       hn::RebindMask(d, hn::Ne(hn::LoadU(du, q->geomId.data() + i), hn::Set(du, 0xFFFFFFFFu))));
    if (anySkipped) {  // scenes with spheres only: their hits are resolve-sphere-hits'
      const auto g = hn::BitCast(hn::RebindToSigned<decltype(d)>(),
                                 hn::IfThenElseZero(hn::RebindMask(du, hit), hn::LoadU(du, q->geomId.data() + i)));
      hit = hn::And(hit, hn::RebindMask(d, hn::Eq(skipped.At(g), hn::Zero(du))));
    }
    V p[9], m[9];
    hn::Mask<decltype(d)> withNormals;
    FetchTriangles(d, triangles, first, stride, *q, i, hit, p, m, &withNormals);
    // Embree's barycentrics: p = (1 - u - v) p0 + u p1 + v p2.
    const V b1 = hn::LoadU(d, q->u.data() + i), b2 = hn::LoadU(d, q->v.data() + i);
    const V b0 = hn::Sub(hn::Sub(one, b1), b2);
    auto interp = [&](V a, V c, V e) { return hn::Add(hn::Add(hn::Mul(a, b0), hn::Mul(c, b1)), hn::Mul(e, b2)); };
    const V px = interp(p[0], p[3], p[6]), py = interp(p[1], p[4], p[7]), pz = interp(p[2], p[5], p[8]);
    // Unit geometric normal; degenerate triangles get the ray's reverse.
    const V e1x = hn::Sub(p[3], p[0]), e1y = hn::Sub(p[4], p[1]), e1z = hn::Sub(p[5], p[2]);
    const V e2x = hn::Sub(p[6], p[0]), e2y = hn::Sub(p[7], p[1]), e2z = hn::Sub(p[8], p[2]);
    V nx = hn::Sub(hn::Mul(e1y, e2z), hn::Mul(e1z, e2y));
    V ny = hn::Sub(hn::Mul(e1z, e2x), hn::Mul(e1x, e2z));
    V nz = hn::Sub(hn::Mul(e1x, e2y), hn::Mul(e1y, e2x));
    const V len = hn::Sqrt(hn::Add(hn::Add(hn::Mul(nx, nx), hn::Mul(ny, ny)), hn::Mul(nz, nz)));
    const auto ok = hn::Gt(len, zero);
    const V inv = hn::Div(one, len);
    nx = hn::IfThenElse(ok, hn::Mul(nx, inv), hn::Neg(hn::LoadU(d, q->dirX.data() + i)));
    ny = hn::IfThenElse(ok, hn::Mul(ny, inv), hn::Neg(hn::LoadU(d, q->dirY.data() + i)));
    nz = hn::IfThenElse(ok, hn::Mul(nz, inv), hn::Neg(hn::LoadU(d, q->dirZ.data() + i)));
    // Shading normal: interpolated vertex normals where usable, else the geometric normal.
    V sx = nx, sy = ny, sz = nz;
    if (!hn::AllFalse(d, withNormals)) {
      const V ix = interp(m[0], m[3], m[6]), iy = interp(m[1], m[4], m[7]), iz = interp(m[2], m[5], m[8]);
      const V l = hn::Sqrt(hn::Add(hn::Add(hn::Mul(ix, ix), hn::Mul(iy, iy)), hn::Mul(iz, iz)));
      const auto use = hn::And(withNormals, hn::And(hn::Gt(l, zero), hn::Lt(l, inf)));
      const V il = hn::Div(one, l);
      sx = hn::IfThenElse(use, hn::Mul(ix, il), sx);
      sy = hn::IfThenElse(use, hn::Mul(iy, il), sy);
      sz = hn::IfThenElse(use, hn::Mul(iz, il), sz);
    }
    // HitPointError: 2 |n|.(gamma7 sum |b_i p_i|) + gamma7 x the triangle's extent.
    auto err = [&](V a, V c, V e) {
      return hn::Mul(hn::Add(hn::Add(hn::Abs(hn::Mul(a, b0)), hn::Abs(hn::Mul(c, b1))), hn::Abs(hn::Mul(e, b2))), g7);
    };
    const V ex = err(p[0], p[3], p[6]), ey = err(p[1], p[4], p[7]), ez = err(p[2], p[5], p[8]);
    const V dot = hn::Add(hn::Add(hn::Mul(hn::Abs(nx), ex), hn::Mul(hn::Abs(ny), ey)), hn::Mul(hn::Abs(nz), ez));
    const V extent = hn::Max(hn::Max(hn::Max(hn::Abs(e1x), hn::Abs(e1y)), hn::Max(hn::Abs(e1z), hn::Abs(e2x))),
                             hn::Max(hn::Abs(e2y), hn::Abs(e2z)));
    const V pError = hn::Add(hn::Mul(hn::Set(d, 2.0f), dot), hn::Mul(g7, extent));
    const bool all = hn::AllTrue(d, hit);
    auto put = [&](V v, float* col) {
      hn::StoreU(all ? v : hn::IfThenElse(hit, v, hn::LoadU(d, col + i)), d, col + i);
    };
    put(px, q->orgX.data());
    put(py, q->orgY.data());
    put(pz, q->orgZ.data());
    put(nx, q->ngX.data());
    put(ny, q->ngY.data());
    put(nz, q->ngZ.data());
    put(sx, q->nsX.data());
    put(sy, q->nsY.data());
    put(sz, q->nsZ.data());
    put(pError, q->pError.data());
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "core/parallel.h"

namespace wf {
HWY_EXPORT(ResolveLanesImpl);

void ResolveHits(const SceneTables& tables, RayQueue* q) {
  constexpr size_t kResolveChunk = 256;  // entries per task of the parallel loop
  ParallelChunks(q->size, kResolveChunk, [&](size_t b, size_t e) {
    HWY_DYNAMIC_DISPATCH(ResolveLanesImpl)(tables.triangles, tables.spheres.isSphere, b, e, q);
    if (tables.fixedRayOffset > 0)
      for (size_t i = b; i < e; ++i) q->pError[i] = tables.fixedRayOffset;
  });
}
}  // namespace wf
#endif  // HWY_ONCE
