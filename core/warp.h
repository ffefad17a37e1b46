#pragma once
// Scalar sample warps for tests, tools and setup code. Each function runs the Highway code of
// core/warp-inl.h on one lane, so the statistical tests check exactly the maths that the SIMD
// kernels run. Definitions follow Nori (see warp-inl.h for the numerical details).
//
// Samples are uniform in [0, 1)^2 (values outside are clamped to [0, 1 - 2^-24]).
// Planar densities are per unit area; directional densities per unit solid angle in the local
// frame (z up). Every pdf returns 0, never NaN, outside its support.

#include "core/discrete_pdf.h"
#include "core/vec.h"

namespace wf {

/// Identity map onto [0,1)^2.
Vec2 SquareToUniformSquare(Vec2 sample);
/// Area density of SquareToUniformSquare: 1 on [0,1]^2.
float SquareToUniformSquarePdf(Vec2 p);

/// Separable tent on [-1,1]^2 (Nori's squareToTent).
Vec2 SquareToTent(Vec2 sample);
/// Area density (1 - |x|)(1 - |y|) on [-1,1]^2.
float SquareToTentPdf(Vec2 p);

/// Uniform point on the unit disk (polar map r = sqrt(u1), phi = 2 pi u2).
Vec2 SquareToUniformDisk(Vec2 sample);
/// Area density 1/pi on the unit disk.
float SquareToUniformDiskPdf(Vec2 p);

/// Uniform barycentrics (b0, b1) of a triangle; b2 = 1 - b0 - b1.
Vec2 SquareToUniformTriangle(Vec2 sample);
/// Density over the (b0, b1) plane: 2 on the reference triangle (the caller turns it into
/// 1/area for a real triangle).
float SquareToUniformTrianglePdf(Vec2 barycentrics);

/// Uniform unit vector on the sphere.
Vec3 SquareToUniformSphere(Vec2 sample);
/// Solid-angle density 1/(4 pi).
float SquareToUniformSpherePdf(Vec3 v);

/// Uniform unit vector on the upper hemisphere z >= 0.
Vec3 SquareToUniformHemisphere(Vec2 sample);
/// Solid-angle density 1/(2 pi) for z >= 0.
float SquareToUniformHemispherePdf(Vec3 v);

/// Cosine-weighted unit vector on the upper hemisphere.
Vec3 SquareToCosineHemisphere(Vec2 sample);
/// Solid-angle density cos(theta)/pi for z >= 0.
float SquareToCosineHemispherePdf(Vec3 v);

/// Beckmann-distributed microfacet normal with roughness alpha (clamped to >= 1e-6).
Vec3 SquareToBeckmann(Vec2 sample, float alpha);
/// Solid-angle density D(m) cos(theta_m) of SquareToBeckmann; m must be a unit vector.
float SquareToBeckmannPdf(Vec3 m, float alpha);

/// Test warp for DiscretePdf with sample reuse: [0,1) is cut into strips.Size() equal
/// vertical strips; u1 picks a strip with probability strips.Pmf(i) and is then reused for the
/// x position inside it; y = u2. `strips` must be normalised.
Vec2 SquareToDiscreteStrips(const DiscretePdf& strips, Vec2 sample);
/// Area density Size() * Pmf(i) in strip i of [0,1)^2, else 0.
float SquareToDiscreteStripsPdf(const DiscretePdf& strips, Vec2 p);

}  // namespace wf
