#include "scene/camera.h"

#include <cmath>

namespace wf {

CameraModel MakeCameraModel(const CameraDesc& desc, int width, int height) {
  CameraModel c;
  const auto& m = desc.toWorld.matrix();
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 4; ++k) c.toWorld[r][k] = float(m[r][k]);
  // Without Nori's x flip the camera-space x of every ray changes sign: negating the matrix's
  // x column does that exactly (a thin lens's sample is mirrored too: the same disk).
  if (!desc.flipX)
    for (int r = 0; r < 3; ++r) c.toWorld[r][0] = -c.toWorld[r][0];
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
