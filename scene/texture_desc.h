#pragma once
// Textures (<texture type="..." name="albedo"> inside a <bsdf>): what a BSDF's colour slot
// (diffuse albedo, microfacet kd) reads instead of a constant. The lookup maths is in
// core/texture-inl.h; the tables kernels read in core/texture.h.

#include <cstdint>
#include <string>
#include <vector>

#include "core/source_location.h"
#include "core/vec.h"

namespace wf {

/// The texture kinds: the ETH edition's checkerboard (`checkerboard_color`,
/// `checkerboard_float`) and an image (`bitmap`).
enum class TextureType : uint8_t { kCheckerboard, kBitmap };

/// One texture. Both kinds map a surface's uv to texture coordinates the same way,
///   s = u / scale.x - offset.x,  t = v / scale.y - offset.y,
/// which is the ETH checkerboard's (scale, delta) and the bitmap's (uvScale, uvOffset).
struct TextureDesc {
  TextureType type = TextureType::kCheckerboard;
  std::string plugin;     ///< the type as written ("checkerboard_color", ...)
  Vec2 scale{1.0f, 1.0f};
  Vec2 offset{0.0f, 0.0f};
  /// Checkerboard: cell (floor s, floor t); value1 where their sum is even, value2 where odd.
  Color3 value1{0.0f}, value2{1.0f};
  /// Bitmap: the file as resolved on disk, and its linear RGB texels, rows top to bottom
  /// (v = 1 is the top row), interleaved; one image tile spans s, t in [0, 1).
  std::string filename;
  int width = 0, height = 0;
  std::vector<float> texels;
  SourceLocation where;
};

}  // namespace wf
