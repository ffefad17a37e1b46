#pragma once
// An integrator as a plan of wavefront stages, derived from the integrator and SceneFeatures:
// the scheduler runs exactly these stages, so a stage the scene does not need costs nothing.
// `render --plan` prints DescribePlan.

#include <string>
#include <vector>

#include "kernels/intersect.h"
#include "kernels/path_mode.h"
#include "scene/scene_desc.h"
#include "scene/scene_features.h"

namespace wf {

/// The wavefront stages, one kernel each.
enum class Stage : uint8_t {
  kCameraRays,              ///< primary rays of a range of samples
  kTraceClosest,            ///< closest hits (Embree)
  kCompactHits,             ///< drop misses (and ended paths) before the bounce's other stages
  kResolveHits,             ///< hit point, normals, error bounds
  kResolveSphereHits,       ///< the same for hits on analytic spheres (before resolve-hits)
  kTextureLookup,           ///< the BSDFs' textured colours at the hits (after resolve-hits)
  kShadeNormals,            ///< normals integrator
  kSampleAmbientOcclusion,  ///< ao integrator: cosine-weighted visibility ray
  kSampleSimpleLight,       ///< simple integrator: its point light
  kSampleAverageVisibility, ///< av integrator: a uniform hemisphere ray of bounded length
  kSamplePointLight,        ///< direct integrator: one point emitter's light (PlanStep::light)
  kEmitterHits,             ///< emission seen by the rays, MIS-weighted
  kClassifyHits,            ///< hit entries into per-BSDF-type lists
  kSampleLights,            ///< next-event estimation: a point on a light per non-delta hit
  kBsdf,                    ///< one BSDF type: finish light samples, sample the continuation
  kTraceShadowRays,         ///< occlusion; unblocked rays add their contribution
  kContinuePaths,           ///< russian roulette, compaction into the next bounce's queue
  kSplat,                   ///< filter the wavefront's samples into the film
};
const char* StageName(Stage s);

/// One stage: for tracing stages, how coherent the rays are; for kBsdf, which type and
/// whether it finishes light samples.
struct PlanStep {
  Stage stage;
  Coherence coherence = Coherence::kIncoherent;  ///< camera rays / first bounce
  BsdfType bsdf = BsdfType::kDiffuse;
  /// kBsdf: the kernel evaluates the BSDF towards the light samples in the shadow queue (next
  /// event estimation with emitters, and a type that is not delta).
  bool finishesLightSamples = false;
  uint32_t light = 0;  ///< kSamplePointLight: the emitter (index into the scene's emitters)
  /// Tracing stages: the scene has analytic spheres (Embree calls their intersector);
  /// kSampleLights: some lights are spheres (their points come from sphere light sampling).
  bool spheres = false;
};
/// The step's name as `render --plan` prints it: the stage's, plus the type for a BSDF kernel
/// ("bsdf diffuse"), or the emitter for a point light's ("sample-point-light 2"); steps with
/// sphere work say so ("trace-closest +spheres", "sample-lights +sphere-lights").
std::string StepName(const PlanStep& step);

/// A whole integrator. Per wavefront: `camera` once, then `bounce` while paths are alive
/// (at most maxBounces times), then `finish`. Tracing after the first bounce is incoherent.
struct Plan {
  std::string integrator;
  std::vector<PlanStep> camera, bounce, finish;
  int maxBounces = 1 << 20;
  PathMode mode;
  std::vector<std::string> skipped;  ///< stages left out, with the reason
};

/// The plan for `integrator` on a scene with `features`. Throws wf::Error (naming the
/// integrator's file:line:col) for an unknown integrator.
Plan MakePlan(const IntegratorDesc& integrator, const SceneFeatures& features);

/// Multi-line description: one stage per line, then the skipped stages.
std::string DescribePlan(const Plan& plan);

}  // namespace wf
