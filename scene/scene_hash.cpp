#include "scene/scene_hash.h"

#include "core/content_hash.h"

namespace wf {

std::string SceneContentHash(const SceneDesc& scene) {
  ContentHash hash;
  hash.AddFile(scene.file);
  // The meshes in the order the scene names them: the XML fixes which file is which mesh.
  // An analytic sphere has no file: its centre and radius are in the XML.
  for (const MeshDesc& mesh : scene.meshes)
    if (mesh.sphere) hash.AddField("sphere");
    else hash.AddFile(mesh.filename);
  for (const TextureDesc& texture : scene.textures)  // bitmaps' images, after the meshes
    if (texture.type == TextureType::kBitmap) hash.AddFile(texture.filename);
  return hash.Hex();
}

}  // namespace wf
