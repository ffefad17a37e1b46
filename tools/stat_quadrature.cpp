// Graded composite Gauss-Legendre quadrature over directions (see stat_quadrature.h).

#include "tools/stat_quadrature.h"

#include <algorithm>
#include <cmath>

#include "core/bsdf.h"
#include "core/bsdf_simd.h"

namespace wf {
namespace {

// Gauss-Legendre points per panel and axis. With the grading below, doubling it and going 6
// levels deeper changes no reference of data/tests by more than 1e-6.
constexpr int kGaussPoints = 10;
// Panels approach every feature geometrically, down to 2^-kRefineLevels (radians, or in u).
constexpr int kRefineLevels = 14;

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton's iteration on P_n, started from the
/// guesses cos(pi (i + 3/4) / (n + 1/2))).
struct GaussRule {
  std::vector<double> x, w;
  explicit GaussRule(int n) {
    for (int i = 0; i < n; ++i) {
      double z = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 1;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = z;  // P_0, P_1, then the three-term recurrence up to P_n
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1);  // P_n'(z)
        const double dz = p1 / dp;
        z -= dz;
        if (std::fabs(dz) < 1e-15) break;
      }
      x.push_back(z);
      w.push_back(2 / ((1 - z * z) * dp * dp));
    }
  }
};

const GaussRule& Rule() {
  static const GaussRule rule(kGaussPoints);
  return rule;
}

// Panel ends of [lo, hi]: lo, hi, and p +- 2^-k for every point p inside.
std::vector<double> Breaks(double lo, double hi, const std::vector<double>& points) {
  std::vector<double> b = {lo, hi};
  for (double p : points) {
    if (p < lo || p > hi) continue;
    b.push_back(p);
    for (int k = 1; k <= kRefineLevels; ++k) {
      const double off = std::ldexp(1.0, -k);
      if (p - off > lo) b.push_back(p - off);
      if (p + off < hi) b.push_back(p + off);
    }
  }
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

// Azimuths (and their 2 pi shifts) where the ring cos theta_o = u meets the lobe plane and the
// kink circles wi.wo = c: sin_i sqrt(1 - u^2) cos(phi - phi_i) + cos_i u = c.
std::vector<double> AzimuthFeatures(Vec3 wi, const BsdfFeatures& f, double u) {
  const double sinI = std::sqrt(double(wi.x) * wi.x + double(wi.y) * wi.y);
  const double phiI = std::atan2(double(wi.y), double(wi.x));
  const double s = std::sqrt(std::max(0.0, (1 - u) * (1 + u)));
  std::vector<double> base = {f.peakPhi, phiI};
  for (double c : f.kinkDots) {
    if (sinI * s <= 0) continue;
    const double q = (c - double(wi.z) * u) / (sinI * s);
    if (std::fabs(q) >= 1) continue;
    base.push_back(phiI + std::acos(q));
    base.push_back(phiI - std::acos(q));
  }
  std::vector<double> all;
  for (double p : base)
    for (int k = -2; k <= 2; ++k) all.push_back(p + 2 * M_PI * k);
  return all;
}

// Constant parameter columns of n lanes for the batch entry points.
struct ParamColumns {
  std::vector<float> r, g, b, alpha, intIOR, extIOR;
  ParamColumns(const BsdfDesc& d, size_t n) {
    r.assign(n, d.colour.r), g.assign(n, d.colour.g), b.assign(n, d.colour.b);
    alpha.assign(n, d.alpha), intIOR.assign(n, d.intIOR), extIOR.assign(n, d.extIOR);
  }
  BsdfParamColumns View() const {
    return {r.data(), g.data(), b.data(), alpha.data(), intIOR.data(), extIOR.data()};
  }
};

// f and pdf of n directions at wi.
void EvalBatch(const BsdfDesc& b, Vec3 wi, size_t n, const float* x, const float* y, const float* z,
               std::vector<float>& f, std::vector<float>& pdf) {
  const ParamColumns p(b, n);
  const std::vector<float> ix(n, wi.x), iy(n, wi.y), iz(n, wi.z);
  f.resize(3 * n);
  pdf.resize(n);
  EvalBsdfBatch(b.type, p.View(), ix.data(), iy.data(), iz.data(), x, y, z, f.data(), f.data() + n,
                f.data() + 2 * n, pdf.data(), n);
}

}  // namespace

// ---- Features: where each BSDF's lobes peak and where its integrands kink.

