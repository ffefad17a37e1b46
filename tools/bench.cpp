// bench: kernel microbenchmarks (Google Benchmark) on queues captured from real scenes.
// Intersection: camera (coherent), first-bounce (incoherent) and shadow rays, through Embree's
// stream API on our SoA columns and through 16-wide packets, on one thread, so the figures are
// per core. Usage: bench [scene.xml ...] [--benchmark_filter=...] (default: the Cornell box and,
// when present, Nori's bunny and table scenes).
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "kernels/camera_rays.h"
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
  state.counters["Mrays/s"] = benchmark::Counter(double(n) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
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
    GenerateCameraRays(cam, work, 1, 0, n, &q, &slots);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(n));
}

void RegisterAll(const std::vector<std::string>& scenes) {
  for (const std::string& path : scenes) {
    const std::string name = ShortName(path);
    benchmark::RegisterBenchmark(("camera_rays/" + name).c_str(), BenchCameraRays, path)->Unit(benchmark::kMillisecond);
    const std::pair<const char*, RayKind> kinds[] = {{"camera", RayKind::kCamera},
                                                      {"bounce", RayKind::kBounce},
                                                      {"shadow", RayKind::kShadow},
                                                      {"bounce_occluded", RayKind::kBounceOcclusion}};
    for (auto [kindName, kind] : kinds)
      for (auto [apiName, api] : {std::pair{"stream", TraceApi::kStream}, std::pair{"packet16", TraceApi::kPacket16}})
        benchmark::RegisterBenchmark(("intersect_" + std::string(kindName) + "/" + apiName + "/" + name).c_str(),
                                     BenchIntersect, path, api, kind)
            ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace
}  // namespace wf

int main(int argc, char** argv) {
  // Scene paths are the arguments that are not --benchmark flags.
  std::vector<std::string> scenes;
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]).rfind("--", 0) == 0) rest.push_back(argv[i]);
    else scenes.push_back(argv[i]);
  }
  if (scenes.empty()) {
    const std::string root = std::filesystem::path(argv[0]).parent_path().string();
    scenes.push_back(std::string(PROJECT_DATA_DIR) + "/scenes/cbox/cbox.xml");
    for (const char* s : {"/scenes/pa1/bunny.xml", "/scenes/pa5/table/table_mis.xml"}) {
      const std::string p = std::string(NORI_SHARED_DIR) + s;
      if (std::filesystem::exists(p)) scenes.push_back(p);
    }
  }
  // Per-core figures: the bench itself never runs Embree on more than one thread.
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  wf::RegisterAll(scenes);
  int n = int(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
