#pragma once
// Scenes that load fine but cannot show anything: no mesh for the camera rays to hit, or no
// light the integrator can see (no emitter at all, emitters of zero power, or only point
// lights for an integrator that finds light by BSDF sampling alone). Such a render is black,
// which is correct, but rarely what the user meant; `render` prints these once per scene.

#include <string>
#include <vector>

#include "scene/scene_desc.h"

namespace wf {

/// One line per problem, each starting with the scene's file ("scene.xml: the scene has no
/// emitter: path_mis lights the image by emitters only, so it renders black"). Empty when the
/// scene can show something (or its integrator is unknown: loading reports that).
std::vector<std::string> SceneWarnings(const SceneDesc& scene);

}  // namespace wf
