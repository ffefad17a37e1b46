// The scalar texture API: core/texture-inl.h on one lane of the static target (as core/bsdf.cpp).

#include "core/texture.h"

#include <hwy/highway.h>

#include "core/one_lane.h"
#include "core/texture-inl.h"

namespace wf {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
namespace wn = wf::HWY_NAMESPACE;
using namespace one_lane;  // D1, V1, Lane, Get

using DI1 = hn::RebindToSigned<D1>;
hn::Vec<DI1> Index(uint32_t i) { return hn::Set(DI1(), int32_t(i)); }
Color3 ToColour(const wn::ColourLanes<D1>& c) { return {Get(c.r), Get(c.g), Get(c.b)}; }

}  // namespace

Color3 LookupTexture(const TextureTable& table, uint32_t texture, float u, float v) {
  return ToColour(wn::TextureLanes(D1(), table, Index(texture), Lane(u), Lane(v)));
}

Vec2 SurfaceUv(const TextureTable& table, uint32_t geom, uint32_t prim, float b1, float b2) {
  V1 u, v;
  wn::SurfaceUvLanes(D1(), table, Index(geom), Index(prim), Lane(b1), Lane(b2), &u, &v);
  return {Get(u), Get(v)};
}

Color3 SurfaceColour(const TextureTable& table, uint32_t geom, uint32_t prim, float b1, float b2) {
  return ToColour(wn::SurfaceColourLanes(D1(), table, Index(geom), Index(prim), Lane(b1), Lane(b2)));
}

}  // namespace wf
