#pragma once
// What one render is asked for (overrides of the scene's values and the engine's knobs), and
// the extent of the image and samples it covers, worked out before anything is built.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>

#include "core/film.h"
#include "kernels/intersect.h"
#include "kernels/queues.h"
#include "scene/scene_desc.h"

namespace wf {

/// The seed `render` uses unless given one. Tools that compare against renders keep their own
/// defaults away from it (convergence), so that a default run never reuses a reference's
/// random numbers.
inline constexpr uint64_t kRenderDefaultSeed = 0;

/// Overrides and engine knobs for one render. Zero means "the scene's value".
struct RenderSettings {
  int spp = 0;
  int width = 0, height = 0;      ///< resolution override (keeps the horizontal fov)
  /// Part of the image to render, [x0,x1) x [y0,y1) in pixels (all zero: the whole image).
  int cropX0 = 0, cropY0 = 0, cropX1 = 0, cropY1 = 0;
  /// Sample indices [sampleBegin, sampleEnd) of every pixel (sampleEnd 0: [0, spp)).
  uint32_t sampleBegin = 0, sampleEnd = 0;
  /// Samples of the canonical order (kernels/work_range.h) to leave out at its start, because
  /// an earlier, stopped run rendered them (render --resume): this render takes the rest.
  uint64_t firstSample = 0;
  uint64_t seed = kRenderDefaultSeed;
  /// The path sampler, overriding the scene's <sampler> type when set.
  std::optional<SamplerType> sampler;
  /// Samples per wavefront: each is traced to the end, then splatted in canonical order; its
  /// per-sample results cost SampleSlots::BytesPerEntry() each.
  size_t wavefrontSize = size_t(1) << 18;
  /// Paths one thread carries through all bounces at a time (a stream); the queues in flight
  /// are threads x streamSize x WavefrontQueues::BytesPerPath() bytes.
  size_t streamSize = size_t(1) << 12;
  /// Time every stage call (RenderResult::stageSeconds); two clock reads per call.
  bool stageTimes = false;
  AccelOptions accel;
  FilmPrecision filmPrecision = FilmPrecision::kDouble;  ///< film sums (float: half the memory)
  /// > 0: offset rays leaving surfaces by this fixed distance (scene units) instead of by the
  /// hit point's rounding-error bound (for the accuracy-versus-time table).
  float fixedRayOffset = 0;
  /// Called after each wavefront with samples done and total (from the calling thread).
  std::function<void(uint64_t done, uint64_t total)> progress;
  /// Asked before each wavefront; returning true stops the render cleanly there (Ctrl-C, time
  /// limit). The image then holds the samples done: whole passes over the image first, so the
  /// last pass may cover only part of it (still an unbiased image, noisier there).
  std::function<bool()> shouldStop;
  /// Called after each wavefront, once splatted, with the film and the samples of the canonical
  /// order it holds (firstSample not counted): render writes its checkpoints from here.
  std::function<void(const Film& film, uint64_t samplesDone)> afterWavefront;
  /// Called after each wavefront, before splatting, with its samples in canonical order
  /// (statistical tests read the raw per-sample radiance here).
  std::function<void(const SampleSlots& samples)> onSamples;
};

/// What a render of a scene covers, worked out from the settings before anything is built.
struct RenderExtent {
  int width = 0, height = 0;  ///< the full image
  int spp = 0;                ///< RenderSettings::spp, or the scene's
  CropWindow crop;            ///< the pixels developed
  uint32_t sampleBegin = 0, sampleEnd = 0;
  /// The pixels whose samples are rendered: the crop and those within the filter radius
  /// around it (their footprints reach into the crop), clipped to the image.
  CropWindow sampled;
  /// Samples in the canonical order: sampled pixels x (sampleEnd - sampleBegin).
  uint64_t SampleCount() const {
    return uint64_t(sampled.Width()) * uint64_t(sampled.Height()) * uint64_t(sampleEnd - sampleBegin);
  }
};
/// The extent of a render of `scene` with `settings`. Throws wf::Error for a crop that is not a
/// non-empty window of the image, or an empty sample range.
RenderExtent ComputeRenderExtent(const SceneDesc& scene, const RenderSettings& settings);

}  // namespace wf
