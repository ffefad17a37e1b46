// Texture lookups on lanes (Highway -inl.h, per-target include guard), over any descriptor D:
// the texture-lookup stage runs them on full vectors, core/texture.cpp on one lane. Every
// lane reads the table by gathers with indices that are in range for any lane's inputs
// (NaN and huge uv included), so masked-off lanes need no special care.
#if defined(WF_CORE_TEXTURE_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef WF_CORE_TEXTURE_INL_H_
#undef WF_CORE_TEXTURE_INL_H_
#else
#define WF_CORE_TEXTURE_INL_H_
#endif

#include "core/texture.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// RGB on lanes.
template <class D>
struct ColourLanes {
  hn::Vec<D> r, g, b;
};

template <class D, class VI>
HWY_INLINE hn::Vec<D> GatherF(D d, const std::vector<float>& column, VI index) {
  return hn::GatherIndex(d, column.data(), index);
}
template <class D, class VI>
HWY_INLINE VI GatherU(D d, const std::vector<uint32_t>& column, VI index) {
  const hn::RebindToSigned<D> di;
  return hn::BitCast(di, hn::GatherIndex(hn::RebindToUnsigned<D>(), column.data(), index));
}

/// floor(x) as int32 where |floor(x)| < 2^24; beyond it (and for NaN) an even number, which
/// keeps the checkerboard's parity (every float beyond 2^24 is even).
template <class D, class V = hn::Vec<D>>
HWY_INLINE hn::Vec<hn::RebindToSigned<D>> FloorToInt(D d, V x) {
  const V big = hn::Set(d, 16777216.0f);
  const V f = hn::Floor(x);
  const V clamped = hn::IfThenElse(hn::Lt(hn::Abs(f), big), f, hn::Zero(d));  // NaN -> 0 too
  return hn::ConvertTo(hn::RebindToSigned<D>(), clamped);
}

/// Wraps x into [0, 1] (1 only by rounding of a tiny negative x); NaN and infinities give 0.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V WrapUnit(D d, V x) {
  const V w = hn::Sub(x, hn::Floor(x));
  return hn::IfThenElse(hn::And(hn::Ge(w, hn::Zero(d)), hn::Le(w, hn::Set(d, 1.0f))), w, hn::Zero(d));
}

/// The checkerboard texture `tex` (valid indices) at texture coordinates (s, t).
template <class D, class V = hn::Vec<D>, class VI = hn::Vec<hn::RebindToSigned<D>>>
HWY_INLINE ColourLanes<D> CheckerboardLanes(D d, const TextureTable& t, VI tex, V s, V tt) {
  const hn::RebindToSigned<D> di;
  const VI sum = hn::Add(FloorToInt(d, s), FloorToInt(d, tt));
  const auto odd = hn::RebindMask(d, hn::Ne(hn::And(sum, hn::Set(di, 1)), hn::Zero(di)));
  ColourLanes<D> c;
  c.r = hn::IfThenElse(odd, GatherF(d, t.value2[0], tex), GatherF(d, t.value1[0], tex));
  c.g = hn::IfThenElse(odd, GatherF(d, t.value2[1], tex), GatherF(d, t.value1[1], tex));
  c.b = hn::IfThenElse(odd, GatherF(d, t.value2[2], tex), GatherF(d, t.value1[2], tex));
  return c;
}

/// The bitmap texture `tex` (valid indices) at texture coordinates (s, t): bilinear, wrapped.
template <class D, class V = hn::Vec<D>, class VI = hn::Vec<hn::RebindToSigned<D>>>
HWY_INLINE ColourLanes<D> BitmapLanes(D d, const TextureTable& t, VI tex, V s, V tt) {
  const hn::RebindToSigned<D> di;
  const VI w = GatherU(d, t.width, tex), h = GatherU(d, t.height, tex), first = GatherU(d, t.first, tex);
  const V one = hn::Set(d, 1.0f), half = hn::Set(d, 0.5f);
  // Continuous texel coordinates, texel centres at integers: x in [-0.5, W - 0.5].
  const V x = hn::Sub(hn::Mul(WrapUnit(d, s), hn::ConvertTo(d, w)), half);
  const V y = hn::Sub(hn::Mul(hn::Sub(one, WrapUnit(d, tt)), hn::ConvertTo(d, h)), half);
  const V x0 = hn::Floor(x), y0 = hn::Floor(y);
  const V fx = hn::Sub(x, x0), fy = hn::Sub(y, y0);
  // Texel columns and rows x0, x0 + 1 in [-1, W]: -1 wraps to W - 1, W to 0.
  const VI ix0 = hn::ConvertTo(di, x0), iy0 = hn::ConvertTo(di, y0);
  const VI zero = hn::Zero(di), unit = hn::Set(di, 1);
  const VI cx0 = hn::IfThenElse(hn::Lt(ix0, zero), hn::Sub(w, unit), ix0);
  const VI cy0 = hn::IfThenElse(hn::Lt(iy0, zero), hn::Sub(h, unit), iy0);
  const VI ix1 = hn::Add(ix0, unit), iy1 = hn::Add(iy0, unit);
  const VI cx1 = hn::IfThenElse(hn::Lt(ix1, w), ix1, zero), cy1 = hn::IfThenElse(hn::Lt(iy1, h), iy1, zero);
  const VI row0 = hn::Add(first, hn::Mul(cy0, w)), row1 = hn::Add(first, hn::Mul(cy1, w));
  const VI i00 = hn::Add(row0, cx0), i10 = hn::Add(row0, cx1), i01 = hn::Add(row1, cx0), i11 = hn::Add(row1, cx1);
  const V gx = hn::Sub(one, fx), gy = hn::Sub(one, fy);
  auto blend = [&](const std::vector<float>& plane) {
    const V top = hn::Add(hn::Mul(gx, GatherF(d, plane, i00)), hn::Mul(fx, GatherF(d, plane, i10)));
    const V bottom = hn::Add(hn::Mul(gx, GatherF(d, plane, i01)), hn::Mul(fx, GatherF(d, plane, i11)));
    return hn::Add(hn::Mul(gy, top), hn::Mul(fy, bottom));
  };
  return {blend(t.texels[0]), blend(t.texels[1]), blend(t.texels[2])};
}

