// The inputs that break renderers, for every BSDF: grazing wi and wo (cos < 1e-6), roughness
// 1e-4 and 1, index-matched interfaces, extIOR > intIOR, total internal reflection, wi exactly
// on the normal, wo below the surface, samples 0 and 1 - 2^-24, directions of length 1 +- 1e-4.
// Asserted: no NaN/Inf, nothing negative, eval |cos| / pdf equals the sample weight for the
// non-Dirac lobes, reciprocity (eta^2-scaled for refraction), and bounded energy.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/bsdf.h"
#include "core/rng.h"
#include "tests/bsdf_cases.h"

namespace wf {
namespace {

using test::CaseName;

constexpr float kOneMinusEps = 0x1.fffffep-1f;

std::vector<BsdfDesc> HardBsdfs() {
  std::vector<BsdfDesc> b = {test::Diffuse(Color3(0.5f)), test::Diffuse(Color3(1.0f)),
                             test::Mirror()};
  for (auto [in, ext] : {std::pair{1.5046f, 1.000277f}, {1.0f, 1.0f}, {1.0f, 1.5f}, {1.33f, 1.0f}})
    b.push_back(test::Dielectric(in, ext));
  for (float alpha : {1e-4f, 0.1f, 1.0f})
    for (auto [in, ext] : {std::pair{1.5f, 1.0f}, {1.0f, 1.0f}, {1.0f, 1.5f}}) {
      b.push_back(test::Microfacet(alpha, in, ext, Color3(0.0f)));
      b.push_back(test::Microfacet(alpha, in, ext, Color3(0.5f, 0.2f, 0.0f)));
      b.push_back(test::RoughDielectric(alpha, in, ext));
    }
  return b;
}

// Directions of both hemispheres: grazing, on the normal, past the critical angle of glass
// from inside, ordinary, slightly too long and too short.
std::vector<Vec3> HardDirections() {
  std::vector<Vec3> d;
  for (float z : {1.0f, 1e-7f, 1e-6f, 1e-3f, 0.3f, 0.8f, 0.999f}) {
    const float s = std::sqrt(std::max(0.0f, 1 - z * z));
    d.push_back({s, 0, z});
    d.push_back({-0.6f * s, 0.8f * s, -z});  // mirror image below, other azimuth
  }
  d.push_back(Vec3(0.3f, 0.4f, std::sqrt(0.75f)) * (1 + 1e-4f));
  d.push_back(Vec3(-0.8f, 0.0f, -0.6f) * (1 - 1e-4f));
  d.push_back(Vec3(0, 0, 1) * (1 + 1e-4f));
  return d;
}

const float kHardSamples[] = {0.0f, 0x1p-24f, 0.25f, 0.5f, 0.9f, kOneMinusEps};

// Is a transmitted pair (wi and wo on opposite sides of the surface)?
bool Crossed(Vec3 wi, Vec3 wo) { return (wi.z > 0) != (wo.z > 0); }

// Relative tolerance of "Sample equals Eval/Pdf": float rounding for diffuse, 1e-3 for the
// microfacet lobes (grazing Fresnel and G1 are steep in wi.h) plus the following. Sample evaluates
// its microfacet lobes at the h it sampled; Eval and Pdf recompute h from the float pair, which
// fixes h only to ~6e-8 / |H| radians with H = wi + wo (reflection) or (eta_i wi + eta_o wo) /
// eta_max (refraction). The Beckmann exponent amplifies that by ~2 tan(theta_h) / alpha^2, hence
// 2e-6 / (alpha |H|), and the Jacobian's wo.h ~ |H| / 2 by 1 / |H|, hence 4e-7 / |H|^2. Grazing,
// nearly opposite pairs have |H| ~ 1e-4: no float pair pins down their half vector, and the check
// is skipped (the function returns a negative tolerance).
float ConsistencyTolerance(const BsdfDesc& b, Vec3 wi, Vec3 wo) {
  if (b.type != BsdfType::kMicrofacet && b.type != BsdfType::kRoughDielectric) return 1e-5f;
  wi = Normalize(wi);
  float etaI = 1, etaO = 1;
  if (Crossed(wi, wo)) {
    etaI = wi.z > 0 ? b.extIOR : b.intIOR;
    etaO = wo.z > 0 ? b.extIOR : b.intIOR;
  }
  const float h = Length(wi * etaI + wo * etaO) / std::max(etaI, etaO);
  const float tol = 1e-3f + 2e-6f / (std::max(b.alpha, 1e-6f) * h) + 4e-7f / (h * h);
  return tol < 0.05f ? tol : -1.0f;
}

void ExpectSane(const BsdfSample& s, const std::string& at) {
  ASSERT_TRUE(IsFinite(s.wo) && IsFinite(s.weight) && std::isfinite(s.pdf) && std::isfinite(s.eta))
      << at;
  EXPECT_TRUE(s.weight.r >= 0 && s.weight.g >= 0 && s.weight.b >= 0) << at;
  EXPECT_GE(s.pdf, 0.0f) << at;
  EXPECT_GT(s.eta, 0.0f) << at;
  if (!IsBlack(s.weight)) {
    EXPECT_NEAR(Length(s.wo), 1.0f, 2e-4f) << at;
    if (!s.isDelta) {
      EXPECT_GT(s.pdf, 0.0f) << at;
    }
  }
}

// Every hard BSDF x direction x sample pair: sanity, and Sample consistent with Eval and Pdf.
TEST(BsdfHardCases, SamplesFiniteAndConsistentWithEvalPdf) {
  int checked = 0, illConditioned = 0;
  for (const BsdfDesc& b : HardBsdfs())
    for (Vec3 wi : HardDirections())
      for (float u1 : kHardSamples)
        for (float u2 : kHardSamples) {
          const BsdfSample s = SampleBsdf(b, wi, {u1, u2});
          const std::string at = CaseName(b) + " wi=(" + std::to_string(wi.x) + ", " +
                                 std::to_string(wi.y) + ", " + std::to_string(wi.z) + ") u=(" +
                                 std::to_string(u1) + ", " + std::to_string(u2) + ")";
          ExpectSane(s, at);
          if (IsDeltaBsdf(b.type)) {
            EXPECT_TRUE(s.isDelta) << at;
          }
          if (s.isDelta) continue;
          const float pdf = PdfBsdf(b, wi, s.wo);
          const Color3 f = EvalBsdf(b, wi, s.wo);
          if (IsBlack(s.weight)) {
            // Invalid samples have pdf 0; a valid one has weight 0 only where f is 0 (e.g. a
            // black microfacet: kd = 0 and F = 0 at an index-matched interface).
            EXPECT_TRUE(s.pdf == 0 || IsBlack(f)) << at << " pdf " << s.pdf;
            continue;
          }
          const float tol = ConsistencyTolerance(b, wi, s.wo);
          if (tol < 0) {
            ++illConditioned;
            continue;
          }
          ++checked;
          EXPECT_NEAR(pdf, s.pdf, tol * s.pdf) << at;
          ASSERT_GT(pdf, 0.0f) << at;
          const Color3 w = f * (std::fabs(s.wo.z) / pdf);
          for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(w[c], s.weight[c], tol * std::max(1.0f, s.weight[c])) << at << " c" << c;
        }
  std::printf("consistency checked for %d samples, %d ill-conditioned skipped\n", checked,
              illConditioned);
  EXPECT_GT(checked, 5000);  // the grazing directions make up a quarter of the hard cases
}

// Eval and Pdf for arbitrary pairs, including below-surface, grazing and opposite directions.
TEST(BsdfHardCases, EvalPdfFiniteNonNegative) {
  const std::vector<Vec3> dirs = HardDirections();
  for (const BsdfDesc& b : HardBsdfs())
    for (Vec3 wi : dirs)
      for (Vec3 wo : dirs)
        for (Vec3 o : {wo, -wo, Vec3(-wi.x, -wi.y, wi.z), -wi}) {
          const Color3 f = EvalBsdf(b, wi, o);
          const float pdf = PdfBsdf(b, wi, o);
          const std::string at = CaseName(b) + " wi.z=" + std::to_string(wi.z) + " wo=(" +
                                 std::to_string(o.x) + ", " + std::to_string(o.z) + ")";
          ASSERT_TRUE(IsFinite(f) && std::isfinite(pdf)) << at;
          EXPECT_TRUE(f.r >= 0 && f.g >= 0 && f.b >= 0 && pdf >= 0) << at;
          if (IsDeltaBsdf(b.type)) {
            EXPECT_TRUE(IsBlack(f) && pdf == 0) << at;
          }
          // One-sided BSDFs are 0 below the surface; transmissive ones have no density across
          // an index-matched interface other than the Dirac.
          if (!IsTransmissiveBsdf(b.type) && (wi.z <= 0 || o.z <= 0)) {
            EXPECT_TRUE(IsBlack(f)) << at;
          }
        }
}

// f(wi, wo) = f(wo, wi) for reflection; f(wi, wo) / eta_i^2 = f(wo, wi) / eta_o^2 for the
// rough dielectric's transmission (radiance transport).
TEST(BsdfHardCases, Reciprocity) {
  SequenceRng rng(21);
  for (const BsdfDesc& b : HardBsdfs()) {
    if (IsDeltaBsdf(b.type)) continue;
    for (int i = 0; i < 2000; ++i) {
      const auto dir = [&](bool anySide) {
        const float z = anySide ? 2 * rng.Next() - 1 : rng.Next();
        const float s = std::sqrt(std::max(0.0f, 1 - z * z)), phi = 2 * kPi * rng.Next();
        return Vec3(s * std::cos(phi), s * std::sin(phi), z);
      };
      const bool both = IsTransmissiveBsdf(b.type);
      const Vec3 wi = dir(both), wo = dir(both);
      const Color3 f1 = EvalBsdf(b, wi, wo), f2 = EvalBsdf(b, wo, wi);
      float scale = 1;  // f2 / f1 expected
      if (Crossed(wi, wo)) {
        const float etaI = wi.z > 0 ? b.extIOR : b.intIOR, etaO = wo.z > 0 ? b.extIOR : b.intIOR;
        scale = (etaO * etaO) / (etaI * etaI);
      }
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(f2[c], f1[c] * scale, 2e-4f * std::max(1.0f, f2[c]))
            << CaseName(b) << " wi.z=" << wi.z << " wo.z=" << wo.z;
    }
  }
}

// Mean sampled weight over many samples: the fraction of energy kept. At most 1 (+ 4 sigma)
// for every BSDF and direction, in the importance form (refracted weights times eta^2, i.e.
// without the radiance scaling, which legitimately exceeds 1 out of a dense medium). For the
// microfacet this is its directional albedo: kd + ks * specular albedo <= 1.
TEST(BsdfHardCases, EnergyBounded) {
  constexpr int kSamples = 20000;
  for (const BsdfDesc& b : HardBsdfs())
    for (Vec3 wi : HardDirections()) {
      SequenceRng rng(5);
      double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0};
      for (int i = 0; i < kSamples; ++i) {
        const BsdfSample s = SampleBsdf(b, wi, {rng.Next(), rng.Next()});
        const float importance = s.eta * s.eta;  // 1 for reflection
        for (int c = 0; c < 3; ++c) {
          const double w = s.weight[c] * importance;
          sum[c] += w;
          sum2[c] += w * w;
        }
      }
      for (int c = 0; c < 3; ++c) {
        const double mean = sum[c] / kSamples;
        const double sd = std::sqrt(std::max(0.0, sum2[c] / kSamples - mean * mean) / kSamples);
        EXPECT_LE(mean, 1.0 + 4 * sd + 1e-5)
            << CaseName(b) << " wi=(" << wi.x << ", " << wi.y << ", " << wi.z << ") channel " << c;
      }
    }
}

// Index matched (intIOR = extIOR): both dielectrics let the ray pass straight on.
TEST(BsdfHardCases, IndexMatchedPassesStraightThrough) {
  for (const BsdfDesc& b :
       {test::Dielectric(1.0f, 1.0f), test::Dielectric(1.33f, 1.33f),
        test::RoughDielectric(0.3f, 1.0f, 1.0f), test::RoughDielectric(1.0f, 1.5f, 1.5f)})
    for (Vec3 wi : {Vec3(0, 0, 1), Vec3(0.6f, 0, 0.8f), Vec3(0.6f, 0, -0.8f),
                    Vec3(0.6f, 0.8f, 1e-6f), Vec3(0, -1, -1e-7f)})
      for (float u : kHardSamples) {
        const BsdfSample s = SampleBsdf(b, wi, {u, u});
        EXPECT_NEAR(s.wo.x, -wi.x, 1e-6f) << CaseName(b);
        EXPECT_NEAR(s.wo.y, -wi.y, 1e-6f) << CaseName(b);
        EXPECT_NEAR(s.wo.z, -wi.z, 1e-6f) << CaseName(b);
        EXPECT_EQ(s.weight, Color3(1.0f)) << CaseName(b);
        EXPECT_TRUE(s.isDelta) << CaseName(b);
        EXPECT_EQ(s.pdf, 0.0f);
        EXPECT_EQ(s.eta, 1.0f);
      }
}

// Past the critical angle a smooth dielectric always reflects, with weight 1; a rough one
// reflects almost always at small alpha, and never produces an invalid direction.
TEST(BsdfHardCases, TotalInternalReflection) {
  const Vec3 wi = test::DirectionAt(M_PI - 0.9);  // inside, 51.6 deg > asin(1/1.5) = 41.8 deg
  for (float u : kHardSamples) {
    const BsdfSample s = SampleBsdf(test::Dielectric(1.5f, 1.0f), wi, {u, 0.5f});
    EXPECT_LT(s.wo.z, 0.0f);
    EXPECT_NEAR(s.wo.x, -wi.x, 1e-6f);
    EXPECT_EQ(s.weight, Color3(1.0f));
    EXPECT_EQ(s.eta, 1.0f);
  }
  // Outside with extIOR > intIOR is the same situation seen from the other side.
  const BsdfSample out =
      SampleBsdf(test::Dielectric(1.0f, 1.5f), test::DirectionAt(0.9), {0.99f, 0.5f});
  EXPECT_GT(out.wo.z, 0.0f);
  SequenceRng rng(8);
  int reflected = 0;
  for (int i = 0; i < 10000; ++i) {
    const BsdfSample s =
        SampleBsdf(test::RoughDielectric(1e-4f, 1.5f, 1.0f), wi, {rng.Next(), rng.Next()});
    reflected += s.wo.z < 0 && !IsBlack(s.weight);
  }
  EXPECT_EQ(reflected, 10000);
}

// wi exactly on the normal: the microfacet's G1 is exactly 1 there (tan theta = 0), the
// diffuse and dielectric lobes are symmetric.
TEST(BsdfHardCases, NormalIncidence) {
  const Vec3 n(0, 0, 1);
  const Color3 f = EvalBsdf(test::Microfacet(1e-4f, 1.5f, 1.0f, Color3(0.0f)), n, n);
  // D(n) = 1 / (pi alpha^2), F = 0.04, G = 1: f = D F / (4 cos cos) = 0.04 / (4 pi 1e-8).
  EXPECT_NEAR(f.r, 0.04 / (4 * M_PI * 1e-8), 1e-3 * f.r);
  const BsdfSample t = SampleBsdf(test::Dielectric(1.5f, 1.0f), n, {0.5f, 0.5f});
  EXPECT_EQ(t.wo, Vec3(0, 0, -1));
  EXPECT_NEAR(t.weight.r, 1 / 2.25f, 1e-6f);
  const BsdfSample r = SampleBsdf(test::Dielectric(1.5f, 1.0f), -n, {0.01f, 0.5f});  // F = 0.04
  EXPECT_EQ(r.wo, Vec3(0, 0, -1));  // reflected back inside
}

}  // namespace
}  // namespace wf
