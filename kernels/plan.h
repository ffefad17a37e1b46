#pragma once
// An integrator as a plan of wavefront stages, derived from the integrator and SceneFeatures:
// the scheduler runs exactly these stages, so a stage the scene does not need costs nothing.
// `render --plan` prints DescribePlan.

#include <string>
#include <vector>

#include "kernels/intersect.h"
#include "scene/scene_desc.h"
#include "scene/scene_features.h"

namespace wf {

/// The wavefront stages, one kernel each.
enum class Stage : uint8_t {
  kCameraRays,          ///< primary rays of a range of samples
  kTraceClosest,        ///< closest hits (Embree)
  kResolveHits,         ///< hit point, normals, error bounds
  kShadeNormals,        ///< normals integrator
  kSampleAmbientOcclusion,  ///< ao integrator: cosine-weighted visibility ray
  kSampleSimpleLight,   ///< simple integrator: its point light
  kTraceShadowRays,     ///< occlusion; unblocked rays add their contribution
  kSplat,               ///< filter the wavefront's samples into the film
};
const char* StageName(Stage s);

/// One stage with how coherent its rays are (only tracing stages care).
struct PlanStep {
  Stage stage;
  Coherence coherence = Coherence::kIncoherent;
};

/// A whole integrator. Per wavefront: `camera` once, then `bounce` while paths are alive
/// (at most maxBounces times), then `finish`.
struct Plan {
  std::string integrator;
  std::vector<PlanStep> camera, bounce, finish;
  int maxBounces = 1;
  std::vector<std::string> skipped;  ///< stages left out, with the reason
};

/// The plan for `integrator` on a scene with `features`. Throws wf::Error (naming the
/// integrator's file:line:col) for integrators not implemented yet.
Plan MakePlan(const IntegratorDesc& integrator, const SceneFeatures& features);

/// Multi-line description: one stage per line, then the skipped stages.
std::string DescribePlan(const Plan& plan);

}  // namespace wf
