#include "scene/compiled_bsdfs.h"

#include "core/error.h"

namespace wf {

std::string BsdfTypeList(const BsdfTypeSet& set) {
  std::string list;
  for (int t = 0; t < kBsdfTypeCount; ++t)
    if (set[size_t(t)]) list += (list.empty() ? "" : ";") + std::string(BsdfTypeName(BsdfType(t)));
  return list;
}

std::string BsdfNotCompiledMessage(BsdfType type, const BsdfTypeSet& compiled) {
  return std::string("bsdf \"") + BsdfTypeName(type) + "\" is not compiled into this build (WF_BSDF_TYPES=" +
         BsdfTypeList(compiled) + ")";
}

void CheckBsdfCompiled(BsdfType type, const BsdfTypeSet& compiled, const SourceLocation& where) {
  if (!compiled[size_t(type)]) throw Error(where.ToString() + ": " + BsdfNotCompiledMessage(type, compiled));
}

}  // namespace wf
