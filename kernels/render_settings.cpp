#include "kernels/render_settings.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "core/filter.h"
#include "scene/camera.h"

namespace wf {

RenderExtent ComputeRenderExtent(const SceneDesc& scene, const RenderSettings& settings) {
  const CameraModel camera = MakeCameraModel(scene.camera, settings.width, settings.height);
  RenderExtent e;
  e.width = camera.width;
  e.height = camera.height;
  e.spp = settings.spp > 0 ? settings.spp : scene.sampler.sampleCount;
  e.crop = {0, 0, e.width, e.height};
  if (settings.cropX1 > 0 || settings.cropY1 > 0)
    e.crop = {settings.cropX0, settings.cropY0, settings.cropX1, settings.cropY1};
  const CropWindow& c = e.crop;
  if (c.x0 < 0 || c.y0 < 0 || c.x1 > e.width || c.y1 > e.height || c.x0 >= c.x1 || c.y0 >= c.y1)
    throw Error(fmt::format("crop {} {} {} {} is not a non-empty window of the {}x{} image", c.x0, c.y0, c.x1, c.y1,
                            e.width, e.height));
  e.sampleBegin = settings.sampleBegin;
  e.sampleEnd = settings.sampleEnd > 0 ? settings.sampleEnd : uint32_t(e.spp);
  if (e.sampleBegin >= e.sampleEnd) throw Error(fmt::format("sample range [{}, {}) is empty", e.sampleBegin, e.sampleEnd));
  // The samples the crop needs: those of its pixels and of the pixels within the filter radius
  // around it, whose filter footprints reach into it. With them a crop's pixels equal the same
  // pixels of a whole render.
  const int margin = int(std::ceil(FilterRadius(scene.camera.filter)));
  e.sampled = {std::max(0, c.x0 - margin), std::max(0, c.y0 - margin), std::min(e.width, c.x1 + margin),
               std::min(e.height, c.y1 + margin)};
  return e;
}

}  // namespace wf
