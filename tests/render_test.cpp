// Whole renders through the wavefront engine: determinism across threads and wavefront sizes,
// Nori's bunny normals against Nori's reference, the pa1-pa3 scenes.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "hwy/targets.h"

#include "core/error.h"
#include "core/image.h"
#include "tools/analysis/image_metrics.h"
#include "kernels/renderer.h"
#include "scene/scene_loader.h"
#include "tests/test_paths.h"

namespace wf {
namespace {

RenderResult RenderWith(const SceneDesc& scene, int threads, size_t wavefront, int res, int spp,
                        size_t stream = RenderSettings().streamSize, SamplerType sampler = SamplerType::kIndependent) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  RenderSettings s;
  s.sampler = sampler;
  s.width = s.height = res;
  s.spp = spp;
  s.wavefrontSize = wavefront;
  s.streamSize = stream;
  s.seed = 17;
  return RenderScene(scene, s);
}

bool BitwiseEqual(const Image& a, const Image& b) {
  return a.Width() == b.Width() && a.Height() == b.Height() &&
         std::memcmp(a.Data(), b.Data(), a.PixelCount() * 3 * sizeof(float)) == 0;
}

SceneDesc CornellBox(const std::string& integrator) {
  SceneDesc s = LoadScene(test::DataDir() + "/scenes/cbox/cbox.xml");
  s.integrator.type = integrator;
  // The simple integrator's own point light, just below the area light.
  s.integrator.position = {278, 540, 279.5f};
  s.integrator.energy = Color3(3e6f);
  return s;
}

// The image must not depend on how the work is cut: thread count, wavefront size (which
// changes which samples share a queue and the order of kernel chunks) or stream size (streams
// write their results side by side into the wavefront's slots; sizes that are not a multiple
// of the lane count end in a partial vector next to another stream's first).
TEST(Render, BitwiseIdenticalForAnyThreadCountAndWavefrontSize) {
  for (const char* integrator : {"normals", "ao", "simple", "path_mis"}) {
    SCOPED_TRACE(integrator);
    const SceneDesc scene = CornellBox(integrator);
    const RenderResult ref = RenderWith(scene, 1, 1 << 18, 48, 6);
    EXPECT_GT(ref.closestRays, 0u);
    EXPECT_TRUE(BitwiseEqual(ref.image, RenderWith(scene, 2, 1 << 18, 48, 6).image));
    EXPECT_TRUE(BitwiseEqual(ref.image, RenderWith(scene, 2, 1000, 48, 6).image));
    EXPECT_TRUE(BitwiseEqual(ref.image, RenderWith(scene, 1, 4096 + 7, 48, 6).image));
    EXPECT_TRUE(BitwiseEqual(ref.image, RenderWith(scene, 2, 1 << 18, 48, 6, 1000).image));
    EXPECT_TRUE(BitwiseEqual(ref.image, RenderWith(scene, 2, 4096 + 7, 48, 6, 37).image));
  }
}

// The sobol sampler is keyed like the independent one: the same holds, and it changes the image.
TEST(Render, SobolBitwiseIdenticalForAnyThreadCountAndWavefrontSize) {
  const SceneDesc scene = CornellBox("path_mis");
  const size_t stream = RenderSettings().streamSize;
  const SamplerType sobol = SamplerType::kSobol;
  const RenderResult ref = RenderWith(scene, 1, 1 << 18, 48, 6, stream, sobol);
  EXPECT_EQ(ref.sampler, sobol);
  EXPECT_TRUE(BitwiseEqual(ref.image, RenderWith(scene, 2, 1 << 18, 48, 6, stream, sobol).image));
  EXPECT_TRUE(BitwiseEqual(ref.image, RenderWith(scene, 2, 1000, 48, 6, stream, sobol).image));
  EXPECT_TRUE(BitwiseEqual(ref.image, RenderWith(scene, 2, 4096 + 7, 48, 6, 37, sobol).image));
  EXPECT_FALSE(BitwiseEqual(ref.image, RenderWith(scene, 1, 1 << 18, 48, 6).image));
}

// The kernels compute every lane alone, so the image must not depend on the SIMD target
// either: AVX2 and AVX-512 (both with FMA) give the same bits, for scenes that mix BSDF types
// (the BSDF kernels' lists then end in partial vectors, hold dense blocks with lanes of other
// types, and pad to 16 lanes where a target has 8), with each family of integrators.
TEST(Render, BitwiseIdenticalOnEveryFmaTarget) {
  std::vector<int64_t> fma;
  for (int64_t t : hwy::SupportedAndGeneratedTargets())
    if (t == HWY_AVX3_DL || t == HWY_AVX3 || t == HWY_AVX2) fma.push_back(t);
  if (fma.size() < 2) GTEST_SKIP() << "fewer than two FMA targets on this CPU";
  struct Case {
    const char* file;
    std::vector<const char*> integrators;
  };
  const Case cases[] = {
      {"/scenes/veach/veach.xml", {"path_mis", "path_mats", "direct_ems", "direct_mats", "direct_mis"}},
      {"/scenes/glass/glass-grid.xml", {"path_mis", "path_ems", "whitted"}},
      {"/scenes/microfacet/microfacet-tori.xml", {"path_mis"}},
  };
  for (const Case& c : cases) {
    for (const char* integrator : c.integrators) {
      SCOPED_TRACE(std::string(c.file) + " " + integrator);
      SceneDesc scene = LoadScene(test::DataDir() + c.file);
      scene.integrator.type = integrator;
      std::vector<Image> images;
      for (int64_t t : fma) {
        hwy::SetSupportedTargetsForTest(t);
        images.push_back(RenderWith(scene, 2, 1 << 18, 40, 4, 1000).image);
      }
      hwy::SetSupportedTargetsForTest(0);
      for (size_t k = 1; k < images.size(); ++k)
        EXPECT_TRUE(BitwiseEqual(images[0], images[k]))
            << hwy::TargetName(fma[0]) << " vs " << hwy::TargetName(fma[k]);
    }
  }
}

TEST(Render, SeedChangesTheNoiseNotTheMean) {
  const SceneDesc scene = CornellBox("ao");
  RenderSettings s;
  s.width = s.height = 32;
  s.spp = 16;
  s.seed = 1;
  const Image a = RenderScene(scene, s).image;
  s.seed = 2;
  const Image b = RenderScene(scene, s).image;
  EXPECT_FALSE(BitwiseEqual(a, b));
  double ma = 0, mb = 0;
  for (size_t i = 0; i < a.PixelCount() * 3; ++i) {
    ma += a.Data()[i];
    mb += b.Data()[i];
  }
  EXPECT_NEAR(ma / mb, 1.0, 0.02);
}

TEST(Render, AmbientOcclusionIsAVisibilityFraction) {
  // AO is a visibility fraction: every pixel lies in [0, 1], and no sample is rejected.
  const RenderResult r = RenderWith(CornellBox("ao"), 2, 1 << 18, 32, 8);
  EXPECT_EQ(r.rejectedSamples, 0u);
  for (size_t i = 0; i < r.image.PixelCount() * 3; ++i) {
    EXPECT_GE(r.image.Data()[i], 0.0f);
    EXPECT_LE(r.image.Data()[i], 1.0f + 1e-6f);
  }
}

TEST(Render, UnknownIntegratorIsAClearError) {
  // The parser rejects unknown names; a SceneDesc built in code must fail just as clearly.
  SceneDesc scene = CornellBox("path_magic");
  try {
    RenderScene(scene, {});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("path_magic"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cbox.xml:"), std::string::npos) << e.what();
  }
}

// Nori's pa1 bunny (normals, 1 spp) against Nori's own rendering. Edge pixels differ with the
// sampler's random jitter; interior pixels must not.
TEST(Render, BunnyNormalsMatchNoriReference) {
  WF_REQUIRE_NORI();
  const SceneDesc scene = LoadScene(test::NoriDir() + "/scenes/pa1/bunny.xml");
  const RenderResult r = RenderScene(scene, {});
  const Image ref = ReadImage(test::NoriDir() + "/references/bunny.exr");
  ASSERT_EQ(r.image.Width(), ref.Width());
  ASSERT_EQ(r.image.Height(), ref.Height());
  double mad = 0;
  for (size_t i = 0; i < ref.PixelCount() * 3; ++i) mad += std::fabs(r.image.Data()[i] - ref.Data()[i]);
  mad /= double(ref.PixelCount() * 3);
  EXPECT_LT(mad, 0.01);
  // 8x8 box-filtered difference: sampling noise at edges averages out.
  const double madBlur = BlurredMeanAbsDifference(r.image, ref, 8);
  EXPECT_LT(madBlur, 0.002);
  RecordProperty("mean_abs_diff", std::to_string(mad));
  RecordProperty("mean_abs_diff_8x8", std::to_string(madBlur));
  std::printf("bunny: mean |diff| %.5f, after 8x8 box filter %.5f\n", mad, madBlur);
}

// pa2/pa3 need ajax.obj, which was never published: they must fail by naming the mesh.
TEST(Render, AjaxScenesNameTheMissingMesh) {
  WF_REQUIRE_NORI();
  for (const char* f : {"pa2/ajax-normals.xml", "pa3/ajax-ao.xml", "pa3/ajax-simple.xml"}) {
    try {
      LoadScene(test::NoriDir() + "/scenes/" + f);
      FAIL() << f << " loaded although ajax.obj is missing";
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("ajax.obj"), std::string::npos) << m;
      EXPECT_NE(m.find(std::string(f).substr(4)), std::string::npos) << m;
    }
  }
}

}  // namespace
}  // namespace wf