/// Texture `tex` (valid indices) at surface uv; a kind no lane has is not looked up.
template <class D, class V = hn::Vec<D>, class VI = hn::Vec<hn::RebindToSigned<D>>>
HWY_INLINE ColourLanes<D> TextureLanes(D d, const TextureTable& t, VI tex, V u, V v) {
  const hn::RebindToSigned<D> di;
  const V s = hn::Sub(hn::Div(u, GatherF(d, t.scaleU, tex)), GatherF(d, t.offsetU, tex));
  const V tt = hn::Sub(hn::Div(v, GatherF(d, t.scaleV, tex)), GatherF(d, t.offsetV, tex));
  const auto bitmap = hn::RebindMask(d, hn::Eq(GatherU(d, t.kind, tex), hn::Set(di, int32_t(kTextureBitmap))));
  if (hn::AllFalse(d, bitmap)) return CheckerboardLanes(d, t, tex, s, tt);
  if (hn::AllTrue(d, bitmap)) return BitmapLanes(d, t, tex, s, tt);
  const ColourLanes<D> a = CheckerboardLanes(d, t, tex, s, tt), b = BitmapLanes(d, t, tex, s, tt);
  return {hn::IfThenElse(bitmap, b.r, a.r), hn::IfThenElse(bitmap, b.g, a.g), hn::IfThenElse(bitmap, b.b, a.b)};
}

/// The uv of hits on meshes `geom`, primitives `prim` (valid indices), barycentrics (b1, b2).
template <class D, class V = hn::Vec<D>, class VI = hn::Vec<hn::RebindToSigned<D>>>
HWY_INLINE void SurfaceUvLanes(D d, const TextureTable& t, VI geom, VI prim, V b1, V b2, V* u, V* v) {
  const hn::RebindToSigned<D> di;
  const VI base = hn::Add(GatherU(d, t.uvFirst, geom), hn::Mul(prim, GatherU(d, t.uvStride, geom)));
  const V b0 = hn::Sub(hn::Sub(hn::Set(d, 1.0f), b1), b2);
  auto at = [&](int k) { return GatherF(d, t.uvRecords, hn::Add(base, hn::Set(di, k))); };
  const V iu = hn::Add(hn::Add(hn::Mul(b0, at(0)), hn::Mul(b1, at(2))), hn::Mul(b2, at(4)));
  const V iv = hn::Add(hn::Add(hn::Mul(b0, at(1)), hn::Mul(b1, at(3))), hn::Mul(b2, at(5)));
  const auto fromHit = hn::RebindMask(d, hn::Ne(GatherU(d, t.meshUvFromHit, geom), hn::Zero(di)));
  *u = hn::IfThenElse(fromHit, b1, iu);
  *v = hn::IfThenElse(fromHit, b2, iv);
}

/// The colour BSDFs on meshes `geom` read at those hits (SurfaceColour on lanes).
template <class D, class V = hn::Vec<D>, class VI = hn::Vec<hn::RebindToSigned<D>>>
HWY_INLINE ColourLanes<D> SurfaceColourLanes(D d, const TextureTable& t, VI geom, VI prim, V b1, V b2) {
  const hn::RebindToSigned<D> di;
  const ColourLanes<D> constant{GatherF(d, t.meshColour[0], geom), GatherF(d, t.meshColour[1], geom),
                                GatherF(d, t.meshColour[2], geom)};
  const VI tex = GatherU(d, t.meshTexture, geom);
  const auto none = hn::RebindMask(d, hn::Eq(tex, hn::Set(di, int32_t(TextureTable::kNone))));
  if (hn::AllTrue(d, none)) return constant;
  V u, v;
  SurfaceUvLanes(d, t, geom, prim, b1, b2, &u, &v);
  const ColourLanes<D> c = TextureLanes(d, t, hn::IfThenElse(hn::RebindMask(di, none), hn::Zero(di), tex), u, v);
  return {hn::IfThenElse(none, constant.r, c.r), hn::IfThenElse(none, constant.g, c.g),
          hn::IfThenElse(none, constant.b, c.b)};
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#endif  // WF_CORE_TEXTURE_INL_H_
