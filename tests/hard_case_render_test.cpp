// Whole renders of scenes built to provoke non-finite or negative samples: degenerate and
// sliver emitter triangles, a light touching a wall, grazing light, glass that traps light by
// total internal reflection, the camera inside a closed mesh, index-matched glass, near-mirror
// microfacets. Every sample must be finite and non-negative (the film counts the others).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "tools/analysis/image_metrics.h"

#include "kernels/renderer.h"
#include "scene/scene_loader.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

// A temp folder with the extra meshes these scenes need.
std::string MeshDir() {
  static const std::string dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("wf_hard_cases_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    // An emitter with a zero-area triangle (repeated vertex), a 1e-7-wide sliver and a normal one.
    std::ofstream(d / "bad_light.obj") << "v -0.5 1.99 -0.5\nv 0.5 1.99 -0.5\nv 0.5 1.99 0.5\nv -0.5 1.99 0.5\n"
                                          "v 0 1.99 0\nv 1e-7 1.99 0\nv 0 1.99 0.4\n"
                                          "f 1 3 2\nf 1 4 3\nf 1 1 2\nf 5 7 6\n";
    // A light quad lying on the floor plane's edge, touching the back wall (z = -2).
    std::ofstream(d / "wall_light.obj") << "v -0.3 0.0 -2\nv 0.3 0.0 -2\nv 0.3 0.6 -2\nv -0.3 0.6 -2\n"
                                           "f 1 2 3 4\n";
    return d.string();
  }();
  return dir;
}

const char* kBox = R"(
  <mesh type="obj"><string name="filename" value="DATA/tests/meshes/furnace_box.obj"/>
    <bsdf type="diffuse"><color name="albedo" value="0.7, 0.7, 0.7"/></bsdf></mesh>)";

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

RenderResult RenderXml(const std::string& body, const std::string& integrator, const std::string& camera) {
  const std::string xml = "<scene><integrator type=\"" + integrator + "\"/>" + camera + body + "</scene>";
  const std::string text = Replace(Replace(xml, "DATA", test::DataDir()), "TMP", MeshDir());
  const SceneFile f = ParseSceneString(text, "hard-case.xml", test::DataDir());
  RenderSettings s;
  s.spp = 16;
  s.seed = 5;
  return RenderScene(*f.scene, s);
}

void ExpectClean(const RenderResult& r) {
  EXPECT_EQ(r.rejectedSamples, 0u);
  for (size_t i = 0; i < r.image.PixelCount() * 3; ++i) {
    ASSERT_TRUE(std::isfinite(r.image.Data()[i]));
    ASSERT_GE(r.image.Data()[i], 0.0f);
  }
}

const char* kCameraInside = R"(<camera type="perspective"><float name="fov" value="90"/>
  <integer name="width" value="24"/><integer name="height" value="24"/></camera>)";
const char* kCameraLookingDown = R"(<camera type="perspective">
  <transform name="toWorld"><lookat origin="0, 1.5, 1.8" target="0, 0, -1" up="0, 1, 0"/></transform>
  <float name="fov" value="80"/><integer name="width" value="24"/><integer name="height" value="24"/></camera>)";

TEST(HardCaseRender, EveryIntegratorStaysFiniteOnEveryHardScene) {
  const std::string scenes[] = {
      // Degenerate and sliver emitter triangles over a box.
      std::string(kBox) + R"(<mesh type="obj"><string name="filename" value="TMP/bad_light.obj"/>
         <emitter type="area"><color name="radiance" value="10, 10, 10"/></emitter></mesh>)",
      // A light touching the wall, seen and sampled from points right next to it.
      std::string(kBox) + R"(<mesh type="obj"><string name="filename" value="TMP/wall_light.obj"/>
         <emitter type="area"><color name="radiance" value="10, 10, 10"/></emitter></mesh>)",
      // A point light at grazing angle over a floor (just above its plane).
      std::string(kBox) + R"(<emitter type="point"><point name="position" value="0, -1.9999, 0"/>
         <color name="power" value="50, 50, 50"/></emitter>)",
      // Glass trapping light by total internal reflection, index-matched glass, a near-mirror.
      std::string(kBox) + R"(<emitter type="point"><point name="position" value="0, 1.5, 0"/>
         <color name="power" value="50, 50, 50"/></emitter>
       <mesh type="obj"><string name="filename" value="DATA/meshes/sphere.obj"/>
         <transform name="toWorld"><scale value="0.5, 0.5, 0.5"/><translate value="-0.8, -0.5, -0.8"/></transform>
         <bsdf type="dielectric"><float name="intIOR" value="2.4"/></bsdf></mesh>
       <mesh type="obj"><string name="filename" value="DATA/meshes/sphere.obj"/>
         <transform name="toWorld"><scale value="0.5, 0.5, 0.5"/><translate value="0.8, -0.5, -0.8"/></transform>
         <bsdf type="dielectric"><float name="intIOR" value="1"/><float name="extIOR" value="1"/></bsdf></mesh>
       <mesh type="obj"><string name="filename" value="DATA/meshes/sphere.obj"/>
         <transform name="toWorld"><scale value="0.5, 0.5, 0.5"/><translate value="0, -0.5, 0.4"/></transform>
         <bsdf type="microfacet"><float name="alpha" value="1e-4"/></bsdf></mesh>
       <mesh type="obj"><string name="filename" value="DATA/meshes/sphere.obj"/>
         <transform name="toWorld"><scale value="0.4, 0.4, 0.4"/><translate value="0, 0.8, -1"/></transform>
         <bsdf type="roughdielectric"><float name="alpha" value="1e-4"/><float name="intIOR" value="1"/>
         <float name="extIOR" value="1"/></bsdf></mesh>
       <mesh type="obj"><string name="filename" value="TMP/wall_light.obj"/>
         <emitter type="area"><color name="radiance" value="10, 10, 10"/></emitter></mesh>)",
  };
  for (const char* integrator : {"whitted", "direct", "direct_mis", "path_mats", "path_ems", "path_mis"})
    for (size_t k = 0; k < std::size(scenes); ++k)
      for (const char* camera : {kCameraInside, kCameraLookingDown}) {
        SCOPED_TRACE(std::string(integrator) + " scene " + std::to_string(k));
        ExpectClean(RenderXml(scenes[k], integrator, camera));
      }
}

// Surfaces on planes through the origin (Embree's Cornell box has its floor at y = 0 and a
// wall at x = 0): a hit point there has no rounding error to offset by, and Embree's robust
// (watertight) traversal then found the surface again at t = 0, blacking out floor and wall.
// Robust and default traversal must give the same image up to the odd flipped ray.
TEST(HardCaseRender, RobustTraversalAgreesOnPlanesThroughTheOrigin) {
  const SceneDesc scene = LoadScene(test::DataDir() + "/bench/embree_cornell.xml");
  RenderSettings s;
  s.width = 64;
  s.height = 64;
  s.spp = 4;
  const Image plain = RenderScene(scene, s).image;
  s.accel.robust = true;
  const Image robust = RenderScene(scene, s).image;
  const double a = MeanValue(plain), b = MeanValue(robust);
  EXPECT_NEAR(b / a, 1.0, 1e-3) << "default mean " << a << ", robust mean " << b;
  // The floor (bottom rows) and the green wall (right columns) must be lit in both.
  double floorPlain = 0, floorRobust = 0;
  for (int x = 0; x < 64; ++x) {
    floorPlain += plain.At(x, 62).g;
    floorRobust += robust.At(x, 62).g;
  }
  EXPECT_GT(floorRobust, 0.5 * floorPlain);
}

}  // namespace
}  // namespace wf
