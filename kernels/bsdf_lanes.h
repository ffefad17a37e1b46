#pragma once
// The lane buffers a BSDF kernel gathers its entries into, and scatters results from: plain
// SoA arrays of one chunk, so the SIMD maths reads and writes whole vectors.

#include <cstddef>
#include <cstdint>

namespace wf {

/// Entries per BSDF-kernel chunk: lane buffers of this size stay in L1/L2.
inline constexpr size_t kBsdfChunk = 256;

/// Inputs and outputs of one chunk, in the shading frame of each entry.
struct alignas(64) BsdfLaneBuffers {
  // Inputs: wi (towards the previous vertex), the light direction, samples, parameters.
  alignas(64) float wix[kBsdfChunk], wiy[kBsdfChunk], wiz[kBsdfChunk];
  alignas(64) float wlx[kBsdfChunk], wly[kBsdfChunk], wlz[kBsdfChunk];
  alignas(64) float u1[kBsdfChunk], u2[kBsdfChunk];
  /// Parameters: colour (albedo or kd), alpha, intIOR, extIOR (each type reads its own).
  alignas(64) float colR[kBsdfChunk], colG[kBsdfChunk], colB[kBsdfChunk];
  alignas(64) float alpha[kBsdfChunk], intIOR[kBsdfChunk], extIOR[kBsdfChunk];
  // Outputs: f and pdf at the light direction; the sample.
  alignas(64) float fR[kBsdfChunk], fG[kBsdfChunk], fB[kBsdfChunk], pdfLight[kBsdfChunk];
  alignas(64) float wox[kBsdfChunk], woy[kBsdfChunk], woz[kBsdfChunk];
  alignas(64) float wR[kBsdfChunk], wG[kBsdfChunk], wB[kBsdfChunk];
  alignas(64) float pdf[kBsdfChunk], eta[kBsdfChunk], delta[kBsdfChunk];
};

/// The SIMD part of a BSDF kernel: lanes [0, n) of `b` (n a multiple of the lane count may
/// read padding, which the gather fills with valid values). `evalLight` also evaluates f and
/// pdf at wl. Dispatches to the best target.
void BsdfLanes(int type, bool evalLight, size_t n, BsdfLaneBuffers* b);

}  // namespace wf
