#pragma once
// What a render will allocate, estimated from its sizes before anything is allocated, so that
// a film or queues the machine cannot hold are refused with one line ("the image needs
// 596 GB; this machine has 24 GB") instead of failing with std::bad_alloc or being killed.

#include <cstdint>

#include "core/film.h"
#include "kernels/renderer.h"
#include "scene/scene_desc.h"

namespace wf {

/// Bytes a render allocates beyond the scene and its acceleration structure.
struct RenderMemory {
  uint64_t image = 0;   ///< the film's sums, the developed image, its weights and the PNG's bytes
  uint64_t queues = 0;  ///< the stream queues of every thread, the wavefront's results and scratch
  uint64_t Total() const { return image + queues; }
};

/// The estimate for a film storing `crop`, `samples` samples in all (wavefronts are capped by
/// it) and `threads` threads each carrying a stream.
RenderMemory EstimateRenderMemory(const CropWindow& crop, FilmPrecision precision, uint64_t samples,
                                  const RenderSettings& settings, int threads);

/// The threads a render started now may run on (TBB's arena, within any global_control limit).
int RenderThreads();

/// Throws wf::Error "the image needs 596 GB; this machine has 24 GB" (or "the ray queue memory
/// (--stream, --wavefront) needs ...", whichever part is larger) when the estimate exceeds
/// MemoryLimitBytes().
void CheckRenderMemory(const RenderMemory& memory);

/// Pixels an image may have: pixel keys (the sampler's and the queues') are 32-bit.
inline constexpr uint64_t kMaxImagePixels = uint64_t(1) << 32;

/// The checks of sizes a render makes before it allocates or builds anything: the image at most
/// kMaxImagePixels, and its film and queues within memory (on RenderThreads() threads). Throws
/// wf::Error. RenderContext runs it first; render's checking pass runs it on every scene of a
/// batch so that none fails this way after others have rendered.
void CheckRenderFits(const SceneDesc& scene, const RenderSettings& settings);

}  // namespace wf
