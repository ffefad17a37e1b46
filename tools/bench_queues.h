#pragma once
// Realistic ray queues captured from a real scene for the microbenchmarks: the camera rays of
// one frame, the incoherent rays of its first diffuse bounce (cosine-weighted, as AO or a path
// tracer shoots them), and shadow rays to a point.

#include <memory>
#include <string>

#include "kernels/intersect.h"
#include "kernels/queues.h"
#include "kernels/scene_tables.h"
#include "scene/scene_desc.h"

namespace wf {

/// A loaded scene with its tracer and captured queues (sizes: one camera ray per pixel).
struct BenchScene {
  std::string name;
  SceneDesc desc;
  SceneTables tables;
  std::unique_ptr<RayTracer> tracer;
  RayQueue camera;      ///< camera rays, not yet traced
  RayQueue bounce;      ///< first-bounce rays from the camera hits, not yet traced
  ShadowQueue shadows;  ///< shadow rays from the camera hits to a point near the scene's top
  ShadowQueue bounceShadows;  ///< the bounce rays as occlusion queries
};

/// Loads `path`, renders one camera ray per pixel of a width x height image (0: the scene's)
/// and captures the queues. `accel` picks the BVH build and tracing API.
std::unique_ptr<BenchScene> CaptureBenchScene(const std::string& path, int width, int height,
                                              const AccelOptions& accel);

/// The dialect the bench reads scenes with (`bench --dialect nori|eth`), set in main before any
/// benchmark runs.
void SetBenchDialect(Dialect d);
/// LoadScene with that dialect applied (scene/dialect.h).
SceneDesc LoadBenchScene(const std::string& path);

/// Copies q's rays (and only the rays) to `dst`, restoring a queue before each timed run.
void CopyRays(const RayQueue& q, RayQueue* dst);
void CopyRays(const ShadowQueue& q, ShadowQueue* dst);

}  // namespace wf
