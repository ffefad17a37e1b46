// Paths end as soon as tracing on cannot add anything, and not before: the rays each rule
// saves are counted, and the images stay those of a render that traced them.
#include <gtest/gtest.h>

#include <string>

#include "kernels/renderer.h"
#include "scene/scene_loader.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

SceneDesc Load(const std::string& relative, int res) {
  SceneDesc s = LoadScene(test::DataDir() + "/" + relative);
  s.camera.width = s.camera.height = res;
  return s;
}

RenderResult Render(const SceneDesc& s, int spp) {
  RenderSettings settings;
  settings.spp = spp;
  settings.seed = 5;
  return RenderScene(s, settings);
}

// embree_cornell has a point light only: no ray can hit an emitter, so with a cap of one bounce
// the camera ray's hit samples the light and nothing leaves it.
TEST(PathTermination, NoRayLeavesTheLastVertexWhenNothingCanBeHit) {
  SceneDesc s = Load("bench/embree_cornell.xml", 24);
  s.integrator.type = "path_ems";
  s.integrator.maxDepth = 1;
  const RenderResult r = Render(s, 2);
  EXPECT_EQ(r.closestRays, r.samples);
  EXPECT_GT(r.shadowRays, r.samples / 2);  // the light was still sampled at the first hits
  s.integrator.maxDepth = 2;
  const RenderResult two = Render(s, 2);
  EXPECT_GT(two.closestRays, r.closestRays + r.samples / 2);  // one bounce more is traced
  EXPECT_LE(two.closestRays, 2 * r.samples);                  // but not the one after it
}

// With an area light the ray from the last scattering vertex can hit it, and path_mis counts
// what it finds there: those rays are traced.
TEST(PathTermination, TheLastRayIsTracedWhenItCanHitAnEmitter) {
  SceneDesc s = Load("scenes/cbox/cbox.xml", 24);
  s.integrator.type = "path_mis";
  s.integrator.maxDepth = 1;
  s.integrator.russianRoulette = false;
  const RenderResult r = Render(s, 2);
  EXPECT_GT(r.closestRays, r.samples + r.samples / 2);
}

// Directions of diffuse sampling do not depend on the albedo, so recolouring the walls keeps
// every path's vertices. With a red, a green and a blue wall set, a path's throughput is zero
// from its first change of colour: those paths end there, with the same image.
TEST(PathTermination, PathsWhoseThroughputBecomesZeroEnd) {
  SceneDesc same = Load("bench/embree_cornell.xml", 24);
  SceneDesc mixed = same;
  const Color3 colours[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  ASSERT_EQ(same.bsdfs.size(), 3u);
  for (size_t i = 0; i < same.bsdfs.size(); ++i) {
    same.bsdfs[i].colour = colours[0];
    mixed.bsdfs[i].colour = colours[i];
  }
  const RenderResult a = Render(same, 2), b = Render(mixed, 2);
  EXPECT_EQ(a.samples, b.samples);
  // The camera rays and first bounces are the same; the mixed scene loses paths from there.
  EXPECT_LT(double(b.closestRays), 0.8 * double(a.closestRays));
  EXPECT_LT(double(b.shadowRays), 0.8 * double(a.shadowRays));
  EXPECT_GT(b.closestRays, 2 * b.samples);  // paths still bounce while the colour stays
}

}  // namespace
}  // namespace wf
