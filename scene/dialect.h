#pragma once
// The editions of Nori whose scene files this renderer reads. They share the XML format but not
// every convention: the ETH Zurich edition's perspective camera does not flip x, so one file
// renders mirrored between the two. The dialect is a load-time choice of the tools
// (`--dialect`), recorded in the EXR header (wf.dialect) and in batch reports.

#include <optional>
#include <string>
#include <string_view>

#include "scene/scene_desc.h"

namespace wf {

/// "nori" or "eth".
const char* DialectName(Dialect d);
/// The dialect named `name`, or nothing for an unknown name.
std::optional<Dialect> DialectFromName(std::string_view name);
/// "nori|eth", for usage messages.
std::string DialectChoices();

/// Gives a loaded scene the conventions of `d` (the camera's x flip); a test file's scenes too.
void ApplyDialect(SceneDesc& scene, Dialect d);
void ApplyDialect(TestDesc& test, Dialect d);

}  // namespace wf
