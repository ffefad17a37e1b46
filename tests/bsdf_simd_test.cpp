// The SIMD batch BSDF entry points against the one-lane scalar API, on every Highway target
// that is compiled in and runs on this CPU, for every BSDF type, with lanes of one call
// belonging to different materials (per-lane parameters), hard directions and hard samples.

#include <gtest/gtest.h>
#include <hwy/highway.h>
#include <hwy/targets.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "core/bsdf.h"
#include "core/bsdf_simd.h"
#include "core/rng.h"
#include "tests/bsdf_cases.h"

namespace wf {
namespace {

using test::CaseName;

// Materials of each type that share one batch, lane i using materials[i % size].
std::vector<BsdfDesc> Materials(BsdfType type) {
  switch (type) {
    case BsdfType::kDiffuse:
      return {test::Diffuse(Color3(0.5f)), test::Diffuse(Color3(0.1f, 0.7f, 1.0f))};
    case BsdfType::kMirror:
      return {test::Mirror()};
    case BsdfType::kDielectric:
      return {test::Dielectric(1.5046f, 1.000277f), test::Dielectric(1.0f, 1.5f),
              test::Dielectric(1.33f, 1.33f)};
    case BsdfType::kMicrofacet:
      return {test::Microfacet(0.1f, 1.5046f, 1.000277f, Color3(0.5f)),
              test::Microfacet(1e-4f, 1.8f, 1.3f, Color3(0.0f)),
              test::Microfacet(1.0f, 1.0f, 1.5f, Color3(0.4f, 0.2f, 0.3f))};
    case BsdfType::kRoughDielectric:
      return {test::RoughDielectric(0.3f, 1.5f, 1.0f), test::RoughDielectric(1e-4f, 1.33f, 1.0f),
              test::RoughDielectric(1.0f, 1.0f, 1.5f), test::RoughDielectric(0.1f, 1.2f, 1.2f)};
  }
  return {};
}

// Per-lane parameter columns of a batch.
struct Columns {
  std::vector<float> r, g, b, alpha, intIOR, extIOR;
  BsdfParamColumns View() const {
    return {r.data(), g.data(), b.data(), alpha.data(), intIOR.data(), extIOR.data()};
  }
};

Columns MakeColumns(const std::vector<BsdfDesc>& m, size_t n) {
  Columns c;
  for (size_t i = 0; i < n; ++i) {
    const BsdfDesc& b = m[i % m.size()];
    const Color3 col = b.colour;
    c.r.push_back(col.r);
    c.g.push_back(col.g);
    c.b.push_back(col.b);
    c.alpha.push_back(b.alpha);
    c.intIOR.push_back(b.intIOR);
    c.extIOR.push_back(b.extIOR);
  }
  return c;
}

bool Near(float a, float b, float rel) {
  return std::fabs(a - b) <= rel * std::max(1.0f, std::fabs(b));
}

constexpr BsdfType kTypes[] = {BsdfType::kDiffuse, BsdfType::kMirror, BsdfType::kDielectric,
                               BsdfType::kMicrofacet, BsdfType::kRoughDielectric};

// Targets with and without FMA round differently, so results cannot be bitwise equal: weights
// and pdfs agree to 1e-4 relative (exp() amplifies the Beckmann exponent's rounding; measured:
// 1.6e-5 on AVX2 and AVX3, 0 on the targets without FMA), directions to 1e-5. A sample whose u1
// lies within rounding of a lobe boundary (u1 vs F or ks) or whose wo grazes the surface can take
// the other branch on another target; at most 1 in 1000 lanes may do so.
TEST(BsdfSimd, BatchMatchesScalarOnEveryTarget) {
  SequenceRng rng(17);
  const size_t n = 4099;  // not a multiple of any vector length: the tail runs one lane
  std::vector<float> ix(n), iy(n), iz(n), u1(n), u2(n), ox(n), oy(n), oz(n);
  const float hardU[] = {0.0f, 0x1p-24f, 0.5f, 0x1.fffffep-1f};
  for (size_t i = 0; i < n; ++i) {
    const float z = i % 7 == 0 ? (i % 2 ? 1e-7f : -1e-6f) : 2 * rng.Next() - 1;
    const float s = std::sqrt(std::max(0.0f, 1 - z * z)), phi = 2 * kPi * rng.Next();
    ix[i] = s * std::cos(phi), iy[i] = s * std::sin(phi), iz[i] = z;
    u1[i] = i % 11 == 0 ? hardU[i / 11 % 4] : rng.Next();
    u2[i] = i % 13 == 0 ? hardU[i / 13 % 4] : rng.Next();
    const float zo = 2 * rng.Next() - 1, so = std::sqrt(std::max(0.0f, 1 - zo * zo));
    const float po = 2 * kPi * rng.Next();
    ox[i] = so * std::cos(po), oy[i] = so * std::sin(po), oz[i] = zo;
  }
  std::vector<float> wx(n), wy(n), wz(n), wr(n), wg(n), wb(n), pdf(n), eta(n);
  std::vector<uint8_t> delta(n);
  const BsdfSampleColumns out{wx.data(), wy.data(),  wz.data(),  wr.data(),   wg.data(),
                              wb.data(), pdf.data(), eta.data(), delta.data()};
  std::vector<float> fr(n), fg(n), fb(n), ep(n);

  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  for (int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    EXPECT_EQ(BsdfBatchTarget(), target) << hwy::TargetName(target);
    for (BsdfType type : kTypes) {
      const std::vector<BsdfDesc> materials = Materials(type);
      const Columns cols = MakeColumns(materials, n);
      SampleBsdfBatch(type, cols.View(), ix.data(), iy.data(), iz.data(), u1.data(), u2.data(), out,
                      n);
      EvalBsdfBatch(type, cols.View(), ix.data(), iy.data(), iz.data(), ox.data(), oy.data(),
                    oz.data(), fr.data(), fg.data(), fb.data(), ep.data(), n);
      size_t branchFlips = 0, failures = 0;
      float maxRel = 0;  // largest relative weight / pdf / f difference, for the log
      for (size_t i = 0; i < n && failures < 5; ++i) {
        const BsdfDesc& b = materials[i % materials.size()];
        const Vec3 wi(ix[i], iy[i], iz[i]);
        const BsdfSample s = SampleBsdf(b, wi, {u1[i], u2[i]});
        const bool sameBranch = Near(wx[i], s.wo.x, 1e-5f) && Near(wy[i], s.wo.y, 1e-5f) &&
                                Near(wz[i], s.wo.z, 1e-5f) && (wr[i] == 0) == IsBlack(s.weight);
        if (!sameBranch) {
          ++branchFlips;
          continue;
        }
        const bool ok = Near(wr[i], s.weight.r, 1e-4f) && Near(wg[i], s.weight.g, 1e-4f) &&
                        Near(wb[i], s.weight.b, 1e-4f) && Near(pdf[i], s.pdf, 1e-4f) &&
                        eta[i] == s.eta && (delta[i] != 0) == s.isDelta;
        const Vec3 wo(ox[i], oy[i], oz[i]);
        const Color3 f = EvalBsdf(b, wi, wo);
        const auto rel = [](float a, float r) {
          return std::fabs(a - r) / std::max(1.0f, std::fabs(r));
        };
        maxRel = std::max({maxRel, rel(wr[i], s.weight.r), rel(pdf[i], s.pdf), rel(fr[i], f.r),
                           rel(ep[i], PdfBsdf(b, wi, wo))});
        const bool evalOk = Near(fr[i], f.r, 1e-4f) && Near(fg[i], f.g, 1e-4f) &&
                            Near(fb[i], f.b, 1e-4f) && Near(ep[i], PdfBsdf(b, wi, wo), 1e-4f);
        if (!ok || !evalOk) {
          ++failures;
          ADD_FAILURE() << hwy::TargetName(target) << " " << CaseName(b) << " lane " << i << " wi=("
                        << wi.x << ", " << wi.y << ", " << wi.z << ") u=(" << u1[i] << ", " << u2[i]
                        << "): batch weight " << wr[i] << " pdf " << pdf[i] << " eta " << eta[i]
                        << " f " << fr[i] << " epdf " << ep[i] << " vs scalar " << s.weight.r << " "
                        << s.pdf << " " << s.eta << " f " << f.r << " epdf " << PdfBsdf(b, wi, wo);
        }
      }
      std::printf("%-8s %-16s max relative difference %.2g, branch flips %zu of %zu\n",
                  hwy::TargetName(target), BsdfTypeName(type), maxRel, branchFlips, n);
      EXPECT_LE(branchFlips, n / 1000) << hwy::TargetName(target) << " " << BsdfTypeName(type);
    }
  }
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace
}  // namespace wf
