// Camera rays: Nori's mapping of film positions to directions, clip ranges, the thin lens, and
// the SIMD kernel against the one-lane version of the same code.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sampler.h"
#include "kernels/camera_rays.h"
#include "kernels/sample_dims.h"
#include "scene/camera.h"

namespace wf {
namespace {

CameraDesc LookingDownZ(float fov, int w, int h) {
  CameraDesc c;
  c.toWorld = Transform::LookAt({0, 0, 0}, {0, 0, 1}, {0, 1, 0});
  c.fov = fov;
  c.width = w;
  c.height = h;
  return c;
}

TEST(Camera, CentreRayLooksAtTheTarget) {
  CameraDesc d;
  d.toWorld = Transform::LookAt({1, 2, 3}, {1, 2, 10}, {0, 1, 0});
  const CameraModel cam = MakeCameraModel(d);
  const CameraRay r = GenerateCameraRay(cam, {cam.width * 0.5f, cam.height * 0.5f}, {0, 0});
  EXPECT_NEAR(r.origin.x, 1, 1e-6);
  EXPECT_NEAR(r.origin.y, 2, 1e-6);
  EXPECT_NEAR(r.origin.z, 3, 1e-6);
  EXPECT_NEAR(r.direction.z, 1, 1e-6);
  EXPECT_NEAR(r.tnear, 1e-4, 1e-9);
  EXPECT_NEAR(r.tfar, 1e4, 1e-1);
}

TEST(Camera, HorizontalFovSpansTheImageWidth) {
  // fov 90: the left and right image edges are at 45 degrees; Nori's lookat makes camera +x the
  // world's "left" (up x dir), so film x = 0 looks towards +x here.
  const CameraModel cam = MakeCameraModel(LookingDownZ(90, 200, 100));
  const CameraRay left = GenerateCameraRay(cam, {0, 50}, {0, 0});
  const CameraRay right = GenerateCameraRay(cam, {200, 50}, {0, 0});
  const CameraRay top = GenerateCameraRay(cam, {100, 0}, {0, 0});
  EXPECT_NEAR(left.direction.x / left.direction.z, 1.0, 1e-6);
  EXPECT_NEAR(right.direction.x / right.direction.z, -1.0, 1e-6);
  // Vertical extent follows the aspect ratio; film y = 0 is the top (+y up).
  EXPECT_NEAR(top.direction.y / top.direction.z, 0.5, 1e-6);
  // Clip distances are along the camera axis, as in Nori: tnear = near / cos.
  EXPECT_NEAR(left.tnear, 1e-4 * std::sqrt(2.0), 1e-9);
}

TEST(Camera, ResolutionOverrideKeepsHorizontalFov) {
  const CameraModel a = MakeCameraModel(LookingDownZ(40, 800, 600));
  const CameraModel b = MakeCameraModel(LookingDownZ(40, 800, 600), 200, 200);
  EXPECT_EQ(b.width, 200);
  EXPECT_EQ(b.height, 200);
  const CameraRay ra = GenerateCameraRay(a, {0, 300}, {0, 0});
  const CameraRay rb = GenerateCameraRay(b, {0, 100}, {0, 0});
  EXPECT_NEAR(ra.direction.x, rb.direction.x, 1e-6);
}

TEST(Camera, ThinLensRaysMeetOnTheFocalPlane) {
  CameraDesc d = LookingDownZ(30, 64, 64);
  d.apertureRadius = 0.5f;
  d.focalDistance = 7.0f;
  const CameraModel cam = MakeCameraModel(d);
  const Vec2 film{10.3f, 40.7f};
  const CameraRay pin = GenerateCameraRay(MakeCameraModel(LookingDownZ(30, 64, 64)), film, {0, 0});
  const Vec3 focus = pin.origin + pin.direction * (7.0f / pin.direction.z);
  for (float u : {0.0f, 0.3f, 0.99f})
    for (float v : {0.1f, 0.5f, 0.8f}) {
      const CameraRay r = GenerateCameraRay(cam, film, {u, v});
      const float t = (7.0f - r.origin.z) / r.direction.z;
      const Vec3 p = r.origin + r.direction * t;
      EXPECT_NEAR(p.x, focus.x, 1e-4);
      EXPECT_NEAR(p.y, focus.y, 1e-4);
      EXPECT_LE(std::hypot(r.origin.x, r.origin.y), 0.5f + 1e-6f);
      EXPECT_NEAR(Length(r.direction), 1.0f, 1e-6);
    }
}

TEST(Camera, KernelMatchesOneLaneVersion) {
  CameraDesc d;
  d.toWorld = Transform::Scale({-1, 1, 1}) * Transform::LookAt({0, 0.9f, 5.4f}, {0, 0.89f, 4.4f}, {0, 1, 0});
  d.fov = 27.8f;
  d.width = 37;
  d.height = 23;
  for (int k = 0; k < 4; ++k) {  // pinhole and lens, under both samplers
    const SamplerType type = k < 2 ? SamplerType::kIndependent : SamplerType::kSobol;
    SCOPED_TRACE(SamplerName(type));
    d.apertureRadius = k % 2 ? 0.1f : 0.0f;
    const Sampler sampler = PathSampler(type, 5);
    const CameraModel cam = MakeCameraModel(d);
    const WorkRange work{37, 23, 0, 0, 37, 23, 0, 2};
    const size_t n = size_t(work.SampleCount());
    RayQueue q;
    SampleSlots slots;
    q.Reserve(n);
    slots.Reserve(n);
    GenerateCameraRays(cam, work, sampler, 0, n, &q, &slots);
    ASSERT_EQ(q.size, n);
    // The kernel's lens samples are dimensions 2, 3 of the camera group.
    for (size_t i = 0; i < n; ++i) {
      int px, py;
      uint32_t s;
      work.Item(i, px, py, s);
      EXPECT_EQ(q.pixel[i], uint32_t(py * 37 + px));
      EXPECT_EQ(q.sample[i], s);
      EXPECT_GE(slots.filmX[i], float(px));
      EXPECT_LT(slots.filmX[i], float(px + 1));
      const auto u = Sample4(sampler, kCameraLayout, q.pixel[i], s, kCameraGroup);
      const CameraRay r = GenerateCameraRay(cam, {slots.filmX[i], slots.filmY[i]}, {u[2], u[3]});
      EXPECT_NEAR(q.dirX[i], r.direction.x, 2e-6);
      EXPECT_NEAR(q.dirY[i], r.direction.y, 2e-6);
      EXPECT_NEAR(q.dirZ[i], r.direction.z, 2e-6);
      EXPECT_NEAR(q.orgX[i], r.origin.x, 2e-6);
      EXPECT_NEAR(q.tnear[i], r.tnear, 1e-9);
    }
  }
}

// A stream of the scheduler fills only its own range of the wavefront's slots: samples
// [first, first + count) go to slots [slotBase, slotBase + count) and the queue's slot column
// names them; the slots around it (another stream's) stay as they were, even where the
// stream ends inside a vector.
TEST(Camera, StreamWritesOnlyItsOwnSlots) {
  CameraDesc d;
  d.width = 37;
  d.height = 23;
  const CameraModel cam = MakeCameraModel(d);
  const WorkRange work{37, 23, 0, 0, 37, 23, 0, 2};
  const size_t first = 50, count = 37, slotBase = 101, capacity = 512;
  RayQueue q;
  SampleSlots slots;
  q.Reserve(count);
  slots.Reserve(capacity);
  const float kSentinel = -3.0f;
  for (Column<float>* c : {&slots.filmX, &slots.filmY, &slots.radianceR, &slots.radianceG, &slots.radianceB})
    c->Fill(kSentinel, capacity);
  GenerateCameraRays(cam, work, PathSampler(SamplerType::kIndependent, 5), first, count, &q, &slots, slotBase);
  ASSERT_EQ(q.size, count);
  for (size_t k = 0; k < capacity; ++k) {
    const bool mine = k >= slotBase && k < slotBase + count;
    SCOPED_TRACE("slot " + std::to_string(k));
    if (!mine) {
      for (Column<float>* c : {&slots.filmX, &slots.filmY, &slots.radianceR, &slots.radianceG, &slots.radianceB})
        ASSERT_EQ((*c)[k], kSentinel);
      continue;
    }
    int px, py;
    uint32_t s;
    work.Item(first + (k - slotBase), px, py, s);
    ASSERT_EQ(q.pixel[k - slotBase], uint32_t(py * 37 + px));
    ASSERT_EQ(q.sample[k - slotBase], s);
    ASSERT_EQ(slots.radianceR[k], 0.0f);
    ASSERT_EQ(q.slot[k - slotBase], uint32_t(k));
  }
}

}  // namespace
}  // namespace wf