namespace wf {
namespace {

// Nori's pa4/pa5 scenes render unchanged (tiny and at 1 spp here; tools/compare_references.sh
// renders them at their own settings against Nori's references).
TEST(Render, NoriPathTracingScenesRenderUnchanged) {
  WF_REQUIRE_NORI();
  const char* scenes[] = {"pa4/cbox/cbox-whitted.xml",   "pa4/cbox/cbox-distributed.xml", "pa4/motto/motto-diffuse.xml",
                          "pa4/motto/motto-dielectric.xml", "pa4/logo/logo-diffuse.xml",   "pa4/logo/logo-dielectric.xml",
                          "pa5/cbox/cbox_mats.xml",      "pa5/cbox/cbox_ems.xml",         "pa5/cbox/cbox_mis.xml",
                          "pa5/veach_mi/veach_mats.xml", "pa5/veach_mi/veach_ems.xml",    "pa5/veach_mi/veach_mis.xml",
                          "pa5/table/table_mats.xml",    "pa5/table/table_ems.xml",       "pa5/table/table_mis.xml"};
  for (const char* f : scenes) {
    SCOPED_TRACE(f);
    const SceneDesc scene = LoadScene(test::NoriDir() + "/scenes/" + f);
    RenderSettings s;
    s.width = 40;
    s.height = 30;
    s.spp = 2;
    const RenderResult r = RenderScene(scene, s);
    EXPECT_EQ(r.rejectedSamples, 0u);
    EXPECT_GT(MeanValue(r.image), 0.0);
  }
}

}  // namespace
}  // namespace wf

