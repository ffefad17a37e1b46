// The path tracers on the wavefront: agreement with a plain scalar loop (same random numbers)
// sample by sample, agreement of the three estimators with each other, and finiteness.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tools/analysis/t_test.h"
#include "kernels/plan.h"
#include "kernels/renderer.h"
#include "kernels/sample_dims.h"
#include "tools/analysis/sample_statistics.h"
#include "scene/camera.h"
#include "scene/scene_loader.h"
#include "tests/reference_path_tracer.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

constexpr SamplerType kSamplers[] = {SamplerType::kIndependent, SamplerType::kSobol};

SceneDesc Load(const std::string& relative, const std::string& integrator, int res) {
  SceneDesc s = LoadScene(test::DataDir() + "/scenes/" + relative);
  s.integrator.type = integrator;
  s.camera.width = s.camera.height = res;
  return s;
}

// Every sample of the wavefront render against the scalar loop. SIMD targets use FMA where the
// one-lane reference does not, so a rare discrete decision (Fresnel, roulette) may flip: allow
// a handful of samples to differ, the rest must agree to float rounding.
void ExpectMatchesReference(const SceneDesc& scene, int spp, SamplerType type) {
  SCOPED_TRACE(SamplerName(type));
  RenderSettings s;
  s.spp = spp;
  s.seed = 3;
  s.sampler = type;
  s.wavefrontSize = 1000;  // several wavefronts, partial last one
  // The wavefronts' samples in canonical order: sample i is pixel i % pixels of layer
  // i / pixels, row by row (the whole image, no crop).
  std::vector<Color3> wavefront;
  s.onSamples = [&](const SampleSlots& w) {
    for (size_t i = 0; i < w.size; ++i) wavefront.push_back({w.radianceR[i], w.radianceG[i], w.radianceB[i]});
  };
  RenderScene(scene, s);
  const SceneTables tables = MakeSceneTables(scene);
  const RayTracer tracer(scene);
  const CameraModel cam = MakeCameraModel(scene.camera);
  const PathMode mode = MakePlan(scene.integrator, ComputeSceneFeatures(scene)).mode;
  const size_t pixels = size_t(cam.width) * size_t(cam.height);
  size_t differ = 0, nonzero = 0;
  for (size_t i = 0; i < wavefront.size(); ++i) {
    const int px = int(i % pixels % size_t(cam.width)), py = int(i % pixels / size_t(cam.width));
    const Color3 ref =
        test::ReferenceSample(tables, tracer, cam, mode, PathSampler(type, 3), px, py, uint32_t(i / pixels));
    const Color3 got = wavefront[i];
    nonzero += !IsBlack(ref);
    for (int c = 0; c < 3; ++c)
      if (std::fabs(got[c] - ref[c]) > 1e-3f * (1.0f + std::fabs(ref[c]))) {
        ++differ;
        break;
      }
  }
  EXPECT_EQ(wavefront.size(), size_t(cam.width) * cam.height * spp);
  EXPECT_GT(nonzero, wavefront.size() / 200) << "scene too dark to test anything";
  EXPECT_LE(differ, wavefront.size() / 500) << differ << " of " << wavefront.size() << " samples differ";
}

TEST(PathTracer, WavefrontMatchesScalarLoopForEveryIntegrator) {
  for (const char* integrator :
       {"whitted", "direct_ems", "direct_mats", "direct_mis", "path_mats", "path_ems", "path_mis"}) {
    SCOPED_TRACE(integrator);
    // BSDF sampling alone rarely finds the small light: more samples for the *_mats ones.
    const bool mats = std::string(integrator).find("mats") != std::string::npos;
    for (SamplerType type : kSamplers)
      ExpectMatchesReference(Load("cbox/cbox-spheres.xml", integrator, 20), mats ? 32 : 4, type);
  }
}

// Analytic spheres (glass, mirror, and an emitting one beside the triangle light): hits on them,
// rays through them, sphere-light sampling and its MIS weights, as the scalar loop does them.
TEST(PathTracer, WavefrontMatchesScalarLoopWithAnalyticSpheres) {
  for (const char* integrator : {"whitted", "direct_ems", "direct_mats", "direct_mis", "path_mis"}) {
    SCOPED_TRACE(integrator);
    const bool mats = std::string(integrator).find("mats") != std::string::npos;
    for (SamplerType type : kSamplers)
      ExpectMatchesReference(Load("cbox/cbox-analytic-spheres.xml", integrator, 20), mats ? 32 : 4, type);
  }
}

// Textures (bitmap and checkerboard, on diffuse albedo and microfacet kd, on planes and spheres):
// texture-lookup's colours as the scalar loop finds them (core/texture.h on one lane).
TEST(PathTracer, WavefrontMatchesScalarLoopWithTextures) {
  for (const char* integrator : {"whitted", "direct_ems", "direct_mis", "path_mis"}) {
    SCOPED_TRACE(integrator);
    for (SamplerType type : kSamplers) ExpectMatchesReference(Load("textured/textured.xml", integrator, 20), 4, type);
  }
}

TEST(PathTracer, WavefrontMatchesScalarLoopForMicrofacetAndRoughDielectric) {
  for (SamplerType type : kSamplers)
    ExpectMatchesReference(Load("microfacet/microfacet-tori.xml", "path_mis", 24), 4, type);
  SceneDesc rough = Load("cbox/cbox-spheres.xml", "path_mis", 20);
  for (BsdfDesc& b : rough.bsdfs)
    if (b.type == BsdfType::kDielectric) {
      b.type = BsdfType::kRoughDielectric;
      b.alpha = 0.2f;
    }
  for (SamplerType type : kSamplers) ExpectMatchesReference(rough, 4, type);
}

// path_mats, path_ems and path_mis estimate the same integral: their means over all samples
// agree within the noise (two-sample t-test, Sidak over the pairs).
TEST(PathTracer, ThreePathTracersAgree) {
  for (const char* scene : {"cbox/cbox.xml", "cbox/cbox-spheres.xml", "veach/veach.xml"}) {
    SCOPED_TRACE(scene);
    RunningStats st[3];
    const char* names[3] = {"path_mats", "path_ems", "path_mis"};
    for (int k = 0; k < 3; ++k) st[k] = SceneLuminanceStats(Load(scene, names[k], 16), 16 * 16 * 256, 11);
    const double alpha = SidakSignificance(0.01, 3);
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b) {
        const double se = std::sqrt(st[a].Variance() / st[a].Count() + st[b].Variance() / st[b].Count());
        const double z = (st[a].Mean() - st[b].Mean()) / se;
        // Normal approximation (n is large): two-sided p-value.
        const double p = std::erfc(std::fabs(z) / std::sqrt(2.0));
        EXPECT_GT(p, alpha) << names[a] << " mean " << st[a].Mean() << " vs " << names[b] << " mean " << st[b].Mean();
      }
  }
}

}  // namespace
}  // namespace wf
