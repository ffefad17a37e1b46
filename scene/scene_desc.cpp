#include "scene/scene_desc.h"

namespace wf {

std::string SourceLocation::ToString() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

const char* BsdfTypeName(BsdfType t) {
  switch (t) {
    case BsdfType::kDiffuse: return "diffuse";
    case BsdfType::kMirror: return "mirror";
    case BsdfType::kDielectric: return "dielectric";
    case BsdfType::kMicrofacet: return "microfacet";
    case BsdfType::kRoughDielectric: return "roughdielectric";
  }
  return "unknown";
}

}  // namespace wf
