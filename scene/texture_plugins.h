#pragma once
// Reading <texture> objects: the texture plugins' properties, their range checks, and the
// bitmap's image file.

#include <string>
#include <vector>

#include "scene/texture_desc.h"
#include "scene/xml_tree.h"

namespace wf {

/// The texture plugin names ("checkerboard_color", "checkerboard_float", "bitmap").
std::vector<std::string> TexturePluginNames();

/// Reads a <texture>; a bitmap's `filename` is relative to `baseDir` (the scene file's folder)
/// and is read now. Throws wf::Error "file:line:col: problem" for an unknown type, a bad or
/// unknown property, an unreadable image or texels outside [0, 1] (a reflectance).
TextureDesc MakeTexture(XmlObject& obj, const std::string& baseDir);

}  // namespace wf
