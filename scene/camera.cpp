#include "scene/camera.h"

#include <cmath>

namespace wf {

CameraModel MakeCameraModel(const CameraDesc& desc, int width, int height) {
  CameraModel c;
  const auto& m = desc.toWorld.matrix();
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 4; ++k) c.toWorld[r][k] = float(m[r][k]);
  c.width = width > 0 ? width : desc.width;
  c.height = height > 0 ? height : desc.height;
  c.aspect = float(c.width) / float(c.height);
  c.tanHalfFov = float(std::tan(double(desc.fov) * 3.14159265358979323846 / 360.0));
  c.nearClip = desc.nearClip;
  c.farClip = desc.farClip;
  c.apertureRadius = desc.apertureRadius;
  c.focalDistance = desc.focalDistance;
  return c;
}

}  // namespace wf
