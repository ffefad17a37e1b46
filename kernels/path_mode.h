#pragma once
// What an integrator asks of the BSDF kernels and the path-continuation stage. Derived once by
// MakePlan from the integrator's name; kernels read it, they never look at names.

#include <cstdint>

#include "kernels/emitter_hits.h"

namespace wf {

struct PathMode {
  EmissionWeight emission = EmissionWeight::kAlways;  ///< how emitter hits are weighted
  bool nextEvent = false;        ///< light sampling at non-delta vertices
  bool misNextEvent = false;     ///< weight light samples by the balance heuristic
  bool continueNonDelta = true;  ///< sample the BSDF to continue at non-delta vertices
  /// Whitted: continue from delta vertices with this probability (weight divided by it).
  float deltaContinueProbability = 1.0f;
  bool russianRoulette = true;   ///< after kRouletteDepth bounces
  int maxDepth = -1;             ///< bounce cap (-1: none)
};

/// Russian roulette starts at this vertex depth (Nori: after 3 bounces).
inline constexpr uint32_t kRouletteDepth = 3;
/// Highest survival probability of russian roulette (Nori's 0.99).
inline constexpr float kRouletteMaxProbability = 0.99f;

}  // namespace wf
