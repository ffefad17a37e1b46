#pragma once
// A render's output file: its EXR (with the PNG preview beside it) and the header that makes it
// a part merge can combine and render --resume can continue (core/partial_header.h). The same
// writer takes checkpoints during the render (--checkpoint) and, when resuming, adds the
// earlier run's pixels to every image it writes.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/image_merge.h"
#include "core/partial_header.h"
#include "kernels/renderer.h"
#include "scene/scene_desc.h"

namespace wf {

/// The integrator as the identity records it: its type, then the parameters that differ from
/// the defaults (" maxDepth=5", " russianRoulette=false").
std::string DescribeIntegrator(const IntegratorDesc& integrator);

/// The header of a render of `scene` with `settings`: identity, window (the crop), and one
/// block with the sample range and the extent's planned samples (done: 0, set when written).
PartialHeader MakeRenderHeader(const SceneDesc& scene, const RenderSettings& settings, const RenderExtent& extent,
                               const std::string& sceneHash);

class RenderOutput {
 public:
  /// Writes `exr` with `header` (whose one block the writes complete). `weights`: keep the W
  /// channel in the final image too (checkpoints always have it).
  RenderOutput(std::string exr, PartialHeader header, ExrCompression compression, bool weights, int writeThreads);

  /// Continues a stopped run (--resume): `previous` holds its pixels and `samplesDone` its
  /// samples; every image written is the merge of it and this run's.
  void SetPrevious(PartialImage previous, uint64_t samplesDone);
  /// Rewrites the EXR as a partial every `seconds` during the render (0: never).
  void SetCheckpointInterval(double seconds);
  /// Called after every wavefront with this run's film: writes a checkpoint when due.
  void AfterWavefront(const Film& film, uint64_t samplesDone);
  /// Writes the final EXR and the PNG beside it (on another thread when there are several).
  void WriteFinal(const RenderResult& r);

  /// Samples of the canonical order the last image written holds (both runs).
  uint64_t SamplesHeld() const { return held_; }
  const std::string& Exr() const { return exr_; }

 private:
  // The pixels to write: this run's, merged with the previous run's when resuming.
  MergedImage Combine(const Image& image, const std::vector<float>& weights) const;
  // Writes the EXR with the record's block at `done` samples (checkpoint: W, no PNG).
  void WriteExrWith(const MergedImage& m, uint64_t done, bool weights);

  std::string exr_;
  PartialHeader header_;
  ExrCompression compression_;
  bool weights_;
  int writeThreads_;
  PartialImage previous_;
  uint64_t previousDone_ = 0;
  double interval_ = 0;
  std::chrono::steady_clock::time_point lastWrite_ = std::chrono::steady_clock::now();
  uint64_t held_ = 0;
};

}  // namespace wf
