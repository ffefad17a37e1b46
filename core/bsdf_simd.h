#pragma once
// Batch BSDF sampling and evaluation through Highway's dynamic dispatch (the best SIMD target
// of the CPU): the same maths as core/bsdf.h, n lanes of one BSDF type per call, every lane with
// its own parameters (lanes of one wavefront kernel can belong to different materials). Used by
// tools and benchmarks, and by the test that compares every compiled target with the one-lane
// results. The wavefront kernels include the bsdf_*-inl.h headers directly instead.

#include <cstddef>
#include <cstdint>

#include "core/bsdf_types.h"

namespace wf {

/// Per-lane parameters, one float per lane each. A type reads only its own columns and the
/// others may be null: diffuse reads colorR/G/B (albedo); microfacet alpha, intIOR, extIOR and
/// colorR/G/B (kd); dielectric intIOR, extIOR; roughdielectric alpha, intIOR, extIOR; mirror none.
struct BsdfParamColumns {
  const float* colorR = nullptr;
  const float* colorG = nullptr;
  const float* colorB = nullptr;
  const float* alpha = nullptr;
  const float* intIOR = nullptr;
  const float* extIOR = nullptr;
};

/// Where SampleBsdfBatch writes lane i (see BsdfSample for the meaning of each column).
struct BsdfSampleColumns {
  float *wox, *woy, *woz;
  float *weightR, *weightG, *weightB;
  float* pdf;
  float* eta;
  uint8_t* isDelta;  ///< 1 for a Dirac lobe, else 0
};

/// Samples lane i with wi = (wix[i], wiy[i], wiz[i]) (local frame) and u = (u1[i], u2[i]).
/// Arrays need no alignment or padding; outputs must not alias inputs.
void SampleBsdfBatch(BsdfType type, const BsdfParamColumns& params, const float* wix,
                     const float* wiy, const float* wiz, const float* u1, const float* u2,
                     const BsdfSampleColumns& out, size_t n);

/// Evaluates f (without the cosine) and the solid-angle pdf for n direction pairs.
void EvalBsdfBatch(BsdfType type, const BsdfParamColumns& params, const float* wix,
                   const float* wiy, const float* wiz, const float* wox, const float* woy,
                   const float* woz, float* fR, float* fG, float* fB, float* pdf, size_t n);

/// The Highway target (HWY_AVX2, ...) that the batch functions currently dispatch to.
int64_t BsdfBatchTarget();

}  // namespace wf
