#include "tools/render_output.h"

#include <exception>
#include <filesystem>
#include <future>
#include <utility>

#include <fmt/format.h>

#include "scene/dialect.h"

namespace wf {

std::string DescribeIntegrator(const IntegratorDesc& integrator) {
  std::string s = integrator.type;
  // The scene file's parameters are in the scene hash; these also come from --integrator.
  if (integrator.maxDepth >= 0) s += fmt::format(" maxDepth={}", integrator.maxDepth);
  if (!integrator.russianRoulette) s += " russianRoulette=false";
  return s;
}

PartialHeader MakeRenderHeader(const SceneDesc& scene, const RenderSettings& settings, const RenderExtent& extent,
                               const std::string& sceneHash) {
  PartialHeader h;
  h.scene = std::filesystem::absolute(scene.file).lexically_normal().string();
  h.identity.sceneHash = sceneHash;
  h.identity.dialect = DialectName(scene.dialect);
  h.identity.sampler = SamplerName(settings.sampler.value_or(scene.sampler.type));
  h.identity.integrator = DescribeIntegrator(scene.integrator);
  h.identity.seed = std::to_string(settings.seed);
  h.identity.fullSize = fmt::format("{} {}", extent.width, extent.height);
  h.identity.rayOffset = settings.fixedRayOffset > 0 ? fmt::format("fixed {}", settings.fixedRayOffset) : "error bound";
  h.x0 = extent.crop.x0;
  h.y0 = extent.crop.y0;
  h.x1 = extent.crop.x1;
  h.y1 = extent.crop.y1;
  h.record = {{h.x0, h.y0, h.x1, h.y1, extent.sampleBegin, extent.sampleEnd, 0, extent.SampleCount()}};
  return h;
}

RenderOutput::RenderOutput(std::string exr, PartialHeader header, ExrCompression compression, bool weights,
                           int writeThreads)
    : exr_(std::move(exr)), header_(std::move(header)), compression_(compression), weights_(weights),
      writeThreads_(writeThreads) {}

void RenderOutput::SetPrevious(PartialImage previous, uint64_t samplesDone) {
  previous_ = std::move(previous);
  previousDone_ = samplesDone;
  held_ = samplesDone;
}

void RenderOutput::SetCheckpointInterval(double seconds) { interval_ = seconds; }

MergedImage RenderOutput::Combine(const Image& image, const std::vector<float>& weights) const {
  if (previous_.image.Empty()) return {image, weights, 0};  // a fresh run: its own pixels, bit for bit
  const PartialImage current{image, weights, header_.x0, header_.y0, "this run"};
  return MergePartialImages({previous_, current}, header_.x0, header_.y0, header_.x1 - header_.x0,
                            header_.y1 - header_.y0);
}

void RenderOutput::WriteExrWith(const MergedImage& m, uint64_t done, bool weights) {
  PartialHeader h = header_;
  h.record.front().done = done;
  WriteExr(exr_, m.image, PartialHeaderAttributes(h), weights ? &m.weights : nullptr, compression_);
  held_ = done;
}

void RenderOutput::AfterWavefront(const Film& film, uint64_t samplesDone) {
  if (interval_ <= 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - lastWrite_).count() < interval_) return;
  // A partial image with its weights and record: what --resume continues after a SIGKILL.
  WriteExrWith(Combine(film.Develop(), film.WeightSum()), previousDone_ + samplesDone, true);
  lastWrite_ = std::chrono::steady_clock::now();  // the interval counts from the write's end
}

void RenderOutput::WriteFinal(const RenderResult& r) {
  const uint64_t done = previousDone_ + r.samples;
  const bool complete = done == header_.record.front().planned;
  const MergedImage m = Combine(r.image, r.weights);
  // The preview beside the EXR, on its own thread when there are several (both are atomic,
  // and both are finished, or the error reported, before the scene counts as done).
  const std::string png = std::filesystem::path(exr_).replace_extension(".png").string();
  std::future<void> preview;
  if (writeThreads_ > 1) preview = std::async(std::launch::async, [&] { WritePng(png, m.image); });
  std::exception_ptr failure;
  try {
    // An image stopped early keeps its weights whatever was asked: --resume continues it.
    WriteExrWith(m, done, weights_ || !complete);
  } catch (...) {
    failure = std::current_exception();
  }
  if (preview.valid()) preview.get();  // rethrows the preview's error
  else WritePng(png, m.image);
  if (failure) std::rethrow_exception(failure);
}

}  // namespace wf
