#pragma once
// The content hash of a scene: its XML file and every mesh file it loads, by their bytes. Two
// copies of a scene on different machines or paths hash alike; editing either file changes it.
// Partial renders carry it so that merge and render --resume recognise parts of one render.

#include <string>

#include "scene/scene_desc.h"

namespace wf {

/// ContentHash (core/content_hash.h) of `scene.file` and of each mesh's file in scene order
/// (a file loaded twice counts twice), as 16 hex digits. Throws wf::Error when a file cannot
/// be read.
std::string SceneContentHash(const SceneDesc& scene);

}  // namespace wf
