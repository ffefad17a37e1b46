// Stage continue-paths (kernels/continue_paths.h), a chunk of entries at a time, in three SIMD
// passes (per-target bodies, Highway's skeleton pattern):
//  - ContinueFates: which entries go on, and their survival probabilities where roulette
//    applies;
//  - RouletteFactors: the players' factors from their random numbers (drawn for every entry of
//    the chunk, straight from the queue's keys: no list of players to build and scatter back);
//  - ContinueLanes: given each entry's survival factor (0: the path ends; else 1 / survival
//    probability, 1 where roulette does not apply), readies the survivors for the next bounce
//    and marks the others ended, in place: compact-hits drops them after the next trace, so
//    the queue is compacted once per bounce.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/continue_paths.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#ifndef WF_CONTINUE_PATHS_LANES_
#define WF_CONTINUE_PATHS_LANES_
#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace wf {
/// Entries per pass.
inline constexpr size_t kContinueChunk = 256;

/// Roulette's part of a chunk: each entry's survival probability (1 where it does not play)
/// and its random numbers' group, for kContinueChunk entries plus a vector.
struct RouletteLanes {
  alignas(64) float survive[kContinueChunk + 16];
  alignas(64) uint32_t group[kContinueChunk + 16];
};
}  // namespace wf
#endif  // WF_CONTINUE_PATHS_LANES_

#include "core/soa.h"
#include "hwy/highway.h"
#include "kernels/continue_paths.h"
#include "kernels/intersect.h"
#include "kernels/path_mode-inl.h"
#include "kernels/sample_dims-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// alive = hit & tfar > 0 & bounces left & the next hit counts (kernels/path_mode-inl.h); a
// survival probability min(max(beta) eta eta, 0.99) from kRouletteDepth on, in the scalar
// operations' order.
bool ContinueFatesImpl(const RayQueue& q, size_t base, size_t n, const PathMode& mode, float* factor,
                       RouletteLanes* roulette) {
  const hn::ScalableTag<float> d;
  const hn::RebindToUnsigned<decltype(d)> du;
  const hn::RebindToSigned<decltype(d)> di;
  const size_t N = hn::Lanes(d);
  const auto zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  const auto invalid = hn::Set(du, RayTracer::kInvalidId);
  bool plays = false;
  const bool readEta = ReadColumns(mode).eta;
  for (size_t k = 0; k < n; k += N) {
    const size_t i = base + k;
    const auto lanes = hn::FirstN(du, n - k);
    const auto depthU = hn::LoadU(du, q.depth.data() + i);
    const auto depth = hn::BitCast(di, depthU);
    auto alive = hn::And(lanes, hn::Ne(hn::LoadU(du, q.geomId.data() + i), invalid));
    alive = hn::And(alive, hn::RebindMask(du, hn::Gt(hn::LoadU(d, q.tfar.data() + i), zero)));
    if (mode.maxDepth >= 0)
      alive = hn::And(alive, hn::And(BouncesLeftLanes(du, mode.maxDepth, depthU),
                                     NextHitCountsLanes(du, mode, depthU, q.prevFlags.data() + i)));
    const auto aliveF = hn::RebindMask(d, alive);
    hn::Store(hn::IfThenElseZero(aliveF, one), d, factor + k);
    if (!mode.russianRoulette) continue;
    const auto deep = hn::And(aliveF, hn::RebindMask(d, hn::Gt(depth, hn::Set(di, int32_t(kRouletteDepth) - 1))));
    if (hn::AllFalse(d, deep)) {  // before roulette's depth (every entry, the first bounces)
      hn::Store(one, d, roulette->survive + k);
      hn::Store(hn::Zero(du), du, roulette->group + k);
      continue;
    }
    const auto maxBeta = hn::Max(hn::LoadU(d, q.betaR.data() + i),
                                 hn::Max(hn::LoadU(d, q.betaG.data() + i), hn::LoadU(d, q.betaB.data() + i)));
    // Without refraction eta is 1 (the camera's), and the BSDF kernels leave it there.
    const auto eta = readEta ? hn::LoadU(d, q.eta.data() + i) : one;
    const auto p = hn::Min(hn::Mul(hn::Mul(maxBeta, eta), eta), hn::Set(d, kRouletteMaxProbability));
    const auto survive = hn::IfThenElse(deep, p, one);
    plays |= !hn::AllFalse(d, hn::Lt(survive, one));
    hn::Store(survive, d, roulette->survive + k);
    hn::Store(BsdfGroupLanes(du, depthU), du, roulette->group + k);
  }
  // Keys past the last vector up to the 16-lane padding Philox runs on: defined, unused.
  if (mode.russianRoulette)
    for (size_t k = (n + N - 1) / N * N; k < RoundUpToLanes(n); ++k) roulette->group[k] = 0;
  return plays;
}