namespace wf {
namespace {

// Ctrl-C and --time-limit: the render stops between wavefronts and keeps the samples done.
TEST(Render, StopsCleanlyWhenAsked) {
  const SceneDesc scene = LoadScene(test::DataDir() + "/scenes/cbox/cbox.xml");
  RenderSettings s;
  s.width = s.height = 32;
  s.spp = 16;
  s.wavefrontSize = 1000;
  int asked = 0;
  s.shouldStop = [&] { return ++asked >= 3; };
  const RenderResult r = RenderScene(scene, s);
  EXPECT_TRUE(r.stoppedEarly);
  EXPECT_EQ(r.samples, 3000u);  // the first wavefront always runs, then two more asks
  EXPECT_EQ(r.plannedSamples, 32u * 32u * 16u);
  EXPECT_GT(MeanValue(r.image), 0.0);
  for (size_t i = 0; i < r.image.PixelCount() * 3; ++i) ASSERT_TRUE(std::isfinite(r.image.Data()[i]));
}

// The fixed-offset knob (for the accuracy-versus-time table): a negative or NaN offset is an
// error; a large one visibly moves every ray off its surface (light leaks, lost contact
// shadows); the default error-bounded offset is what every other test renders with.
TEST(Render, FixedRayOffsetKnob) {
  const SceneDesc scene = LoadScene(test::DataDir() + "/scenes/cbox/cbox.xml");
  RenderSettings s;
  s.width = 32;
  s.height = 32;
  s.spp = 4;
  s.fixedRayOffset = -1.0f;
  EXPECT_THROW(RenderScene(scene, s), Error);
  s.fixedRayOffset = NAN;
  EXPECT_THROW(RenderScene(scene, s), Error);
  s.fixedRayOffset = 0.0f;
  const double bounded = MeanValue(RenderScene(scene, s).image);
  s.fixedRayOffset = 1e-3f;  // tiny next to a 550-unit box: the same picture up to noise
  const double small = MeanValue(RenderScene(scene, s).image);
  s.fixedRayOffset = 30.0f;  // 5% of the box
  const double large = MeanValue(RenderScene(scene, s).image);
  EXPECT_NEAR(small / bounded, 1.0, 0.02);
  EXPECT_GT(std::fabs(large / bounded - 1.0), 0.05);
}

}  // namespace
}  // namespace wf
