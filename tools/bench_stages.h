#pragma once
// Queues captured from a real render for the stage microbenchmarks: one stream of a frame runs
// through the renderer's own scheduler, and the queues each stage reads are copied just before
// it runs (at the bounce asked for). Also every ray batch the frame traced, so the bare Embree
// calls can be timed on exactly the frame's rays.

#include <memory>
#include <string>
#include <vector>

#include "kernels/render_context.h"
#include "kernels/scheduler.h"

namespace wf {

/// The input of one stage at one bounce, as the renderer had it.
struct StageSnapshot {
  PlanStep step;
  int bounce = 0;
  WavefrontQueues queues;
  size_t streamCount = 0;  ///< samples of the stream (what the camera stage generates)
  /// Entries the stage works on (rays, shadow rays, one BSDF type's list, or samples).
  size_t Items() const;
};

/// One traced batch of the frame: closest-hit rays or shadow rays, with their coherence.
struct RayBatch {
  bool closest = true;
  Coherence coherence = Coherence::kIncoherent;
  RayQueue rays;
  ShadowQueue shadows;
};

/// A scene set up as the renderer sets it up (1 spp), with its captured stage inputs (one
/// stream for the whole frame) or ray batches (streams as a render runs them).
struct StageCapture {
  SceneDesc scene;
  std::unique_ptr<RenderContext> context;
  std::vector<StageSnapshot> stages;  ///< the camera stage, then every stage of `bounce` (one stream)
  std::vector<RayBatch> batches;      ///< every trace of the frame, in order
  SampleSlots samples;                ///< the frame's finished samples (for splatting)
  uint64_t paths = 0;                 ///< camera samples of the frame
};

/// Loads `path`, overrides its integrator type when `integrator` is not empty (keeping
/// maxDepth and russianRoulette), renders one frame at 1 spp with width x height (0: the
/// scene's) and captures every trace's rays. With streamSize 0 the frame runs as one stream
/// and the stage inputs at `bounce` (1: the first incoherent bounce) are captured too; else it
/// runs in streams of that size, as a render does, so the traces are the render's own calls
/// (one wavefront-wide batch per bounce would no longer fit the cache), and no stage inputs
/// are kept.
std::unique_ptr<StageCapture> CaptureStages(const std::string& path, const std::string& integrator, int width,
                                            int height, int bounce, size_t streamSize = 0);

/// Short label of a stage ("bsdf-diffuse", "trace-closest", ...).
std::string StageLabel(const PlanStep& step);

}  // namespace wf
