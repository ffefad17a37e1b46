#pragma once
// Batch sample warps through Highway's dynamic dispatch (the best SIMD target of the CPU):
// the same maths as core/warp.h, many samples per call. Used by tools and benchmarks, and by
// the tests that compare every compiled SIMD target against the one-lane results.

#include <cstddef>
#include <cstdint>

namespace wf {

/// The warps of core/warp-inl.h.
enum class WarpType {
  kSquare,            ///< planar, [0,1)^2
  kTent,              ///< planar, [-1,1]^2
  kDisk,              ///< planar, unit disk
  kTriangle,          ///< planar, barycentrics (b0, b1); pdf over the (b0, b1) plane = 2
  kSphere,            ///< direction, uniform sphere
  kHemisphere,        ///< direction, uniform hemisphere z >= 0
  kCosineHemisphere,  ///< direction, cos(theta)/pi
  kBeckmann,          ///< direction, Beckmann normals; param = alpha
};

/// Warps n sample pairs (u1[i], u2[i]) into points (x[i], y[i], z[i]) with their densities
/// pdf[i] (per unit area for planar warps, which write z = 0; per unit solid angle for
/// directions). `param` is the Beckmann alpha and ignored otherwise. Arrays need no alignment;
/// outputs must not alias inputs.
void WarpBatch(WarpType type, const float* u1, const float* u2, float* x, float* y, float* z,
               float* pdf, size_t n, float param = 0.0f);

/// The Highway target (HWY_AVX2, ...) that WarpBatch currently dispatches to; lets tests check
/// that hwy::SetSupportedTargetsForTest really switched targets.
int64_t WarpBatchTarget();

}  // namespace wf
