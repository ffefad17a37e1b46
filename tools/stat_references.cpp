// ttest references by deterministic quadrature (see ExpectedLuminanceWeight in stat_runner.h).
// The sampled weights of a BSDF average to the integral of f |cos theta_o| over the directions
// it can sample, so the integral of Eval, computed without Sample, is the reference: a ttest
// built on it checks that Sample's weights and Eval agree, and Eval is itself checked against
// Nori's published microfacet references.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/bsdf.h"
#include "core/error.h"
#include "tools/stat_quadrature.h"
#include "tools/stat_runner.h"

namespace wf {
namespace {

// Exact dielectric Fresnel term in double, independent of the kernels' float code; etaI and
// etaT receive the IORs on wi's side and on the other side.
double FresnelExact(double cosI, double extIOR, double intIOR, double& etaI, double& etaT) {
  etaI = cosI >= 0 ? extIOR : intIOR;
  etaT = cosI >= 0 ? intIOR : extIOR;
  if (extIOR == intIOR) return 0;
  const double c = std::min(1.0, std::fabs(cosI)), eta = etaI / etaT;
  const double cos2T = 1 - eta * eta * (1 - c * c);
  if (cos2T <= 0) return 1;
  const double cosT = std::sqrt(cos2T);
  const double rs = (etaI * c - etaT * cosT) / (etaI * c + etaT * cosT);
  const double rp = (etaT * c - etaI * cosT) / (etaT * c + etaI * cosT);
  return 0.5 * (rs * rs + rp * rp);
}

// The expected luminance weight of a delta BSDF in closed form (quadrature cannot see a Dirac
// lobe): the test reference a new delta BSDF adds here.
double ExpectedDeltaWeight(const BsdfDesc& b, Vec3 wi) {
  double etaI = 1, etaT = 1;
  switch (b.type) {
    case BsdfType::kMirror:
      return wi.z > 0 ? double(Luminance(Color3(1.0f))) : 0.0;
    case BsdfType::kDielectric: {
      const double F = FresnelExact(wi.z, b.extIOR, b.intIOR, etaI, etaT);
      return F + (1 - F) * (etaI / etaT) * (etaI / etaT);
    }
    default:
      throw Error(fmt::format("no closed-form ttest reference for the delta bsdf '{}'", BsdfTypeName(b.type)));
  }
}

}  // namespace

double ExpectedLuminanceWeight(const BsdfDesc& b, Vec3 wi) {
  wi = Normalize(wi);
  if (IsDeltaBsdf(b.type)) return ExpectedDeltaWeight(b, wi);
  // An index-matched rough dielectric is a pass-through Dirac (core/bsdf_common-inl.h).
  if (b.type == BsdfType::kRoughDielectric && std::fabs(b.intIOR - b.extIOR) <= 1e-5 * std::max(b.intIOR, b.extIOR))
    return 1;
  if (!IsTransmissiveBsdf(b.type) && wi.z <= 0) return 0;  // one-sided
  // Both hemispheres (the one-sided BSDFs are 0 below), each integrated on its own so that the
  // horizon, where the integrand kinks, is a panel end.
  const BsdfFeatures features = FindBsdfFeatures(b, wi);
  const DirectionBatch g = LuminanceTimesCos(b, wi);
  double sum = IntegrateDirections(g, wi, features, 0, 1, 0, 2 * M_PI);
  if (IsTransmissiveBsdf(b.type)) sum += IntegrateDirections(g, wi, features, -1, 0, 0, 2 * M_PI);
  return sum;
}

std::vector<double> ComputeTTestReferences(const TestDesc& t) {
  if (t.type != "ttest") throw Error(t.file + ": --compute-references needs a ttest file");
  if (!t.scenes.empty())
    throw Error(
        fmt::format("{}: has {} scene cases; references by quadrature exist only for BSDF "
                    "cases",
                    t.file, t.scenes.size()));
  std::vector<double> refs;
  for (const BsdfDesc& b : t.bsdfs)
    for (float angle : t.angles) {
      const double theta = double(angle) * M_PI / 180.0;
      refs.push_back(
          ExpectedLuminanceWeight(b, Vec3(float(std::sin(theta)), 0.0f, float(std::cos(theta)))));
    }
  return refs;
}

}  // namespace wf
