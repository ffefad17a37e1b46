#pragma once
// What an integrator asks of the BSDF kernels and the path-continuation stage. Derived once by
// MakePlan from the integrator's name; kernels read it, they never look at names.

#include <cstdint>

#include "kernels/emitter_hits.h"
#include "kernels/queues.h"

namespace wf {

struct PathMode {
  EmissionWeight emission = EmissionWeight::kAlways;  ///< how emitter hits are weighted
  bool nextEvent = false;        ///< light sampling at non-delta vertices
  bool misNextEvent = false;     ///< weight light samples by the balance heuristic
  bool continueNonDelta = true;  ///< sample the BSDF to continue at non-delta vertices
  /// Whitted: continue from delta vertices with this probability (weight divided by it).
  float deltaContinueProbability = 1.0f;
  bool russianRoulette = true;   ///< after kRouletteDepth bounces
  /// Bounce cap (-1: none): light that scattered at most maxDepth times reaches the camera.
  /// A vertex at depth d (0 = the camera ray's hit) scatters, by light sampling or by
  /// continuing, only while d < maxDepth; at d == maxDepth it only adds what it emits.
  int maxDepth = -1;
  /// Whether rays can hit an emitter (the scene has area lights). Without, a ray whose hit
  /// could only add emission (from depth maxDepth - 1) is not traced. Set from the scene.
  bool emittersToHit = true;
  /// Whether the scene has BSDFs that refract (the only ones that change eta). Set from the
  /// scene.
  bool refraction = true;
  /// Whether the scene has analytic spheres, whose hits resolve-sphere-hits computes from the
  /// ray's origin (so compact-hits moves it). Set from the scene.
  bool spheres = false;
  /// Whether the BSDFs' colours come from texture-lookup (RayQueue::colourR..B) rather than
  /// from the BSDF table.
  bool textures = false;
};

/// The optional path columns the mode reads after the camera's first bounce. The ones it does
/// not read are left as the camera set them: the BSDF kernels do not update them and
/// compact-hits does not move them (a path-state column costs a load and a store, or a
/// scatter, in each).
struct PathColumns {
  bool eta = true;        ///< russian roulette's eta^2, where the scene refracts
  bool prevPdf = true;    ///< MIS of emitter hits
  bool prevFlags = true;  ///< emission weighted by the previous vertex being delta
  bool origin = false;    ///< the ray's origin (resolve-sphere-hits), not a path column
};
inline PathColumns ReadColumns(const PathMode& m) {
  return {m.russianRoulette && m.refraction, m.emission == EmissionWeight::kBalance,
          m.emission != EmissionWeight::kAlways, m.spheres};
}

/// Whether a path vertex at `depth` may still scatter (sample lights, continue). The kernels
/// apply it on lanes, with continue-paths' rule for the next hit: kernels/path_mode-inl.h.
inline bool BouncesLeft(const PathMode& mode, uint32_t depth) {
  return mode.maxDepth < 0 || int(depth) < mode.maxDepth;
}

/// Russian roulette starts at this vertex depth (Nori: after 3 bounces).
inline constexpr uint32_t kRouletteDepth = 3;
/// Highest survival probability of russian roulette (Nori's 0.99).
inline constexpr float kRouletteMaxProbability = 0.99f;

}  // namespace wf
