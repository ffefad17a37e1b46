#pragma once
// Which BSDF types this build contains. The CMake option WF_BSDF_TYPES (default: all five)
// defines WF_WITH_BSDF_<TYPE>=0 for every type it leaves out; such a type's kernels are not
// compiled (kernels/bsdf_lanes.cpp), and a scene that uses it fails to load. The reduced build
// exists to measure what the other kernels cost a scene that does not use them
// (tools/speed_lean.sh): the stage plan already skips them, so the answer should be nothing.

#include <array>
#include <string>

#include "scene/scene_desc.h"

// The full build passes no definitions, so its flags (and object files) do not change.
#ifndef WF_WITH_BSDF_DIFFUSE
#define WF_WITH_BSDF_DIFFUSE 1
#endif
#ifndef WF_WITH_BSDF_MIRROR
#define WF_WITH_BSDF_MIRROR 1
#endif
#ifndef WF_WITH_BSDF_DIELECTRIC
#define WF_WITH_BSDF_DIELECTRIC 1
#endif
#ifndef WF_WITH_BSDF_MICROFACET
#define WF_WITH_BSDF_MICROFACET 1
#endif
#ifndef WF_WITH_BSDF_ROUGHDIELECTRIC
#define WF_WITH_BSDF_ROUGHDIELECTRIC 1
#endif

/// 1 when the build contains BSDF type NAME (DIFFUSE, MIRROR, ...), else 0. Use it in #if
/// rather than the WF_WITH_BSDF_* names: in a file that forgot this header it is a compile
/// error, where an undefined WF_WITH_BSDF_* would quietly read as 0.
#define WF_BSDF_COMPILED(NAME) (WF_WITH_BSDF_##NAME)

namespace wf {

/// One flag per BsdfType (indexed by the enum's value).
using BsdfTypeSet = std::array<bool, kBsdfTypeCount>;

/// The BSDF types compiled into this build.
constexpr BsdfTypeSet CompiledBsdfTypes() {
  return {WF_BSDF_COMPILED(DIFFUSE) != 0, WF_BSDF_COMPILED(MIRROR) != 0, WF_BSDF_COMPILED(DIELECTRIC) != 0,
          WF_BSDF_COMPILED(MICROFACET) != 0, WF_BSDF_COMPILED(ROUGHDIELECTRIC) != 0};
}

/// The set as a CMake list in enum order: "diffuse;mirror" (empty for the empty set).
std::string BsdfTypeList(const BsdfTypeSet& set);

/// `bsdf "dielectric" is not compiled into this build (WF_BSDF_TYPES=diffuse)`.
std::string BsdfNotCompiledMessage(BsdfType type, const BsdfTypeSet& compiled);

/// Throws wf::Error "<where>: <BsdfNotCompiledMessage>" unless `compiled` holds `type`.
/// `compiled` is a parameter (normally CompiledBsdfTypes()) so a full build can test the error.
void CheckBsdfCompiled(BsdfType type, const BsdfTypeSet& compiled, const SourceLocation& where);

}  // namespace wf
