#pragma once
// Textures as kernels read them: flat per-texture and per-mesh columns (TextureTable), and the
// scalar lookups, which run the SIMD code of core/texture-inl.h on one lane (as core/bsdf.h).
//
// A texture maps a surface's uv to texture coordinates (s, t) = (u / scale.x - offset.x,
// v / scale.y - offset.y) (scene/texture_desc.h). A checkerboard gives value1 where
// floor(s) + floor(t) is even, value2 where it is odd. A bitmap repeats its image over every
// unit square of (s, t), texel (x, y) centred at s = (x + 0.5) / W, t = 1 - (y + 0.5) / H (row
// 0 is the top, v = 1), and interpolates the four texels around (s, t) bilinearly, wrapping
// around at the image's edges.

#include <cstdint>
#include <vector>

#include "core/vec.h"

namespace wf {

/// TextureTable::kind values.
inline constexpr uint32_t kTextureCheckerboard = 0, kTextureBitmap = 1;

/// Every texture of a scene and each mesh's uv source, as columns for gathers on lanes.
struct TextureTable {
  static constexpr uint32_t kNone = 0xFFFFFFFFu;
  // Per texture (index as SceneDesc::textures).
  std::vector<uint32_t> kind;
  std::vector<float> scaleU, scaleV, offsetU, offsetV;
  std::vector<float> value1[3], value2[3];  ///< checkerboard
  /// Bitmap: size and first texel in `texels`; other kinds have a 1 x 1 image at texel 0, so
  /// that a lane of any texture may run the bitmap lookup.
  std::vector<uint32_t> width, height, first;
  std::vector<float> texels[3];  ///< linear R, G, B planes, rows top to bottom
  // Per mesh (geomID).
  std::vector<uint32_t> meshTexture;  ///< texture of the mesh's BSDF's colour, or kNone
  std::vector<float> meshColour[3];   ///< the BSDF's constant colour (meshes with kNone)
  /// uv source: 1 when the hit's own u, v are the uv (analytic spheres); else triangle
  /// records of 6 floats (u0 v0 u1 v1 u2 v2) from uvFirst with uvStride 6, or the zero
  /// record (uvStride 0) for meshes without uv.
  std::vector<uint32_t> meshUvFromHit, uvFirst, uvStride;
  std::vector<float> uvRecords;  ///< starts with the zero record
};

/// The texture's value at surface uv (u, v).
Color3 LookupTexture(const TextureTable& table, uint32_t texture, float u, float v);

/// The uv of a hit on mesh `geom`, triangle `prim`, at Embree's barycentrics (b1, b2): the
/// interpolated vertex uv, or (b1, b2) themselves where the mesh's hits carry their uv
/// (spheres: kernels/sphere_lanes.h writes the sphere's uv there).
Vec2 SurfaceUv(const TextureTable& table, uint32_t geom, uint32_t prim, float b1, float b2);

/// The colour a BSDF on mesh `geom` reads at that hit: its texture's value at SurfaceUv, or
/// its constant colour when it has no texture.
Color3 SurfaceColour(const TextureTable& table, uint32_t geom, uint32_t prim, float b1, float b2);

}  // namespace wf
