// bench: microbenchmarks (Google Benchmark) on queues captured from real scenes, one thread,
// so every figure is per core.
//   stage/<stage>@<bounce>/<scene>   each stage of the scene's integrator on the queues a real
//                                    render gave it (1 spp frame, second bounce by default)
//   frame/<integrator>/<scene>       a whole frame at 1 spp: paths/s, rays/s
//   embree/<integrator>/<scene>      only the Embree calls of that frame, on its very rays
//   paired/<integrator>/<scene>      the two back to back in every iteration: the median ratio
//   sampler/<integrator>/<scene>     a frame with the independent and one with the sobol
//                                    sampler back to back: the median CPU-time ratio (sobol's cost)
//   intersect_<kind>/<api>/<scene>   camera, first-bounce and shadow rays: stream, packet16 and single-ray calls
//   camera_rays/<scene>              camera ray generation alone
// After the run a table gives each frame's time over its bare Embree time (the overhead of
// everything that is not traversal), and the paired ratio where paired/ ran. Usage: bench [scene.xml ...] [--benchmark_filter=...];
// default scenes: data/bench/embree_cornell.xml, our Cornell box and, when ../shared is there,
// Nori's veach_mis and table_mis.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <unistd.h>
#include <exception>

#include "core/parallel.h"
#include "kernels/camera_rays.h"
#include "kernels/sample_dims.h"
#include "kernels/renderer.h"
#include "scene/dialect.h"
#include "scene/scene_loader.h"
#include "tools/bench_stages.h"
#include "kernels/resolve_hits.h"
#include "kernels/trace_rays.h"
#include "tools/bench_queues.h"

