#pragma once
// The TextureTable (core/texture.h) of a scene: its textures' parameters and texels, and per
// mesh the texture of its BSDF's colour and where its uv come from.

#include "core/texture.h"
#include "scene/scene_desc.h"

namespace wf {

/// The table of `scene`'s textures and meshes. Throws wf::Error when the texels or uv records
/// exceed the lanes' 32-bit indices.
TextureTable MakeTextureTable(const SceneDesc& scene);

}  // namespace wf
