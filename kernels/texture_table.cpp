#include "kernels/texture_table.h"

#include <fmt/format.h>

#include <cstdint>

#include "core/error.h"

namespace wf {

TextureTable MakeTextureTable(const SceneDesc& scene) {
  TextureTable t;
  // Texel 0: the 1 x 1 image of every texture that is not a bitmap.
  for (auto& plane : t.texels) plane.push_back(0.0f);
  for (const TextureDesc& x : scene.textures) {
    const bool bitmap = x.type == TextureType::kBitmap;
    t.kind.push_back(bitmap ? kTextureBitmap : kTextureCheckerboard);
    t.scaleU.push_back(x.scale.x);
    t.scaleV.push_back(x.scale.y);
    t.offsetU.push_back(x.offset.x);
    t.offsetV.push_back(x.offset.y);
    for (int c = 0; c < 3; ++c) {
      t.value1[c].push_back(x.value1[c]);
      t.value2[c].push_back(x.value2[c]);
    }
    t.width.push_back(bitmap ? uint32_t(x.width) : 1u);
    t.height.push_back(bitmap ? uint32_t(x.height) : 1u);
    t.first.push_back(bitmap ? uint32_t(t.texels[0].size()) : 0u);
    if (bitmap) {
      if (t.texels[0].size() + x.texels.size() / 3 > size_t(INT32_MAX))
        throw Error(fmt::format("{}: the scene's textures exceed 2^31 texels", x.where.ToString()));
      for (size_t i = 0; i < x.texels.size(); i += 3)
        for (int c = 0; c < 3; ++c) t.texels[c].push_back(x.texels[i + size_t(c)]);
    }
  }
  // Per mesh: texture, constant colour, uv records (the zero record first).
  t.uvRecords.assign(6, 0.0f);
  for (const MeshDesc& m : scene.meshes) {
    const BsdfDesc& b = scene.bsdfs[size_t(m.bsdf)];
    t.meshTexture.push_back(b.texture >= 0 ? uint32_t(b.texture) : TextureTable::kNone);
    for (int c = 0; c < 3; ++c) t.meshColour[c].push_back(b.colour[c]);
    t.meshUvFromHit.push_back(m.sphere ? 1u : 0u);
    const bool uvs = !m.sphere && !m.uvs.empty();
    t.uvFirst.push_back(uvs ? uint32_t(t.uvRecords.size()) : 0u);
    t.uvStride.push_back(uvs ? 6u : 0u);
    if (!uvs) continue;
    if (t.uvRecords.size() + 6 * m.TriangleCount() > size_t(INT32_MAX))
      throw Error(fmt::format("{}: the scene's uv records exceed 2^31 floats", m.where.ToString()));
    for (size_t tri = 0; tri < m.TriangleCount(); ++tri)
      for (int v = 0; v < 3; ++v) {
        const Vec2 uv = m.uvs[m.indices[3 * tri + size_t(v)]];
        t.uvRecords.push_back(uv.x);
        t.uvRecords.push_back(uv.y);
      }
  }
  if (t.meshTexture.empty()) {  // lanes of an empty scene still read mesh 0
    t.meshTexture.push_back(TextureTable::kNone);
    for (auto& c : t.meshColour) c.push_back(0.0f);
    t.meshUvFromHit.push_back(0);
    t.uvFirst.push_back(0);
    t.uvStride.push_back(0);
  }
  return t;
}

}  // namespace wf