namespace wf {
namespace {

constexpr int kBenchResolution = 512;

std::string ShortName(const std::string& path) { return std::filesystem::path(path).stem().string(); }

// Scenes are captured once per API and shared by the benchmarks.
BenchScene& Scene(const std::string& path, TraceApi api) {
  static std::map<std::pair<std::string, int>, std::unique_ptr<BenchScene>> cache;
  auto& slot = cache[{path, int(api)}];
  if (!slot) {
    AccelOptions accel;
    accel.api = api;
    slot = CaptureBenchScene(path, kBenchResolution, kBenchResolution, accel);
  }
  return *slot;
}

enum class RayKind { kCamera, kBounce, kShadow, kBounceOcclusion };

void BenchIntersect(benchmark::State& state, std::string path, TraceApi api, RayKind kind) {
  BenchScene& s = Scene(path, api);
  RayQueue rays;
  ShadowQueue shadows;
  const RayQueue& src = kind == RayKind::kCamera ? s.camera : s.bounce;
  const ShadowQueue& srcShadow = kind == RayKind::kShadow ? s.shadows : s.bounceShadows;
  const bool closest = kind == RayKind::kCamera || kind == RayKind::kBounce;
  const Coherence coherence = (kind == RayKind::kCamera || kind == RayKind::kShadow) ? Coherence::kCoherent
                                                                                      : Coherence::kIncoherent;
  const size_t n = closest ? src.size : srcShadow.size;
  for (auto _ : state) {
    // Restoring the rays (tfar is overwritten) is a memcpy, small next to traversal.
    if (closest) {
      CopyRays(src, &rays);
      for (size_t b = 0; b < n; b += kTraceChunk) s.tracer->Intersect(rays, b, std::min(n, b + kTraceChunk), coherence);
    } else {
      CopyRays(srcShadow, &shadows);
      for (size_t b = 0; b < n; b += kTraceChunk) s.tracer->Occluded(shadows, b, std::min(n, b + kTraceChunk), coherence);
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(n));
  state.counters["rays"] = benchmark::Counter(double(n), benchmark::Counter::kIsIterationInvariantRate);
}

void BenchCameraRays(benchmark::State& state, std::string path) {
  BenchScene& s = Scene(path, TraceApi::kStream);
  const CameraModel cam = MakeCameraModel(s.desc.camera, kBenchResolution, kBenchResolution);
  const WorkRange work{cam.width, cam.height, 0, 0, cam.width, cam.height, 0, 1};
  const size_t n = size_t(work.SampleCount());
  RayQueue q;
  SampleSlots slots;
  q.Reserve(n);
  slots.Reserve(n);
  for (auto _ : state) {
    GenerateCameraRays(cam, work, PathSampler(SamplerType::kIndependent, 1), 0, n, &q, &slots);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(n));
}

// About 65536 paths per frame (one stream), at the scene's aspect ratio: big enough for
// realistic queues, small enough to capture every stage's input.
void FrameSize(const SceneDesc& d, int& w, int& h) {
  const double scale = std::sqrt(65536.0 / (double(d.camera.width) * d.camera.height));
  w = std::max(16, int(std::lround(d.camera.width * scale)));
  h = std::max(16, int(std::lround(d.camera.height * scale)));
}

// Stage inputs (integrator empty: the scene's) or a frame's traces (the given integrator, in
// the render's streams).
StageCapture& Capture(const std::string& path, const std::string& integrator) {
  static std::map<std::pair<std::string, std::string>, std::unique_ptr<StageCapture>> cache;
  auto& slot = cache[{path, integrator}];
  if (!slot) {
    int w, h;
    FrameSize(LoadBenchScene(path), w, h);
    slot = CaptureStages(path, integrator, w, h, 1, integrator.empty() ? 0 : RenderSettings().streamSize);
  }
  return *slot;
}

void BenchStage(benchmark::State& state, std::string path, size_t index) {
  StageCapture& c = Capture(path, "");
  const StageSnapshot& snap = c.stages[index];
  RenderContext& ctx = *c.context;
  const size_t n = size_t(c.paths);
  WavefrontQueues work;
  work.Reserve(n);
  TraceCounters counters;
  Film film(ctx.inputs.camera.width, ctx.inputs.camera.height, ctx.crop, c.scene.camera.filter);
  for (auto _ : state) {
    state.PauseTiming();
    snap.queues.CopyTo(&work);
    state.ResumeTiming();
    if (snap.step.stage == Stage::kSplat) {
      const SampleSlots& s = work.slots;
      const WorkRange& wr = ctx.inputs.work;  // the frame's first (and only) wavefront, as RunWavefront splats it
      film.SplatGrid(CropWindow{wr.x0, wr.y0, wr.x1, wr.y1}, 0, s.filmX.data(), s.filmY.data(), s.radianceR.data(),
                     s.radianceG.data(), s.radianceB.data(), s.size);
    } else {
      SerialRegion serial;  // as the scheduler runs it: one stream on this thread
      RunStage(snap.step, ctx.plan, snap.bounce, ctx.inputs, 0, n, work, work.slots, 0, counters);
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(snap.Items()));
}

// The scene under `integrator` and the settings of a 1-spp frame of FrameSize.
struct FrameSetup {
  FrameSetup(const std::string& path, const std::string& integrator) : scene(LoadBenchScene(path)) {
    scene.integrator.type = integrator;
    settings.spp = 1;
    FrameSize(scene, settings.width, settings.height);
  }
  double Render() const { return RenderScene(scene, settings).renderSeconds; }
  SceneDesc scene;
  RenderSettings settings;
};

// A whole 1-spp frame through RenderScene (BVH build excluded: manual time is the render's).
void BenchFrame(benchmark::State& state, std::string path, std::string integrator) {
  const FrameSetup frame(path, integrator);
  double paths = 0, rays = 0;
  for (auto _ : state) {
    const RenderResult r = RenderScene(frame.scene, frame.settings);
    state.SetIterationTime(r.renderSeconds);
    paths = double(r.samples);
    rays = double(r.closestRays + r.shadowRays);
  }
  state.counters["paths"] = benchmark::Counter(paths, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["rays"] = benchmark::Counter(rays, benchmark::Counter::kIsIterationInvariantRate);
}

// The Embree calls of a captured frame, each batch on a fresh copy of its rays (the copies not
// timed): the seconds spent in the calls, and the rays traced.
struct Replay {
  explicit Replay(const StageCapture& c) : capture(c) {
    rays.Reserve(size_t(c.paths));
    shadows.Reserve(size_t(c.paths));
  }
  double Run(double* count) {
    const RayTracer& tracer = *capture.context->tracer;
    double seconds = 0;
    *count = 0;
    for (const RayBatch& b : capture.batches) {
      if (b.closest) CopyRays(b.rays, &rays);
      else CopyRays(b.shadows, &shadows);
      const size_t n = b.closest ? b.rays.size : b.shadows.size;
      const auto t0 = std::chrono::steady_clock::now();
      for (size_t i = 0; i < n; i += kTraceChunk) {
        if (b.closest) tracer.Intersect(rays, i, std::min(n, i + kTraceChunk), b.coherence);
        else tracer.Occluded(shadows, i, std::min(n, i + kTraceChunk), b.coherence);
      }
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      *count += double(n);
    }
    benchmark::ClobberMemory();
    return seconds;
  }
  const StageCapture& capture;
  RayQueue rays;
  ShadowQueue shadows;
};

// Only the Embree calls of the same frame, on copies of the rays it traced.
void BenchFrameEmbree(benchmark::State& state, std::string path, std::string integrator) {
  Replay replay(Capture(path, integrator));
  double count = 0;
  for (auto _ : state) state.SetIterationTime(replay.Run(&count));
  state.counters["rays"] = benchmark::Counter(count, benchmark::Counter::kIsIterationInvariantRate);
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.empty() ? 0.0 : v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// A frame and its Embree replay back to back in every iteration. The two halves of a pair run
// within some 20 ms of each other, so a change in the other tenants' load mostly falls on
// both: the median of the pairs' ratios ("overhead") is the steadiest figure of the overhead
// on a shared machine. frame_ms and embree_ms are the halves' medians.
void BenchPaired(benchmark::State& state, std::string path, std::string integrator) {
  const FrameSetup setup(path, integrator);
  Replay replay(Capture(path, integrator));
  std::vector<double> frames, replays, ratios;
  double count = 0;
  for (auto _ : state) {
    const double frame = setup.Render(), embree = replay.Run(&count);
    state.SetIterationTime(frame + embree);
    frames.push_back(frame);
    replays.push_back(embree);
    ratios.push_back(frame / embree);
  }
  state.counters["frame_ms"] = Median(frames) * 1e3;
  state.counters["embree_ms"] = Median(replays) * 1e3;
  state.counters["overhead"] = Median(ratios);
}

// CPU seconds of one frame: the bench renders on one thread, so the process's CPU time is the
// frame's work, which other tenants' load changes far less than the wall time.
double FrameCpuSeconds(const FrameSetup& frame) {
  timespec a{}, b{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &a);
  frame.Render();
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &b);
  return double(b.tv_sec - a.tv_sec) + 1e-9 * double(b.tv_nsec - a.tv_nsec);
}

// The same frame with the independent and with the sobol sampler back to back in every
// iteration (in alternating order), timed by CPU time: "cost" is the median of the pairs'
// ratios sobol / independent, the steadiest figure of the sampler's cost per sample on a
// shared machine; independent_ms and sobol_ms are the halves' medians.
void BenchSamplerCost(benchmark::State& state, std::string path, std::string integrator) {
  FrameSetup independent(path, integrator), sobol(path, integrator);
  independent.settings.sampler = SamplerType::kIndependent;
  sobol.settings.sampler = SamplerType::kSobol;
  std::vector<double> a, b, ratios;
  for (auto _ : state) {
    const bool sobolFirst = a.size() % 2 == 1;
    const double t0 = FrameCpuSeconds(sobolFirst ? sobol : independent);
    const double t1 = FrameCpuSeconds(sobolFirst ? independent : sobol);
    const double ti = sobolFirst ? t1 : t0, ts = sobolFirst ? t0 : t1;
    state.SetIterationTime(ti + ts);
    a.push_back(ti);
    b.push_back(ts);
    ratios.push_back(ts / ti);
  }
  state.counters["independent_ms"] = Median(a) * 1e3;
  state.counters["sobol_ms"] = Median(b) * 1e3;
  state.counters["cost"] = Median(ratios);
}

// Integrators for whole frames: the three path tracers, with the scene's own maxDepth and
// roulette setting (so data/bench/embree_cornell.xml keeps Embree's 8 bounces, no roulette).
const char* const kFrameIntegrators[] = {"path_mats", "path_ems", "path_mis"};

void RegisterAll(const std::vector<std::string>& scenes) {
  for (const std::string& path : scenes) {
    const std::string name = ShortName(path);
    // Stages: capture first (cheap: one frame) to know which stages the scene's plan runs.
    StageCapture& c = Capture(path, "");
    for (size_t i = 0; i < c.stages.size(); ++i) {
      const StageSnapshot& s = c.stages[i];
      const std::string label = StageLabel(s.step) + "@" + std::to_string(s.bounce);
      benchmark::RegisterBenchmark(("stage/" + label + "/" + name).c_str(), BenchStage, path, i)
          ->Unit(benchmark::kMicrosecond);
    }
    for (const char* integrator : kFrameIntegrators) {
      benchmark::RegisterBenchmark(("frame/" + std::string(integrator) + "/" + name).c_str(), BenchFrame, path,
                                   std::string(integrator))
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("embree/" + std::string(integrator) + "/" + name).c_str(), BenchFrameEmbree, path,
                                   std::string(integrator))
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("paired/" + std::string(integrator) + "/" + name).c_str(), BenchPaired, path,
                                   std::string(integrator))
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("sampler/" + std::string(integrator) + "/" + name).c_str(), BenchSamplerCost,
                                   path, std::string(integrator))
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark(("camera_rays/" + name).c_str(), BenchCameraRays, path)->Unit(benchmark::kMillisecond);
    const std::pair<const char*, RayKind> kinds[] = {{"camera", RayKind::kCamera},
                                                      {"bounce", RayKind::kBounce},
                                                      {"shadow", RayKind::kShadow},
                                                      {"bounce_occluded", RayKind::kBounceOcclusion}};
    for (auto [kindName, kind] : kinds)
      for (auto [apiName, api] : {std::pair{"stream", TraceApi::kStream}, std::pair{"packet16", TraceApi::kPacket16},
                                   std::pair{"single", TraceApi::kSingle}})
        benchmark::RegisterBenchmark(("intersect_" + std::string(kindName) + "/" + apiName + "/" + name).c_str(),
                                     BenchIntersect, path, api, kind)
            ->Unit(benchmark::kMillisecond);
  }
}

// The console output, plus a closing table: each frame's time over its bare Embree time.
class OverheadReporter : public benchmark::ConsoleReporter {
 public:
  // Colour only on a terminal (logs and tests read the plain table).
  OverheadReporter() : ConsoleReporter(isatty(fileno(stdout)) ? OO_Defaults : OO_Tabular) {}
  // With --benchmark_repetitions the table uses each benchmark's median (with
  // --benchmark_enable_random_interleaving the frames and their Embree replays alternate, so a
  // change in the machine's load falls on both), and gives the ratio of the fastest
  // repetitions too: on a shared machine other tenants only ever add time, so the minimum is
  // the measurement least disturbed by them.
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      const double t = r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);
      const std::string name = r.run_name.str();
      if (r.run_type == Run::RT_Iteration && name.rfind("paired/", 0) == 0) {
        const auto o = r.counters.find("overhead");
        if (o != r.counters.end()) paired_[name.substr(7, name.find("/manual_time") - 7)].push_back(o->second.value);
      }
      if (r.run_type == Run::RT_Iteration) {
        const auto m = minimums_.find(name);
        minimums_[name] = m == minimums_.end() ? t : std::min(m->second, t);
      } else if (r.aggregate_name == "median") {
        medians_[name] = t;
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void PrintOverheads() const {
    const bool repeated = !medians_.empty();
    const auto& seconds = repeated ? medians_ : minimums_;  // one run: its only time
    bool header = false;
    for (const auto& [name, t] : seconds) {
      if (name.rfind("frame/", 0) != 0) continue;
      std::string rest = name.substr(6);
      rest = rest.substr(0, rest.find("/manual_time"));
      const auto e = seconds.find("embree/" + rest + "/manual_time");
      if (e == seconds.end()) continue;
      if (!header) {
        std::printf("\n%-40s %12s %12s %9s", "frame", "whole (ms)", "embree (ms)", "overhead");
        if (repeated) std::printf(" %13s", "fastest reps");
        if (!paired_.empty()) std::printf(" %8s", "paired");
        std::printf("\n");
      }
      header = true;
      std::printf("%-40s %12.3f %12.3f %8.2fx", rest.c_str(), t * 1e3, e->second * 1e3, t / e->second);
      if (repeated) std::printf(" %12.2fx", minimums_.at(name) / minimums_.at(e->first));
      // The median over the repetitions of each repetition's median pair ratio.
      const auto p = paired_.find(rest);
      if (p != paired_.end()) std::printf(" %7.2fx", Median(p->second));
      std::printf("\n");
    }
  }

 private:
  std::map<std::string, double> medians_, minimums_;
  std::map<std::string, std::vector<double>> paired_;  ///< "integrator/scene": each repetition's ratio
};

constexpr const char* kUsage = R"(usage: bench [SCENE.xml ...] [--dialect NAME] [--benchmark_filter=REGEX] [Google Benchmark flags]
Microbenchmarks of the renderer, one thread, on queues captured from real renders of the scenes
given (default: data/bench/embree_cornell.xml, data/scenes/cbox/cbox.xml and, when ../shared
is there, Nori's veach_mis and table_mis). Families, each once per scene:
  stage/<stage>@<bounce>/<scene>     one stage of the scene's plan on the queues it read in a
                                     1-spp render (items/s)
  frame/<integrator>/<scene>         a whole 1-spp frame, path_mats, path_ems, path_mis (paths/s, rays/s)
  embree/<integrator>/<scene>        only that frame's Embree calls, replayed (rays/s)
  paired/<integrator>/<scene>        frame and replay back to back (frame_ms, embree_ms, overhead)
  sampler/<integrator>/<scene>       a frame with each sampler back to back (sobol's cost)
  intersect_<camera|bounce|shadow|bounce_occluded>/<stream|packet16|single>/<scene>
                                     intersection on captured 512x512 queues (rays/s)
  camera_rays/<scene>                camera ray generation
and once in all:
  math/<exp|log|sin|cos|sincos>/<exact|highway|approx>   the kernels' maths (evals/s)
  rng/<uniform4|sobol>/outputs:<1|4>                     the samplers on lanes (keys/s)
A closing table gives each frame's time over its Embree time. --dialect NAME reads the scenes as
that edition of Nori's format (as render --dialect). --benchmark_filter=REGEX selects
benchmarks by name (one that matches none is an error); --benchmark_list_tests=true lists them;
--benchmark_repetitions=N, --benchmark_min_time=S and the other --benchmark_* flags are Google
Benchmark's (listed below).
Exit status: 0 done, 2 bad usage (unknown option, unreadable scene, a filter matching nothing).
)";

// Exit status of a usage error.
constexpr int kExitUsage = 2;

}  // namespace
}  // namespace wf

int main(int argc, char** argv) {
  // Scene paths are the arguments that are not options; options are --help or Google
  // Benchmark's --benchmark_* flags.
  std::vector<std::string> scenes;
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(wf::kUsage, stdout);
      benchmark::PrintDefaultHelp();
      return 0;
    }
    if (arg == "--dialect" || arg.rfind("--dialect=", 0) == 0) {
      // Ours, not Google Benchmark's: the edition of Nori the scenes are read as.
      const std::string v = arg == "--dialect" ? (i + 1 < argc ? argv[++i] : "") : arg.substr(10);
      const std::optional<wf::Dialect> d = wf::DialectFromName(v);
      if (!d) {
        std::fprintf(stderr, "bench: --dialect: expected %s, got '%s'\n", wf::DialectChoices().c_str(), v.c_str());
        return wf::kExitUsage;
      }
      wf::SetBenchDialect(*d);
    } else if (arg.rfind("--benchmark_", 0) == 0) {
      rest.push_back(argv[i]);
    } else if (arg.rfind("-", 0) == 0) {
      std::fprintf(stderr, "bench: unknown option '%s' (see --help)\n", arg.c_str());
      return wf::kExitUsage;
    } else {
      scenes.push_back(arg);
    }
  }
  if (scenes.empty()) {
    const std::string root = std::filesystem::path(argv[0]).parent_path().string();
    scenes.push_back(std::string(PROJECT_DATA_DIR) + "/bench/embree_cornell.xml");
    scenes.push_back(std::string(PROJECT_DATA_DIR) + "/scenes/cbox/cbox.xml");
    for (const char* s : {"/scenes/pa5/veach_mi/veach_mis.xml", "/scenes/pa5/table/table_mis.xml"}) {
      const std::string p = std::string(NORI_SHARED_DIR) + s;
      if (std::filesystem::exists(p)) scenes.push_back(p);
    }
  }
  // Freed blocks stay in the heap instead of going back to the kernel (glibc returns blocks
  // above 128 KB with munmap): a frame then reuses the previous frame's queue and slot
  // buffers as a frame loop would, and pays for its work, not for ~2000 first-touch page
  // faults (several ms per 1-spp frame).
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  // Per-core figures: the bench itself never runs Embree on more than one thread.
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  // Flags first: a misspelt one is reported before the scenes' capture takes its seconds.
  int n = int(rest.size());
  benchmark::Initialize(&n, rest.data());
  if (benchmark::ReportUnrecognizedArguments(n, rest.data())) return wf::kExitUsage;
  try {
    wf::RegisterAll(scenes);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench: error: %s\n", e.what());
    return wf::kExitUsage;
  }
  wf::OverheadReporter reporter;
  const size_t ran = benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintOverheads();
  benchmark::Shutdown();
  if (ran == 0) {
    std::fprintf(stderr, "bench: no benchmark matches --benchmark_filter (see --help for the families)\n");
    return wf::kExitUsage;
  }
  return 0;
}