BsdfFeatures FindBsdfFeatures(const BsdfDesc& b, Vec3 wi) {
  BsdfFeatures f;
  f.peakPhi = std::atan2(double(wi.y), double(wi.x)) + M_PI;
  f.cosPeaks.push_back(0);
  // Without an IOR there is no specular lobe and no Fresnel kink: only the horizon.
  if (!BsdfReads(b.type, BsdfSlot::kIor)) return f;
  const bool outside = wi.z > 0;
  const double etaI = outside ? b.extIOR : b.intIOR, etaT = outside ? b.intIOR : b.extIOR;
  const double cosI = wi.z, eta = etaI / etaT;
  f.cosPeaks.push_back(cosI);  // mirror direction
  if (IsTransmissiveBsdf(b.type)) {
    const double cos2T = 1 - eta * eta * (1 - cosI * cosI);
    if (cos2T > 0) f.cosPeaks.push_back((outside ? -1 : 1) * std::sqrt(cos2T));  // refracted
    f.kinkDots.push_back(-std::min(etaI, etaT) / std::max(etaI, etaT));
  }
  if (etaI > etaT) f.kinkDots.push_back(1 - 2 / (eta * eta));  // 1 - 2 (eta_t / eta_i)^2
  // Rings where a kink circle is tangent to cos theta_o = u: the inner integral kinks there.
  const double thetaI = std::acos(std::clamp(cosI, -1.0, 1.0));
  for (double c : f.kinkDots) {
    const double g = std::acos(std::clamp(c, -1.0, 1.0));
    f.cosPeaks.push_back(std::cos(thetaI + g));
    f.cosPeaks.push_back(std::cos(thetaI - g));
  }
  return f;
}

// ---- Integrands, evaluated through the SIMD batch entry point.

DirectionBatch LuminanceTimesCos(const BsdfDesc& b, Vec3 wi) {
  return [b, wi](size_t n, const float* x, const float* y, const float* z, double* out) {
    std::vector<float> f, pdf;
    EvalBatch(b, wi, n, x, y, z, f, pdf);
    for (size_t i = 0; i < n; ++i)
      out[i] = double(Luminance(Color3(f[i], f[n + i], f[2 * n + i]))) * std::fabs(double(z[i]));
  };
}

DirectionBatch PdfOf(const BsdfDesc& b, Vec3 wi) {
  return [b, wi](size_t n, const float* x, const float* y, const float* z, double* out) {
    std::vector<float> f, pdf;
    EvalBatch(b, wi, n, x, y, z, f, pdf);
    for (size_t i = 0; i < n; ++i) out[i] = double(pdf[i]);
  };
}

// ---- The tensor rule: outer Gauss-Legendre in u over graded panels; for every outer node, the
// ring of directions at that u is integrated in phi over panels graded towards its own features
// (the kink circles cross each ring at other azimuths), all in one batch call.

double IntegrateDirections(const DirectionBatch& g, Vec3 wi, const BsdfFeatures& features,
                           double u0, double u1, double phi0, double phi1) {
  const GaussRule& rule = Rule();
  const std::vector<double> us = Breaks(u0, u1, features.cosPeaks);
  std::vector<float> x, y, z;
  std::vector<double> w, values;
  double sum = 0;
  for (size_t i = 0; i + 1 < us.size(); ++i) {
    const double uMid = 0.5 * (us[i] + us[i + 1]), uHalf = 0.5 * (us[i + 1] - us[i]);
    for (int a = 0; a < kGaussPoints; ++a) {
      // One ring of directions at u, its azimuth panels ending on the ring's features.
      const double u = uMid + uHalf * rule.x[a], s = std::sqrt(std::max(0.0, (1 - u) * (1 + u)));
      const std::vector<double> phis = Breaks(phi0, phi1, AzimuthFeatures(wi, features, u));
      x.clear(), y.clear(), z.clear(), w.clear();
      for (size_t j = 0; j + 1 < phis.size(); ++j) {
        const double pMid = 0.5 * (phis[j] + phis[j + 1]), pHalf = 0.5 * (phis[j + 1] - phis[j]);
        for (int c = 0; c < kGaussPoints; ++c) {
          const double phi = pMid + pHalf * rule.x[c];
          x.push_back(float(s * std::cos(phi)));
          y.push_back(float(s * std::sin(phi)));
          z.push_back(float(u));
          w.push_back(pHalf * rule.w[c]);
        }
      }
      values.resize(x.size());
      g(x.size(), x.data(), y.data(), z.data(), values.data());
      double ring = 0;
      for (size_t j = 0; j < values.size(); ++j) ring += w[j] * values[j];
      sum += uHalf * rule.w[a] * ring;
    }
  }
  return sum;
}

}  // namespace wf
