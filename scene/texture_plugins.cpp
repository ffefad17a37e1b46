#include "scene/texture_plugins.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/image.h"

namespace wf {
namespace {

namespace fs = std::filesystem;

// A reflectance: components in [0, 1] (what the colour slot's constant must satisfy too).
Color3 UnitValue(PropertyList& p, const char* name, Color3 def, bool grey) {
  const Color3 c = grey ? Color3(p.GetFloat(name, def.r)) : p.GetColor(name, def);
  for (int i = 0; i < 3; ++i)
    if (!(c[i] >= 0 && c[i] <= 1))
      p.Fail(name, fmt::format("must have components in [0, 1] (got {}, {}, {})", c.r, c.g, c.b));
  return c;
}

Vec2 NonZeroScale(PropertyList& p, const char* name) {
  const Vec2 s = p.GetVec2(name, {1.0f, 1.0f});
  if (!(s.x != 0 && s.y != 0 && std::isfinite(s.x) && std::isfinite(s.y)))
    p.Fail(name, fmt::format("must be finite and non-zero (got {}, {})", s.x, s.y));
  return s;
}

void ReadBitmap(PropertyList& p, const std::string& baseDir, TextureDesc& d) {
  const std::string name = p.GetString("filename");
  if (name.empty()) p.Fail("filename", "is empty");
  fs::path path(name);
  if (path.is_relative()) path = fs::path(baseDir) / path;
  d.filename = path.lexically_normal().string();
  Image image;
  try {
    image = ReadImage(d.filename);
  } catch (const Error& e) {
    throw Error(fmt::format("{}: cannot read texture '{}': {}", p.Where("filename").ToString(), name, e.what()));
  }
  if (image.Width() < 1 || image.Height() < 1) p.Fail("filename", "names an empty image");
  d.width = image.Width();
  d.height = image.Height();
  d.texels.assign(image.Data(), image.Data() + 3 * image.PixelCount());
  for (size_t i = 0; i < d.texels.size(); ++i)
    if (!(d.texels[i] >= 0 && d.texels[i] <= 1))
      throw Error(fmt::format("{}: texture '{}': texel ({}, {}) has {} outside [0, 1] (a reflectance)",
                              p.Where("filename").ToString(), name, (i / 3) % size_t(d.width),
                              (i / 3) / size_t(d.width), d.texels[i]));
  d.scale = NonZeroScale(p, "uvScale");
  d.offset = p.GetVec2("uvOffset", {0.0f, 0.0f});
}

}  // namespace

std::vector<std::string> TexturePluginNames() { return {"checkerboard_color", "checkerboard_float", "bitmap"}; }

TextureDesc MakeTexture(XmlObject& obj, const std::string& baseDir) {
  TextureDesc d;
  d.plugin = obj.type;
  d.where = obj.where;
  PropertyList& p = obj.props;
  if (obj.type == "checkerboard_color" || obj.type == "checkerboard_float") {
    const bool grey = obj.type == "checkerboard_float";
    d.type = TextureType::kCheckerboard;
    d.offset = p.GetVec2("delta", {0.0f, 0.0f});
    d.scale = NonZeroScale(p, "scale");
    d.value1 = UnitValue(p, "value1", Color3(0.0f), grey);
    d.value2 = UnitValue(p, "value2", Color3(1.0f), grey);
  } else if (obj.type == "bitmap") {
    d.type = TextureType::kBitmap;
    ReadBitmap(p, baseDir, d);
  } else {
    std::string known;
    for (const std::string& n : TexturePluginNames()) known += (known.empty() ? "" : ", ") + n;
    throw Error(fmt::format("{}: unknown texture type '{}' (known: {})", obj.where.ToString(), obj.type, known));
  }
  if (!std::isfinite(d.offset.x) || !std::isfinite(d.offset.y))
    p.Fail(d.type == TextureType::kBitmap ? "uvOffset" : "delta", "must be finite");
  p.CheckAllUsed();
  return d;
}

}  // namespace wf
