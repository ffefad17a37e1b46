#pragma once
// The BSDFs of the renderer, scalar API for tests, tools and setup code.
//
// CONVENTION (Nori's, used by every BSDF function of the project, scalar and SIMD):
// - Directions are unit vectors in the local shading frame, z = the shading normal (see
//   core/frame.h). z > 0 is the outside (extIOR side), z < 0 the inside.
// - `wi` points towards the previous path vertex (the camera side); `wo` is the sampled or
//   queried direction, towards where the light comes from.
// - Sample returns: wo; weight = f(wi, wo) |cos theta_o| / pdf (Nori's convention; for a Dirac
//   lobe the lobe's weight); pdf = the solid-angle density of wo (0 for Dirac lobes); eta =
//   eta_t / eta_i of the interface crossed (1 for reflection); isDelta = the lobe is a Dirac
//   (discrete measure: no MIS, no light sampling).
// - Eval returns f(wi, wo) WITHOUT the cosine (0 for Dirac BSDFs); Pdf returns the solid-angle
//   density with which Sample produces wo (0 for Dirac BSDFs).
// - Refraction transports radiance: refracted weights and f include (eta_i / eta_t)^2 (as pbrt
//   and Mitsuba in radiance mode), so a ray leaving glass carries 1.5^2 times the radiance of
//   the medium it enters. Weight means can therefore exceed 1 for refraction out of a dense
//   medium; weight * eta^2 (the importance form) never does.
// - Samples are in [0, 1)^2 (values outside are clamped). Nothing returns NaN or Inf: invalid
//   inputs (wi below a one-sided BSDF, zero vectors, ...) give weight 0 and pdf 0.
//
// Each function runs the Highway code of core/bsdf_*-inl.h (through core/bsdfs-inl.h) on one lane (CappedTag<float, 1>),
// so the statistical tests check exactly the maths the wavefront kernels run.

#include <span>

#include "core/vec.h"
#include "core/bsdf_types.h"

namespace wf {

/// One BSDF sample (local frame); see the convention above.
struct BsdfSample {
  Vec3 wo{0, 0, 1};      ///< sampled direction, unit vector, local frame
  Color3 weight{0.0f};   ///< f |cos theta_o| / pdf, or the Dirac lobe's weight; 0 if invalid
  float pdf = 0;         ///< solid-angle density (per steradian); 0 for Dirac lobes
  float eta = 1;         ///< eta_t / eta_i of the interface crossed; 1 for reflection
  bool isDelta = false;  ///< Dirac lobe (discrete measure)
};

/// Samples wo given wi with the two uniform numbers u (sample reuse as Nori where it applies).
BsdfSample SampleBsdf(const BsdfDesc& bsdf, Vec3 wi, Vec2 u);
/// f(wi, wo) without the cosine, per steradian; 0 for Dirac BSDFs.
Color3 EvalBsdf(const BsdfDesc& bsdf, Vec3 wi, Vec3 wo);
/// Solid-angle density of SampleBsdf producing wo; 0 for Dirac BSDFs.
float PdfBsdf(const BsdfDesc& bsdf, Vec3 wi, Vec3 wo);

/// The parameters a type reads, in its traits' order (core/bsdf_<name>-inl.h kParams): what the
/// scene parser reads for it and what a description of it shows.
std::span<const BsdfParam> BsdfParamsOf(BsdfType type);
/// Whether the type reads the slot (one of BsdfParamsOf's entries fills it).
bool BsdfReads(BsdfType type, BsdfSlot slot);

}  // namespace wf
