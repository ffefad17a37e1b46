#pragma once
// The perspective / thin-lens camera as kernels use it: a camera-to-world matrix and the few
// numbers of Nori's PerspectiveCamera, precomputed once per render.
//
// Nori's mapping (from its cameraToSample matrix): film position (sx, sy) in [0,1]^2, x right
// and y down, gives the camera-space direction ((1 - 2 sx) t, (1 - 2 sy) t / aspect, 1) with
// t = tan(fov / 2), fov horizontal; camera +x is "left" in Nori's lookat frame, so the image is
// not mirrored. The ETH edition (CameraDesc::flipX false) maps sx to (2 sx - 1) t instead: its
// images of the same file are mirrored left-right. Rays start at the camera origin (or on the lens) with tnear = nearClip / d.z and
// tfar = farClip / d.z for the unit camera-space direction d, as in Nori.

#include "scene/scene_desc.h"

namespace wf {

/// Camera constants for ray generation.
struct CameraModel {
  float toWorld[3][4];          ///< camera-to-world affine matrix (row-major)
  float tanHalfFov = 0;         ///< tan(horizontal fov / 2)
  float aspect = 1;             ///< width / height
  int width = 0, height = 0;    ///< full image size in pixels
  float nearClip = 1e-4f, farClip = 1e4f;
  float apertureRadius = 0;     ///< 0: pinhole
  float focalDistance = 10;     ///< distance of the plane in focus, along the camera z axis
};

/// Builds the model; width/height override the scene's when positive (fov stays horizontal).
CameraModel MakeCameraModel(const CameraDesc& desc, int width = 0, int height = 0);

}  // namespace wf
