#pragma once
// render's --pass and --crop checked before anything renders, as usage errors (exit 2) that name
// the limit: a crop must be a non-empty window inside the image, and n passes need at least n
// samples per pixel (pass i takes sample indices [spp (i-1) / n, spp i / n), which is empty for
// some i when n > spp).

#include <string>
#include <vector>

#include "kernels/renderer.h"
#include "scene/scene_desc.h"

namespace wf {

/// --crop x0 y0 x1 y1 on its own (empty: not given): x0, y0 >= 0, x0 < x1, y0 < y1. Throws
/// wf::Error naming the option and the rule it breaks.
void CheckCropOption(const std::vector<int>& crop);

/// The limits `scene` sets with `settings` (its crop, spp and size): `passCount` (0: no
/// --pass, whose text is `pass`) at most the samples per pixel, the crop inside the image.
/// Throws wf::Error "SCENE: --pass ...: ... n must be at most SPP" or "... x1 must be at most W".
void CheckPassAndCrop(const SceneDesc& scene, const RenderSettings& settings, const std::string& pass, int passCount,
                      const std::string& sceneName);

}  // namespace wf
