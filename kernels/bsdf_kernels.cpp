#include "kernels/bsdf_kernels.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "core/frame.h"
#include "core/parallel.h"
#include "core/rng_simd.h"
#include "kernels/bsdf_lanes.h"
#include "kernels/queue_access.h"
#include "kernels/ray_offset.h"
#include "kernels/sample_dims.h"
#include "kernels/sample_lights.h"

namespace wf {
namespace {

// Gathers entries[0, m) of one chunk into the lane buffers (shading frames go to `frames`);
// lanes [m, padded) repeat the first entry so whole vectors stay valid.
void Gather(const SceneTables& t, uint64_t seed, const uint32_t* entries, size_t m, size_t padded,
            const SampleSlots& slots, const RayQueue& q, const ShadowQueue* shadows, Frame* frames,
            float* u3, BsdfLaneBuffers& b) {
  // Random numbers first, for the whole chunk in one SIMD call.
  uint32_t pixel[kBsdfChunk], sample[kBsdfChunk], group[kBsdfChunk];
  for (size_t j = 0; j < padded; ++j) {
    const uint32_t i = entries[j < m ? j : 0];
    const uint32_t k = q.slot[i];
    pixel[j] = slots.pixel[k];
    sample[j] = slots.sample[k];
    group[j] = BsdfGroup(q.depth[i]);
  }
  Uniform4Batch(seed, pixel, sample, group, padded, b.u1, b.u2, u3, nullptr);
  for (size_t j = 0; j < padded; ++j) {
    const uint32_t i = entries[j < m ? j : 0];
    const Frame f = Frame::FromNormal(ShadingNormal(q, i));
    frames[j] = f;
    const Vec3 wi = f.ToLocal(-RayDirection(q, i));
    b.wix[j] = wi.x;
    b.wiy[j] = wi.y;
    b.wiz[j] = wi.z;
    const Vec3 wl = shadows ? f.ToLocal(ShadowDirection(*shadows, i)) : Vec3{0, 0, 1};
    b.wlx[j] = wl.x;
    b.wly[j] = wl.y;
    b.wlz[j] = wl.z;
    const BsdfDesc& bsdf = t.bsdfs[size_t(t.meshes[q.geomId[i]].bsdf)];
    const Color3 c = bsdf.type == BsdfType::kMicrofacet ? bsdf.kd : bsdf.albedo;
    b.colR[j] = c.r;
    b.colG[j] = c.g;
    b.colB[j] = c.b;
    b.alpha[j] = bsdf.alpha;
    b.intIOR[j] = bsdf.intIOR;
    b.extIOR[j] = bsdf.extIOR;
  }
}

// Completes entry i's light sample: throughput * f * |cos| * (Le / pdf) * MIS weight.
void FinishLightSample(const PathMode& mode, const BsdfLaneBuffers& b, size_t j, const Color3& beta,
                       ShadowQueue& s, uint32_t i) {
  if (!(s.tnear[i] <= s.tfar[i])) return;  // no light sample here
  const float pdfLight = s.lightPdf[i];
  // Point lights (pdf 0) cannot be hit by BSDF sampling: their samples take the full weight.
  const float w = mode.misNextEvent && pdfLight > 0 ? pdfLight / (pdfLight + b.pdfLight[j]) : 1.0f;
  const Color3 f(b.fR[j], b.fG[j], b.fB[j]);
  const Color3 c = beta * f * Color3(s.contribR[i], s.contribG[i], s.contribB[i]) * (std::fabs(b.wlz[j]) * w);
  if (IsBlack(c) || !IsFinite(c)) {
    DeactivateShadowRay(s, i);
    return;
  }
  s.contribR[i] = c.r;
  s.contribG[i] = c.g;
  s.contribB[i] = c.b;
}

// Writes entry i's continuation (or ends the path with tfar = -1).
void Continue(const PathMode& mode, const BsdfLaneBuffers& b, size_t j, const Frame& f, float u3, RayQueue& q,
              uint32_t i) {
  const bool delta = b.delta[j] != 0.0f;
  float scale = 1.0f;
  bool go = delta ? true : mode.continueNonDelta;
  if (delta && mode.deltaContinueProbability < 1.0f) {
    go = u3 < mode.deltaContinueProbability;
    scale = 1.0f / mode.deltaContinueProbability;
  }
  const Color3 w = Color3(b.wR[j], b.wG[j], b.wB[j]) * scale;
  if (!go || IsBlack(w) || !IsFinite(w)) {
    q.tfar[i] = -1.0f;
    return;
  }
  const Vec3 d = Normalize(f.ToWorld({b.wox[j], b.woy[j], b.woz[j]}));
  const Vec3 o = OffsetRayOrigin(HitPoint(q, i), GeometricNormal(q, i), q.pError[i], d);
  q.orgX[i] = o.x;
  q.orgY[i] = o.y;
  q.orgZ[i] = o.z;
  q.dirX[i] = d.x;
  q.dirY[i] = d.y;
  q.dirZ[i] = d.z;
  q.tfar[i] = std::numeric_limits<float>::infinity();
  q.betaR[i] *= w.r;
  q.betaG[i] *= w.g;
  q.betaB[i] *= w.b;
  q.eta[i] *= b.eta[j];
  q.prevPdf[i] = b.pdf[j];
  q.prevFlags[i] = delta ? kPrevDelta : 0u;
}

}  // namespace

void RunBsdfKernel(BsdfType type, const SceneTables& t, const PathMode& mode, uint64_t seed, const uint32_t* entries,
                   size_t n, const SampleSlots& slots, RayQueue* q, ShadowQueue* shadows) {
  const bool evalLight = shadows != nullptr && !IsDeltaBsdf(type);
  ParallelChunks(n, kBsdfChunk, [&](size_t begin, size_t end) {
    // Lane buffers are per task: 30 KB, too big for some thread stacks.
    thread_local std::unique_ptr<BsdfLaneBuffers> buffers(new BsdfLaneBuffers);
    BsdfLaneBuffers& b = *buffers;
    Frame frames[kBsdfChunk];
    float u3[kBsdfChunk];
    const size_t m = end - begin;
    const size_t padded = RoundUpToLanes(m);
    Gather(t, seed, entries + begin, m, padded, slots, *q, evalLight ? shadows : nullptr, frames, u3, b);
    BsdfLanes(int(type), evalLight, padded, &b);
    for (size_t j = 0; j < m; ++j) {
      const uint32_t i = entries[begin + j];
      if (evalLight) FinishLightSample(mode, b, j, Color3(q->betaR[i], q->betaG[i], q->betaB[i]), *shadows, i);
      Continue(mode, b, j, frames[j], u3[j], *q, i);
    }
  });
}

}  // namespace wf
