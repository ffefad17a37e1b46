#include "kernels/render_memory.h"

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>

#include <fmt/format.h>

#include "core/error.h"
#include "core/memory_budget.h"
#include "kernels/queues.h"
#include "kernels/scheduler.h"
#include "scene/camera.h"

namespace wf {

RenderMemory EstimateRenderMemory(const CropWindow& crop, FilmPrecision precision, uint64_t samples,
                                  const RenderSettings& settings, int threads) {
  const uint64_t pixels = uint64_t(std::max(0, crop.Width())) * uint64_t(std::max(0, crop.Height()));
  // Per stored pixel: four sums, then the developed RGB floats, the weight sum and 8-bit RGB.
  const uint64_t sumBytes = precision == FilmPrecision::kDouble ? sizeof(double) : sizeof(float);
  RenderMemory m;
  m.image = pixels * (4 * sumBytes + 3 * sizeof(float) + sizeof(float) + 3);
  // The wavefront's results, and the film's per-sample scratch (bands, footprints, order).
  const uint64_t capacity = std::max<uint64_t>(1, std::min<uint64_t>(settings.wavefrontSize, samples));
  const uint64_t stream = std::max<uint64_t>(1, std::min<uint64_t>(settings.streamSize, capacity));
  constexpr uint64_t kFilmScratchPerSample = 2 * sizeof(int32_t) + 4 * sizeof(int) + sizeof(uint32_t);
  m.queues = capacity * (SampleSlots::BytesPerEntry() + kFilmScratchPerSample) +
             uint64_t(std::max(1, threads)) * stream * WavefrontQueues::BytesPerPath();
  return m;
}

int RenderThreads() {
  const size_t limit = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return int(std::max<size_t>(1, std::min<size_t>(limit, size_t(tbb::this_task_arena::max_concurrency()))));
}

void CheckRenderMemory(const RenderMemory& memory) {
  CheckFitsInMemory(memory.image >= memory.queues ? "the image" : "the ray queue memory (--stream, --wavefront)",
                    memory.Total());
}

void CheckRenderFits(const SceneDesc& scene, const RenderSettings& settings) {
  const CameraModel camera = MakeCameraModel(scene.camera, settings.width, settings.height);
  CropWindow crop{0, 0, camera.width, camera.height};
  if (settings.cropX1 > 0 || settings.cropY1 > 0) crop = {settings.cropX0, settings.cropY0, settings.cropX1, settings.cropY1};
  const uint64_t spp = uint64_t(settings.spp > 0 ? settings.spp : scene.sampler.sampleCount);
  const uint64_t range = settings.sampleEnd > settings.sampleBegin ? settings.sampleEnd - settings.sampleBegin : spp;
  const uint64_t cropPixels = uint64_t(std::max(0, crop.Width())) * uint64_t(std::max(0, crop.Height()));
  CheckRenderMemory(EstimateRenderMemory(crop, settings.filmPrecision, cropPixels * range, settings, RenderThreads()));
  // Checked second: beyond memory is the likelier reason, and the one a user can act on.
  const uint64_t pixels = uint64_t(camera.width) * uint64_t(camera.height);
  if (pixels > kMaxImagePixels)
    throw Error(fmt::format("the image has {} pixels ({}x{}); at most {} are supported (32-bit pixel keys)", pixels,
                            camera.width, camera.height, kMaxImagePixels));
}

}  // namespace wf
