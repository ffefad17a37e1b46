#pragma once
// Deterministic quadrature over directions for the statistical tests of the BSDFs: the expected
// cell counts of the chi-square test (integrals of Pdf) and the ttest references (integrals of
// Eval |cos|). Composite Gauss-Legendre in (u = cos theta_o, phi), d omega = du dphi, on panels
// that end on, and are graded geometrically towards, the places where the integrand is not
// smooth: lobe peaks, the horizon, and the circles where a kink runs. Adaptive Simpson on a
// coarse start grid (tools/analysis/chi2_test.h) can miss a lobe that is narrow at a cell border: the
// grazing-reflection peak of a rough dielectric at alpha 0.1 lost 3% of a cell's mass.

#include <functional>
#include <vector>

#include "core/vec.h"
#include "scene/scene_desc.h"

namespace wf {

/// Where the integrands of a BSDF at a given wi vary fast.
struct BsdfFeatures {
  std::vector<double> cosPeaks;  ///< cos theta_o of the lobe peaks, and 0 (the horizon)
  double peakPhi = 0;            ///< azimuth of the lobes: phi of wi + pi
  /// Circles wi.wo = c with a kink: the rough dielectric's transmission edge
  /// (-eta_min / eta_max) and the onset of total internal reflection in a reflection lobe.
  std::vector<double> kinkDots;
};

/// The features of `bsdf` at the unit vector wi.
BsdfFeatures FindBsdfFeatures(const BsdfDesc& bsdf, Vec3 wi);

/// An integrand over directions, evaluated in batches: out[i] = g(x[i], y[i], z[i]).
using DirectionBatch =
    std::function<void(size_t n, const float* x, const float* y, const float* z, double* out)>;

/// Luminance(Eval(wi, wo)) |cos theta_o| (the SIMD batch entry point: the same maths as
/// EvalBsdf).
DirectionBatch LuminanceTimesCos(const BsdfDesc& bsdf, Vec3 wi);
/// Pdf(wi, wo).
DirectionBatch PdfOf(const BsdfDesc& bsdf, Vec3 wi);

/// The integral of g over the cell u in [u0, u1], phi in [phi0, phi1] (radians, phi0 >= -2 pi,
/// phi1 <= 4 pi). `wi` and `features` place the panel ends.
double IntegrateDirections(const DirectionBatch& g, Vec3 wi, const BsdfFeatures& features,
                           double u0, double u1, double phi0, double phi1);

}  // namespace wf
