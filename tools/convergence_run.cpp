#include "tools/convergence_run.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "core/image_merge.h"
#include "kernels/renderer.h"

namespace wf {
namespace {

// Samples per pixel are uint32 sample indices; stay far below their end.
constexpr uint32_t kMaxSpp = 1u << 28;

// CPU time of the whole process (all threads), in seconds.
double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// The running image: the passes merged with their filter-weight sums, as merge does for
// separate runs.
struct MergedPasses {
  Image image;
  std::vector<float> weights;

  void Add(const RenderResult& pass) {
    if (image.Empty()) {
      image = pass.image;
      weights = pass.weights;
      return;
    }
    MergedImage m = MergePartialImages({{image, weights, 0, 0, "merged passes"}, {pass.image, pass.weights, 0, 0, "pass"}},
                                       0, 0, image.Width(), image.Height());
    image = std::move(m.image);
    weights = std::move(m.weights);
  }
};

// One integrator's progressive render: its scene copy, merged image and time so far.
struct ProgressiveRun {
  SceneDesc scene;
  RenderSettings render;
  ConvergenceCurve curve;
  MergedPasses merged;
  double wall = 0, cpu = 0, sampling = 0;  ///< sampling: on the run's clock, without the build
  uint32_t done = 0, next = 1;  ///< samples per pixel merged, and in the next pass (0: finished)

  // Renders the next pass and records the step after it.
  void Advance(const Image& ref, const ConvergenceSettings& settings) {
    render.sampleBegin = done;
    render.sampleEnd = done + next;
    const double cpu0 = ProcessCpuSeconds();
    const auto wall0 = std::chrono::steady_clock::now();
    const RenderResult r = RenderScene(scene, render);
    const double passWall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double passCpu = ProcessCpuSeconds() - cpu0;
    // A progressive renderer builds the scene once; each later pass adds only its sampling.
    // The CPU clock cannot split a pass, so it takes the share of the pass's wall time that
    // counts (not developing the film, nor the rebuild after the first pass).
    auto cpuShare = [&](double s) { return passWall > 0 ? passCpu * std::min(1.0, s / passWall) : passCpu; };
    const double samplingCpu = cpuShare(r.renderSeconds);
    wall += r.renderSeconds + (done == 0 ? r.buildSeconds : 0);
    cpu += done == 0 ? cpuShare(r.renderSeconds + r.buildSeconds) : samplingCpu;
    const bool onCpu = settings.clock == ConvergenceClock::kCpu;
    sampling += onCpu ? samplingCpu : r.renderSeconds;
    merged.Add(r);
    done += next;

    ConvergenceStep step;
    step.spp = int(done);
    step.wallSeconds = wall;
    step.cpuSeconds = cpu;
    step.seconds = onCpu ? cpu : wall;
    step.error = CompareImages(settings.clamp ? ClampedToUnit(merged.image) : merged.image, ref).all;
    step.image = merged.image;
    curve.steps.push_back(std::move(step));
    if (settings.onStep) settings.onStep(curve);

    // Next pass: as many samples again (doubling), or what the measured rate says still fits
    // in the budget. A last pass under a quarter of the samples done would add a point too
    // close to this one to be worth its time.
    const double perSpp = sampling / done;
    const double left = settings.budgetSeconds - curve.steps.back().seconds;
    const double fits = perSpp > 0 ? std::floor(left / perSpp) : double(done);
    next = uint32_t(std::clamp(fits, 0.0, double(std::min(done, kMaxSpp - done))));
    if (next < std::max(1u, done / 4)) next = 0;
  }
};

}  // namespace

Image ClampedToUnit(const Image& image) {
  Image out = image;
  for (size_t i = 0; i < out.PixelCount() * 3; ++i) out.Data()[i] = std::clamp(out.Data()[i], 0.0f, 1.0f);
  return out;
}

ImageMetrics::Values ReferenceNoiseFloor(const Image& halfA, const Image& halfB, bool clamp) {
  const ImageMetrics::Values d =
      clamp ? CompareImages(ClampedToUnit(halfA), ClampedToUnit(halfB)).all : CompareImages(halfA, halfB).all;
  ImageMetrics::Values floor;
  floor.mse = d.mse / 4;
  floor.rmse = std::sqrt(floor.mse);
  floor.relMse = d.relMse / 4;
  floor.mape = NAN;
  return floor;
}

std::vector<ConvergenceCurve> RunConvergence(const SceneDesc& scene, const std::vector<std::string>& integrators,
                                             const Image& reference, const ConvergenceSettings& settings) {
  const int width = settings.width > 0 ? settings.width : scene.camera.width;
  const int height = settings.height > 0 ? settings.height : scene.camera.height;
  if (width != reference.Width() || height != reference.Height())
    throw Error(fmt::format("the reference is {}x{} but the render would be {}x{}: pass --resolution {}x{}",
                            reference.Width(), reference.Height(), width, height, reference.Width(),
                            reference.Height()));
  const Image ref = settings.clamp ? ClampedToUnit(reference) : reference;
  const std::vector<SamplerType> samplers =
      settings.samplers.empty() ? std::vector<SamplerType>{scene.sampler.type} : settings.samplers;
  std::vector<ProgressiveRun> runs(integrators.size() * samplers.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    const std::string& integrator = integrators[i / samplers.size()];
    runs[i].scene = scene;
    runs[i].scene.integrator.type = integrator;  // the other integrator properties stay valid
    runs[i].render.width = settings.width;
    runs[i].render.height = settings.height;
    runs[i].render.seed = settings.seed;
    runs[i].render.sampler = samplers[i % samplers.size()];
    runs[i].curve.integrator = integrator;
    runs[i].curve.sampler = samplers[i % samplers.size()];
  }
  // One pass of each in turn: a change in the machine's load (other jobs) falls on all alike.
  for (bool any = true; any;) {
    any = false;
    for (ProgressiveRun& run : runs)
      if (run.next > 0) run.Advance(ref, settings), any = true;
  }
  std::vector<ConvergenceCurve> curves;
  for (ProgressiveRun& run : runs) curves.push_back(std::move(run.curve));
  return curves;
}

double StepMetric(const ConvergenceStep& step, const std::string& metric) {
  if (metric == "rmse") return step.error.rmse;
  if (metric == "relmse") return step.error.relMse;
  if (metric == "mape") return step.error.mape;
  throw Error(fmt::format("unknown metric '{}' (rmse, relmse or mape)", metric));
}

double MetricAtTime(const ConvergenceCurve& curve, const std::string& metric, double seconds) {
  const auto& st = curve.steps;
  if (st.empty()) throw Error(fmt::format("{}: no step rendered", curve.integrator));
  if (seconds <= st.front().seconds) return StepMetric(st.front(), metric);
  for (size_t i = 1; i < st.size(); ++i) {
    if (seconds > st[i].seconds) continue;
    const double a = StepMetric(st[i - 1], metric), b = StepMetric(st[i], metric);
    if (!(a > 0 && b > 0)) return b;  // log-log needs positive errors
    const double t = std::log(seconds / st[i - 1].seconds) / std::log(st[i].seconds / st[i - 1].seconds);
    return std::exp(std::log(a) + t * (std::log(b) - std::log(a)));
  }
  return StepMetric(st.back(), metric);
}

size_t NearestStep(const ConvergenceCurve& curve, double seconds) {
  size_t best = 0;
  for (size_t i = 1; i < curve.steps.size(); ++i)
    if (std::abs(curve.steps[i].seconds - seconds) < std::abs(curve.steps[best].seconds - seconds)) best = i;
  return best;
}

}  // namespace wf