void RouletteFactorsImpl(const RouletteLanes& roulette, const float* u, size_t n, float* factor) {
  const hn::ScalableTag<float> d;
  const size_t N = hn::Lanes(d);
  const auto zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  for (size_t k = 0; k < n; k += N) {
    const auto f = hn::Load(d, factor + k), p = hn::Load(d, roulette.survive + k);
    const auto play = hn::And(hn::Gt(f, zero), hn::Lt(p, one));
    const auto fate = hn::IfThenElseZero(hn::Lt(hn::Load(d, u + k), p), hn::Div(one, p));
    hn::Store(hn::IfThenElse(play, fate, f), d, factor + k);
  }
}

size_t ContinueLanesImpl(const float* factor, size_t n, size_t base, RayQueue* q) {
  const hn::ScalableTag<float> d;
  const hn::RebindToUnsigned<decltype(d)> du;
  const size_t N = hn::Lanes(d);
  float* beta[] = {q->betaR.data(), q->betaG.data(), q->betaB.data()};
  const auto zero = hn::Zero(d), inf = hn::Set(d, HUGE_VALF), ended = hn::Set(d, -1.0f);
  size_t survivors = 0;
  // Whole vectors: lanes past the queue's size lie in its padding and are never read.
  for (size_t k = 0; k < n; k += N) {
    const size_t i = base + k;
    const auto f = hn::LoadU(d, factor + k);
    const auto keep = hn::And(hn::FirstN(d, n - k), hn::Gt(f, zero));
    survivors += hn::CountTrue(d, keep);
    for (float* c : beta) hn::StoreU(hn::Mul(hn::LoadU(d, c + i), f), d, c + i);
    hn::StoreU(hn::Add(hn::LoadU(du, q->depth.data() + i), hn::Set(du, 1u)), du, q->depth.data() + i);
    hn::StoreU(zero, d, q->tnear.data() + i);
    hn::StoreU(hn::IfThenElse(keep, inf, ended), d, q->tfar.data() + i);
  }
  return survivors;
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "core/sampler.h"
#include "kernels/sample_dims.h"

namespace wf {
HWY_EXPORT(ContinueLanesImpl);
HWY_EXPORT(ContinueFatesImpl);
HWY_EXPORT(RouletteFactorsImpl);

void ContinuePaths(RayQueue* q, const PathMode& mode, const Sampler& sampler) {
  RayQueue& r = *q;
  size_t survivors = 0;
  for (size_t b = 0; b < r.size; b += kContinueChunk) {
    const size_t e = std::min(r.size, b + kContinueChunk);
    // Each entry's fate: 0 ends it (miss, no continuation, bounce cap, roulette), else the
    // factor its throughput is scaled by (1 / survival probability, 1 without roulette).
    alignas(64) float factor[kContinueChunk];
    alignas(64) RouletteLanes roulette;
    if (HWY_DYNAMIC_DISPATCH(ContinueFatesImpl)(r, b, e - b, mode, factor, &roulette)) {
      // Roulette's random numbers for the whole chunk in one SIMD call, keyed straight from the
      // queue's pixel and sample columns (whole vectors: the columns are padded to them).
      alignas(64) float u[kContinueChunk + 16];
      const size_t padded = RoundUpToLanes(e - b);
      SampleBatch(sampler, kBsdfLayout, r.pixel.data() + b, r.sample.data() + b, roulette.group, padded, nullptr,
                  nullptr, nullptr, u);
      HWY_DYNAMIC_DISPATCH(RouletteFactorsImpl)(roulette, u, e - b, factor);
    }
    survivors += HWY_DYNAMIC_DISPATCH(ContinueLanesImpl)(factor, e - b, b, q);
  }
  // The ended paths stay in the queue until compact-hits; a queue with no survivor is empty.
  r.live = survivors;
  if (survivors == 0) r.size = 0;
}
}  // namespace wf
#endif  // HWY_ONCE
