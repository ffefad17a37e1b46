#pragma once
// Which BSDF types this build contains. The CMake option WF_BSDF_TYPES (default: all of the
// registry, core/bsdf_types.h) leaves types out; such a type's kernels are not instantiated
// (kernels/bsdf_kernels.cpp), and a scene that uses it fails to load. The reduced build exists
// to measure what the other kernels cost a scene that does not use them (tools/speed_lean.sh):
// the stage plan already skips them, so the answer should be nothing.

#include <array>
#include <string>

#include "core/bsdf_types.h"

namespace wf {

/// One flag per BsdfType (indexed by the enum's value).
using BsdfTypeSet = std::array<bool, kBsdfTypeCount>;

/// The BSDF types compiled into this build.
constexpr BsdfTypeSet CompiledBsdfTypes() {
  BsdfTypeSet set{};
  for (int t = 0; t < kBsdfTypeCount; ++t) set[size_t(t)] = IsBsdfCompiled(BsdfType(t));
  return set;
}

/// The set as a CMake list in enum order: "diffuse;mirror" (empty for the empty set).
std::string BsdfTypeList(const BsdfTypeSet& set);

/// `bsdf "dielectric" is not compiled into this build (WF_BSDF_TYPES=diffuse)`.
std::string BsdfNotCompiledMessage(BsdfType type, const BsdfTypeSet& compiled);

/// Throws wf::Error "<where>: <BsdfNotCompiledMessage>" unless `compiled` holds `type`.
/// `compiled` is a parameter (normally CompiledBsdfTypes()) so a full build can test the error.
void CheckBsdfCompiled(BsdfType type, const BsdfTypeSet& compiled, const SourceLocation& where);

}  // namespace wf
