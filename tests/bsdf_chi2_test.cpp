// Chi-square goodness of fit of every non-Dirac BSDF's Sample against its Pdf (Nori's
// procedure: 10 x 20 cells over the whole sphere, 10^6 samples, zero-weight samples dropped,
// pooled cells, Sidak-corrected significance; expected counts by the graded quadrature of
// tools/stat_quadrature.h), 5 random incident directions per case, plus grazing ones; and the
// discrete checks of the Dirac BSDFs: the reflected fraction of the dielectric equals the exact
// Fresnel term within binomial noise, and the directions are exact.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "core/bsdf.h"
#include "tools/analysis/chi2_test.h"
#include "core/rng.h"
#include "tools/analysis/t_test.h"
#include "tests/bsdf_cases.h"
#include "tools/stat_runner.h"

namespace wf {
namespace {

using test::CaseName;

constexpr int kDirectionsPerCase = 5;

/// One chi-square case: a BSDF and the hemisphere its random wi come from.
struct Chi2Case {
  BsdfDesc bsdf;
  bool inside = false;  // wi below the surface (cos theta uniform in (-1, 0))
  std::string name;
};
void PrintTo(const Chi2Case& c, std::ostream* os) { *os << c.name; }

Chi2Case Case(BsdfDesc b, bool inside = false) {
  return {b, inside, CaseName(b) + (inside ? "_inside" : "")};
}

std::vector<Chi2Case> AllCases() {
  std::vector<Chi2Case> c = {
      Case(test::Diffuse(Color3(0.5f))),
      Case(test::Diffuse(Color3(0.2f, 0.7f, 0.9f))),
      // The three of pa5/tests/chi2test-microfacet.xml.
      Case(test::Microfacet(0.1f, 1.33f, 1.01f, Color3(0.0f))),
      Case(test::Microfacet(0.3f, 1.5f, 1.01f, Color3(0.2f, 0.1f, 0.6f))),
      Case(test::Microfacet(0.6f, 1.8f, 1.3f, Color3(0.4f, 0.2f, 0.3f))),
      Case(test::Microfacet(0.05f, 1.5046f, 1.000277f, Color3(0.0f))),
      Case(test::Microfacet(0.05f, 1.5046f, 1.000277f, Color3(0.5f))),
      Case(test::Microfacet(0.2f, 1.5046f, 1.000277f, Color3(0.0f))),
      Case(test::Microfacet(0.6f, 1.5046f, 1.000277f, Color3(0.5f))),
  };
  for (float alpha : {0.1f, 0.3f, 0.6f})
    for (float ior : {1.5f, 1.33f})
      for (bool inside : {false, true})
        c.push_back(Case(test::RoughDielectric(alpha, ior, 1.0f), inside));
  return c;
}

// Grazing incidence, where lobes pile up at the horizon (a cell border).
std::vector<Chi2Case> GrazingCases() {
  return {Case(test::Microfacet(0.1f, 1.5f, 1.0f, Color3(0.0f))),
          Case(test::Microfacet(0.3f, 1.5f, 1.0f, Color3(0.5f))),
          Case(test::RoughDielectric(0.1f, 1.5f, 1.0f)),
          Case(test::RoughDielectric(0.1f, 1.5f, 1.0f), true),
          Case(test::RoughDielectric(0.3f, 1.33f, 1.0f), true)};
}
constexpr float kGrazingCos[] = {0.01f, 0.002f};

const int kChi2TestCount =
    int(AllCases().size()) * kDirectionsPerCase + int(GrazingCases().size()) * 2;

Chi2Result RunAndReport(const Chi2Case& c, Vec3 wi, uint64_t seed) {
  Chi2Options o;
  o.testCount = kChi2TestCount;
  o.seed = seed;
  const Chi2Result r = Chi2TestBsdf(c.bsdf, wi, o);
  std::printf("%s wi=(%.3f, %.3f, %.4f): %s\n", c.name.c_str(), wi.x, wi.y, wi.z,
              r.summary.c_str());
  EXPECT_TRUE(r.pass) << c.name << " wi=(" << wi.x << ", " << wi.y << ", " << wi.z
                      << "): " << r.summary;
  // The pdf integrates to the accepted fraction (mass is lost to samples below the surface
  // and to backfacing microfacets); 2e-3 covers binomial noise and quadrature error.
  const double accepted = double(r.sampleCount - r.rejected) / double(r.sampleCount);
  EXPECT_NEAR(r.pdfMass, accepted, 2e-3) << c.name;
  return r;
}

// Nori's random incident direction: cos theta uniform (here on the chosen side), phi uniform.
Vec3 RandomIncident(SequenceRng& rng, bool inside) {
  const float cosTheta = inside ? -rng.Next() : rng.Next();
  const float sinTheta = std::sqrt(std::max(0.0f, 1 - cosTheta * cosTheta));
  const float phi = 2 * kPi * rng.Next();
  return {std::cos(phi) * sinTheta, std::sin(phi) * sinTheta, cosTheta};
}

class BsdfChi2 : public testing::TestWithParam<Chi2Case> {};

TEST_P(BsdfChi2, SampleMatchesPdf) {
  const Chi2Case& c = GetParam();
  SequenceRng directions(std::hash<std::string>()(c.name) & 0xffff, 1);
  for (int k = 0; k < kDirectionsPerCase; ++k)
    RunAndReport(c, RandomIncident(directions, c.inside), 1000 + k);
}

class BsdfChi2Grazing : public testing::TestWithParam<Chi2Case> {};

TEST_P(BsdfChi2Grazing, SampleMatchesPdf) {
  const Chi2Case& c = GetParam();
  for (float z : kGrazingCos) {
    const float s = std::sqrt(1 - z * z);
    RunAndReport(c, Vec3(0.6f * s, 0.8f * s, c.inside ? -z : z), 77);
  }
}

INSTANTIATE_TEST_SUITE_P(Grazing, BsdfChi2Grazing, testing::ValuesIn(GrazingCases()),
                         [](const auto& info) { return info.param.name; });

INSTANTIATE_TEST_SUITE_P(AllBsdfs, BsdfChi2, testing::ValuesIn(AllCases()),
                         [](const auto& info) { return info.param.name; });

// ---- Dirac BSDFs: discrete checks.

// Exact Fresnel in double, written independently of the kernels (same physics, other code).
double FresnelReference(double cosI, double extIOR, double intIOR) {
  if (cosI < 0) {
    std::swap(extIOR, intIOR);
    cosI = -cosI;
  }
  const double eta = extIOR / intIOR, sin2T = eta * eta * (1 - cosI * cosI);
  if (sin2T >= 1) return 1;
  const double cosT = std::sqrt(1 - sin2T);
  const double rs = (extIOR * cosI - intIOR * cosT) / (extIOR * cosI + intIOR * cosT);
  const double rp = (intIOR * cosI - extIOR * cosT) / (intIOR * cosI + extIOR * cosT);
  return 0.5 * (rs * rs + rp * rp);
}

TEST(BsdfDiscrete, MirrorDirectionIsExact) {
  SequenceRng rng(3);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 wi = RandomIncident(rng, false);
    const BsdfSample s = SampleBsdf(test::Mirror(), wi, {rng.Next(), rng.Next()});
    EXPECT_EQ(s.wo, Vec3(-wi.x, -wi.y, wi.z));
    EXPECT_EQ(s.weight, Color3(1.0f));
    EXPECT_EQ(s.pdf, 0.0f);
    EXPECT_EQ(s.eta, 1.0f);
    EXPECT_TRUE(s.isDelta);
    EXPECT_EQ(EvalBsdf(test::Mirror(), wi, s.wo), Color3(0.0f));
    EXPECT_EQ(PdfBsdf(test::Mirror(), wi, s.wo), 0.0f);
  }
}

// Reflected fraction against F within binomial noise (Sidak over all directions), plus the
// deterministic version: u1 just below F reflects, just above refracts.
TEST(BsdfDiscrete, DielectricReflectsWithFresnelProbability) {
  const BsdfDesc glassCases[] = {test::Dielectric(1.5046f, 1.000277f),
                                 test::Dielectric(1.33f, 1.0f), test::Dielectric(1.0f, 1.5f)};
  const int kAngles = 7, kSamples = 100'000;
  // Four standard deviations: two-sided p = 6.3e-5, below the Sidak level of the 42 checks.
  ASSERT_LT(6.4e-5, SidakSignificance(0.01, 3 * 2 * kAngles));
  SequenceRng rng(11);
  for (const BsdfDesc& b : glassCases)
    for (int side = 0; side < 2; ++side)
      for (int a = 0; a < kAngles; ++a) {
        const double theta = (0.5 + a) / kAngles * (M_PI / 2);
        const Vec3 wi = test::DirectionAt(side ? M_PI - theta : theta);
        const double F = FresnelReference(wi.z, b.extIOR, b.intIOR);
        int reflected = 0;
        for (int i = 0; i < kSamples; ++i) {
          const BsdfSample s = SampleBsdf(b, wi, {rng.Next(), rng.Next()});
          const bool isReflection = (s.wo.z > 0) == (wi.z > 0);
          reflected += isReflection;
          ASSERT_TRUE(s.isDelta);
          ASSERT_EQ(s.pdf, 0.0f);
        }
        const double sd = std::sqrt(kSamples * F * (1 - F));
        const std::string at = CaseName(b) + " theta=" + std::to_string(theta) +
                               (side ? " inside" : " outside") + " F=" + std::to_string(F);
        EXPECT_LE(std::fabs(reflected - kSamples * F), 4 * sd + 1)
            << at << " reflected " << reflected;
        if (F > 1e-4 && F < 1 - 1e-4) {
          EXPECT_GT(SampleBsdf(b, wi, {float(F - 1e-4), 0.5f}).wo.z * wi.z, 0) << at;
          EXPECT_LT(SampleBsdf(b, wi, {float(F + 1e-4), 0.5f}).wo.z * wi.z, 0) << at;
        }
      }
}

// Directions and weights of both lobes against Snell's law, from both sides.
TEST(BsdfDiscrete, DielectricDirectionsAndWeights) {
  const BsdfDesc b = test::Dielectric(1.5f, 1.0f);
  for (int side = 0; side < 2; ++side)
    for (double theta = 0; theta < M_PI / 2; theta += 0.05) {
      const Vec3 wi = test::DirectionAt(side ? M_PI - theta : theta);
      const double etaI = side ? 1.5 : 1.0, etaT = side ? 1.0 : 1.5;
      const BsdfSample r = SampleBsdf(b, wi, {0.0f, 0.5f});  // u1 = 0 < F: reflection
      EXPECT_NEAR(r.wo.x, -wi.x, 1e-6f);
      EXPECT_NEAR(r.wo.z, wi.z, 1e-6f);
      EXPECT_EQ(r.weight, Color3(1.0f));
      EXPECT_EQ(r.eta, 1.0f);
      const BsdfSample t = SampleBsdf(b, wi, {0x1.fffffep-1f, 0.5f});  // refraction unless TIR
      const double sinT = etaI / etaT * std::sin(theta);
      if (sinT >= 1) {
        EXPECT_NEAR(t.wo.z, wi.z, 1e-6f) << "total internal reflection at theta " << theta;
        EXPECT_EQ(t.weight, Color3(1.0f));
        continue;
      }
      EXPECT_NEAR(t.wo.x, -sinT, 2e-6);
      EXPECT_NEAR(t.wo.y, 0, 1e-7);
      EXPECT_NEAR(t.wo.z, (side ? 1 : -1) * std::sqrt(1 - sinT * sinT), 2e-6);
      EXPECT_NEAR(t.weight.r, (etaI / etaT) * (etaI / etaT), 1e-6);
      EXPECT_NEAR(t.eta, etaT / etaI, 1e-6);
    }
}

}  // namespace
}  // namespace wf
