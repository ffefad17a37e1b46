#include "tools/render_limits.h"

#include <fmt/format.h>

#include "core/error.h"

namespace wf {

void CheckCropOption(const std::vector<int>& c) {
  if (c.empty()) return;
  const std::string crop = fmt::format("--crop {} {} {} {}", c[0], c[1], c[2], c[3]);
  if (c[0] < 0 || c[1] < 0) throw Error(fmt::format("{}: x0 and y0 must be >= 0", crop));
  if (c[0] >= c[2] || c[1] >= c[3]) throw Error(fmt::format("{}: the window is empty (it needs x0 < x1 and y0 < y1)", crop));
}

void CheckPassAndCrop(const SceneDesc& scene, const RenderSettings& s, const std::string& pass, int passCount,
                      const std::string& sceneName) {
  const int spp = s.spp > 0 ? s.spp : scene.sampler.sampleCount;
  if (passCount > spp)
    throw Error(fmt::format("{}: --pass {}: {} passes of a {}-spp render would leave passes without samples; "
                            "n must be at most {} (the samples per pixel)",
                            sceneName, pass, passCount, spp, spp));
  if (s.cropX1 <= 0) return;  // no --crop (CheckCropOption makes x1 > 0 when there is one)
  RenderSettings whole = s;
  whole.cropX0 = whole.cropY0 = whole.cropX1 = whole.cropY1 = 0;
  const RenderExtent e = ComputeRenderExtent(scene, whole);
  const std::string crop = fmt::format("--crop {} {} {} {}", s.cropX0, s.cropY0, s.cropX1, s.cropY1);
  if (s.cropX1 > e.width)
    throw Error(fmt::format("{}: {}: x1 = {} is beyond the image's width: x1 must be at most {}", sceneName, crop,
                            s.cropX1, e.width));
  if (s.cropY1 > e.height)
    throw Error(fmt::format("{}: {}: y1 = {} is beyond the image's height: y1 must be at most {}", sceneName, crop,
                            s.cropY1, e.height));
}

}  // namespace wf
