// Per-target bodies of ResolveLanes (Highway's skeleton pattern).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/resolve_lanes.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "kernels/resolve_lanes.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void ResolveLanesImpl(const ResolveLaneBuffers& b, size_t n, size_t base, RayQueue* q) {
  const hn::ScalableTag<float> d;
  const hn::RebindToUnsigned<decltype(d)> du;
  using V = hn::Vec<decltype(d)>;
  const size_t N = hn::Lanes(d);
  constexpr float kU = 0x1p-24f;
  constexpr float kGamma7 = 7 * kU / (1 - 7 * kU);
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f), g7 = hn::Set(d, kGamma7), inf = hn::Set(d, HUGE_VALF);
  for (size_t j = 0; j < n; j += N) {
    const size_t i = base + j;
    V p[9];
    for (int k = 0; k < 9; ++k) p[k] = hn::Load(d, b.p[k] + j);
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
    const auto withNormals = hn::RebindMask(d, hn::Ne(hn::Load(du, b.hasNormals + j), hn::Zero(du)));
    if (!hn::AllFalse(d, withNormals)) {
      V m[9];
      for (int k = 0; k < 9; ++k) m[k] = hn::Load(d, b.n[k] + j);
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
    // Misses (plans without compact-hits have them) keep their columns untouched.
    const auto hit = hn::RebindMask(d, hn::Ne(hn::LoadU(du, q->geomId.data() + i), hn::Set(du, 0xFFFFFFFFu)));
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
namespace wf {
HWY_EXPORT(ResolveLanesImpl);
void ResolveLanes(const ResolveLaneBuffers& b, size_t n, size_t base, RayQueue* q) {
  HWY_DYNAMIC_DISPATCH(ResolveLanesImpl)(b, n, base, q);
}
}  // namespace wf
#endif  // HWY_ONCE
