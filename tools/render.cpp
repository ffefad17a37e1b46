// render: renders Nori XML scenes with the wavefront engine and writes EXR + PNG.
// A batch (several scenes, directories, list files) renders one scene after another with one
// progress display, keeps going past a scene that fails, and ends with a summary table.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <tbb/global_control.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "core/error.h"
#include "core/image.h"
#include "core/simd_math.h"
#include "kernels/render_memory.h"
#include "kernels/renderer.h"
#include "scene/scene_hash.h"
#include "scene/scene_loader.h"
#include "scene/scene_warnings.h"
#include "tools/batch_inputs.h"
#include "tools/batch_report.h"
#include "tools/cli_checks.h"
#include "tools/dialect_option.h"
#include "tools/exr_compression_option.h"
#include "tools/progress.h"
#include "tools/render_limits.h"
#include "tools/render_output.h"
#include "tools/render_resume.h"
#include "tools/render_signals.h"

namespace fs = std::filesystem;

namespace {

// Threads the outputs are written with (EXR compression, the PNG beside it): --threads, or
// all cores.
int gWriteThreads = 1;

// Exit statuses: a script can tell a failed scene from a wrong command line; a stop signal
// (tools/render_signals.h) gives 128 + its number.
constexpr int kExitSceneFailed = 1, kExitUsage = 2, kExitSignalBase = 128;

// Loaded scenes are kept from the checking pass to their render while their meshes fit in this
// much memory together; beyond it each is loaded again just before it renders.
constexpr size_t kKeepLoadedBytes = size_t(512) << 20;

struct Options {
  std::vector<std::string> inputs;
  int spp = 0, threads = 0;
  uint64_t seed = wf::kRenderDefaultSeed;
  size_t wavefront = wf::RenderSettings().wavefrontSize, stream = wf::RenderSettings().streamSize;
  std::string accelQuality = "high";
  wf::ExrCompression exrCompression = wf::ExrCompression::kZip;
  bool robust = false, filmFloat = false;
  float fixedOffset = 0;
  std::string output, outputDir, resolution, pass, integrator, report, sampler;
  std::vector<int> crop;
  wf::Dialect dialect = wf::Dialect::kNori;
  double timeLimit = 0, checkpoint = 0;
  bool resume = false;
  bool planOnly = false, quiet = false, packets = false, stageTimes = false;
  // Derived from the above in main, once the command line is parsed.
  int passIndex = 0, passCount = 0;                   ///< --pass i/n (0: not given)
  std::optional<wf::IntegratorDesc> integratorDesc;  ///< --integrator
};

// One scene of the batch, from the checking pass to the summary row.
struct BatchItem {
  wf::BatchEntry entry;
  std::optional<wf::SceneDesc> scene;  ///< loaded (kept within kKeepLoadedBytes)
  wf::RenderSettings settings;         ///< with this scene's sample range
  wf::PartialHeader header;            ///< what its EXR's header will say (identity, record)
  wf::ResumePoint resume;              ///< --resume: what its output holds already
  std::string exr;
  wf::BatchRow row;
  bool warned = false;  ///< its warnings were printed (by the checking pass)
};

// "WxH" -> width, height (checked when parsed: wf::cli::Resolution).
void ParseResolution(const std::string& s, int& w, int& h) {
  const auto size = wf::cli::ParseResolution(s);
  if (!size) throw wf::Error(fmt::format("--resolution: '{}' is not WxH", s));
  std::tie(w, h) = *size;
}

// "i/n" -> 1 <= i <= n; throws wf::Error on anything else.
void ParsePass(const std::string& s, int& index, int& count) {
  char slash = 0, tail = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &index, &slash, &count, &tail) != 3 || slash != '/' || count < 1 ||
      index < 1 || index > count)
    throw wf::Error(fmt::format("--pass: expected i/n with 1 <= i <= n, got '{}'", s));
}

// Fails before a long render when its images could not be written afterwards.
void CheckWritableDirectory(const std::string& file) {
  fs::path dir = fs::path(file).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw wf::Error(fmt::format("cannot write '{}': directory '{}' does not exist", file, dir.string()));
  if (access(dir.c_str(), W_OK) != 0)
    throw wf::Error(fmt::format("cannot write '{}': directory '{}' is not writable", file, dir.string()));
}

// --output-dir, created if missing; throws wf::Error with the reason in one line.
void CreateOutputDirectory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw wf::Error(fmt::format("--output-dir: cannot create '{}': {}", dir, ec.message()));
  if (!fs::is_directory(dir, ec)) throw wf::Error(fmt::format("--output-dir: '{}' is not a directory", dir));
}

// The output EXR of an entry: --output, else under --output-dir, else beside the scene (as Nori).
std::string OutputExrPath(const wf::BatchEntry& e, const Options& o) {
  if (!o.output.empty()) return o.output;
  if (!o.outputDir.empty()) return (fs::path(o.outputDir) / (e.outputName + ".exr")).string();
  return fs::path(e.scene).replace_extension(".exr").string();
}

// The settings every scene shares, from the options.
wf::RenderSettings BaseSettings(const Options& o) {
  wf::RenderSettings s;
  s.spp = o.spp;
  s.seed = o.seed;
  wf::SamplerType sampler;
  if (wf::ParseSamplerName(o.sampler, &sampler)) s.sampler = sampler;  // CLI checked the name
  s.wavefrontSize = o.wavefront;
  s.streamSize = o.stream;
  s.accel.robust = o.robust;
  s.accel.quality = o.accelQuality == "low"      ? wf::AccelOptions::Quality::kLow
                    : o.accelQuality == "medium" ? wf::AccelOptions::Quality::kMedium
                                                 : wf::AccelOptions::Quality::kHigh;
  s.filmPrecision = o.filmFloat ? wf::FilmPrecision::kFloat : wf::FilmPrecision::kDouble;
  s.fixedRayOffset = o.fixedOffset;
  s.accel.api = o.packets ? wf::TraceApi::kPacket16 : wf::TraceApi::kStream;
  s.stageTimes = o.stageTimes;
  if (!o.resolution.empty()) ParseResolution(o.resolution, s.width, s.height);
  if (!o.crop.empty()) {
    s.cropX0 = o.crop[0];
    s.cropY0 = o.crop[1];
    s.cropX1 = o.crop[2];
    s.cropY1 = o.crop[3];
  }
  return s;
}

// This scene's settings: --pass takes the i-th of n equal ranges of its sample indices [0, spp).
wf::RenderSettings SceneSettings(const wf::SceneDesc& scene, const Options& o, wf::RenderSettings s) {
  if (o.passCount > 0) {
    const uint64_t spp = uint64_t(s.spp > 0 ? s.spp : scene.sampler.sampleCount);
    s.sampleBegin = uint32_t(spp * uint64_t(o.passIndex - 1) / uint64_t(o.passCount));
    s.sampleEnd = uint32_t(spp * uint64_t(o.passIndex) / uint64_t(o.passCount));
  }
  return s;
}

size_t MeshBytes(const wf::SceneDesc& scene) {
  size_t bytes = 0;
  for (const wf::MeshDesc& m : scene.meshes)
    bytes += m.positions.size() * sizeof(wf::Vec3) + m.normals.size() * sizeof(wf::Vec3) +
             m.uvs.size() * sizeof(wf::Vec2) + m.indices.size() * (sizeof(uint32_t) + sizeof(float));
  return bytes;
}

void PrintError(const std::string& message) { std::fprintf(stderr, "render: error: %s\n", message.c_str()); }

void Fail(BatchItem& item, const std::string& message) {
  item.row.status = wf::BatchStatus::kFailed;
  item.row.note = message;
  PrintError(message);
}

// Loads an entry's scene (applying --integrator) into `item`, or marks it failed or skipped.
// A <test> file found in a directory is skipped; named directly, it is an error.
void LoadItem(BatchItem& item, const Options& o) {
  try {
    wf::SceneFile file = wf::LoadSceneFile(item.entry.scene);
    if (file.test) {
      const std::string what = fmt::format("a <test type=\"{}\"> file, not a scene (stattest runs it)", file.test->type);
      if (!item.entry.fromDirectory) return Fail(item, file.test->where.ToString() + ": " + what);
      item.row.status = wf::BatchStatus::kSkipped;
      item.row.note = what;
      std::fprintf(stderr, "render: %s: skipped, %s\n", item.entry.scene.c_str(), what.c_str());
      return;
    }
    item.scene = std::move(*file.scene);
    wf::ApplyDialect(*item.scene, o.dialect);
    if (o.integratorDesc) item.scene->integrator = *o.integratorDesc;
    if (!o.quiet && !item.warned) {  // once per scene, though a scene may be loaded twice
      for (const std::string& w : item.scene->warnings) std::fprintf(stderr, "render: warning: %s\n", w.c_str());
      for (const std::string& w : wf::SceneWarnings(*item.scene)) std::fprintf(stderr, "render: warning: %s\n", w.c_str());
    }
    item.warned = true;
  } catch (const wf::Error& e) {
    Fail(item, e.what());  // scene errors read "file:line:col: problem"
  } catch (const std::exception& e) {
    Fail(item, fmt::format("{}: {}", item.entry.scene, e.what()));
  }
}

// The checking pass: every entry loaded (failures recorded and reported at once, before any
// render), outputs resolved and checked. Throws wf::Error for a usage error.
std::vector<BatchItem> PrepareBatch(const Options& o) {
  const std::vector<wf::BatchEntry> entries = wf::ExpandSceneInputs(o.inputs);
  const wf::RenderSettings base = BaseSettings(o);
  std::vector<BatchItem> items;
  size_t keptBytes = 0;
  for (const wf::BatchEntry& entry : entries) {
    BatchItem& item = items.emplace_back();
    item.entry = entry;
    item.row.scene = entry.scene;
    if (!entry.error.empty()) {
      Fail(item, entry.error);
      continue;
    }
    LoadItem(item, o);
    if (!item.scene) continue;
    item.settings = SceneSettings(*item.scene, o, base);
    wf::CheckPassAndCrop(*item.scene, item.settings, o.pass, o.passCount, entry.scene);
    try {
      wf::CheckRenderFits(*item.scene, item.settings);  // a film or queues beyond memory fail now, not later
    } catch (const wf::Error& e) {
      item.scene.reset();
      Fail(item, fmt::format("{}: {}", entry.scene, e.what()));
      continue;
    }
    const wf::RenderExtent extent = wf::ComputeRenderExtent(*item.scene, item.settings);
    item.header = wf::MakeRenderHeader(*item.scene, item.settings, extent, wf::SceneContentHash(*item.scene));
    item.row.integrator = item.scene->integrator.type;
    item.row.dialect = wf::DialectName(o.dialect);
    item.row.plannedSamples = extent.SampleCount();
    keptBytes += MeshBytes(*item.scene);
    if (keptBytes > kKeepLoadedBytes) item.scene.reset();  // loaded again just before it renders
  }
  // Outputs: --output is for one scene; no two scenes may write the same file.
  std::map<std::string, const BatchItem*> writers;
  for (BatchItem& item : items) {
    if (item.row.status != wf::BatchStatus::kOk || o.planOnly) continue;
    if (!o.output.empty() && !writers.empty())
      throw wf::Error("--output needs exactly one scene; use --output-dir for a batch");
    item.exr = OutputExrPath(item.entry, o);
    const auto [at, fresh] = writers.emplace(fs::absolute(item.exr).lexically_normal().string(), &item);
    if (!fresh)
      throw wf::Error(fmt::format("scenes '{}' and '{}' would both write '{}'", at->second->entry.scene,
                                  item.entry.scene, item.exr));
    if (!o.resume) continue;
    item.resume = wf::ReadResumePoint(item.exr, item.header);  // a mismatch is a usage error
    item.row.plannedSamples -= std::min(item.row.plannedSamples, item.resume.done);  // the display's share
  }
  return items;
}

// The summary row of a finished render. Its spp is the samples per pixel this render takes
// (a pass's share), its samples those of this run (a resumed render's own).
void FillRow(wf::BatchRow& row, const wf::RenderResult& r, const std::string& exr) {
  row.spp = int(r.sampleEnd - r.sampleBegin);
  row.sampler = wf::SamplerName(r.sampler);
  row.width = r.width;
  row.height = r.height;
  row.renderSeconds = r.renderSeconds;
  row.buildSeconds = r.buildSeconds;
  row.samples = r.samples;
  row.plannedSamples = r.plannedSamples;
  row.rays = r.closestRays + r.shadowRays;
  row.rejectedSamples = r.rejectedSamples;
  row.output = exr;
  if (r.rejectedSamples) row.note = fmt::format("{} non-finite/negative samples dropped", r.rejectedSamples);
  if (r.stoppedEarly)
    row.status = wf::StopSignal() ? wf::BatchStatus::kInterrupted : wf::BatchStatus::kStoppedEarly;
}

// The samples a render took, as its line states them: "64 spp", "16 spp (pass 2/4: samples
// [16, 32) of 64)", then how a resumed or stopped render stands against its plan.
std::string SamplesPhrase(const wf::RenderResult& r, const Options& o, uint64_t held) {
  std::string s = o.passCount > 0 ? fmt::format("{} spp (pass {}: samples [{}, {}) of {})", r.sampleEnd - r.sampleBegin,
                                                o.pass, r.sampleBegin, r.sampleEnd, r.spp)
                                  : fmt::format("{} spp", r.spp);
  const uint64_t planned = r.firstSample + r.plannedSamples;
  if (r.firstSample > 0) s += fmt::format(", resumed at {} of {} samples", r.firstSample, planned);
  if (r.stoppedEarly) s += fmt::format(", stopped at {} of {} samples", held, planned);
  return s;
}

// --resume on an output that holds every sample already: says so, renders nothing.
bool AlreadyComplete(BatchItem& item) {
  if (!item.resume.Complete()) return false;
  std::printf("%s: %s holds all %llu samples of this render already (--resume): nothing to render\n",
              item.entry.scene.c_str(), item.exr.c_str(), (unsigned long long)item.resume.planned);
  std::fflush(stdout);
  const wf::SampleBlock& b = item.header.record.front();
  item.row.spp = int(b.s1 - b.s0);
  std::sscanf(item.header.identity.fullSize.c_str(), "%d %d", &item.row.width, &item.row.height);
  item.row.output = item.exr;
  item.row.note = "already complete (--resume)";
  return true;
}

// The writer of an item's images: checkpoints, and the earlier run's pixels when resuming.
std::unique_ptr<wf::RenderOutput> MakeOutput(const BatchItem& item, const Options& o) {
  const bool weights = !o.crop.empty() || !o.pass.empty() || o.checkpoint > 0 || o.resume;
  auto out = std::make_unique<wf::RenderOutput>(item.exr, item.header, o.exrCompression, weights, gWriteThreads);
  out->SetCheckpointInterval(o.checkpoint);
  if (item.resume.found) {
    out->SetPrevious(wf::ReadResumePixels(item.exr, item.header), item.resume.done);
    std::fprintf(stderr, "render: %s: resuming %s: %llu of %llu samples done, rendering the other %llu\n",
                 item.entry.scene.c_str(), item.exr.c_str(), (unsigned long long)item.resume.done,
                 (unsigned long long)item.resume.planned, (unsigned long long)(item.resume.planned - item.resume.done));
  }
  return out;
}

// One line per scene on stdout (scripts such as tools/path_tracer_report.sh read it), then
// with --stage-times the stages' share of the render.
void PrintSceneLine(const BatchItem& item, const wf::SceneDesc& scene, const wf::RenderResult& r, const Options& o,
                    uint64_t held) {
  const wf::BatchRow& row = item.row;
  const std::string integrator = scene.integrator.type + (scene.dialect == wf::Dialect::kNori ? "" : " (eth)");
  std::printf("%s: %dx%d, %s, %s: %.3f s render (+%.3f s build), %.2f M samples/s, %.2f M rays/s, "
              "queues %.1f MB%s%s -> %s\n",
              item.entry.scene.c_str(), r.width, r.height, SamplesPhrase(r, o, held).c_str(), integrator.c_str(),
              r.renderSeconds, r.buildSeconds, row.SamplesPerSecond() * 1e-6, row.RaysPerSecond() * 1e-6,
              r.queueBytes / 1048576.0, r.rejectedSamples ? (", " + row.note).c_str() : "",
              r.sampler == wf::SamplerType::kSobol ? ", sobol sampler" : "", item.exr.c_str());
  if (!r.stageSeconds.empty()) {
    // Wall time summed over the threads, plan order.
    double total = 0;
    for (const auto& [name, seconds] : r.stageSeconds) total += seconds;
    std::string line = fmt::format("{}: stage times (ms, summed over threads):", item.entry.scene);
    for (const auto& [name, seconds] : r.stageSeconds)
      line += fmt::format(" {} {:.2f} ({:.1f}%),", name, seconds * 1e3, total > 0 ? 100.0 * seconds / total : 0.0);
    line.back() = '\n';
    std::fputs(line.c_str(), stdout);
  }
  std::fflush(stdout);
}

// Renders one prepared scene and writes its images; fills its summary row.
void RenderItem(BatchItem& item, size_t index, const Options& o, wf::BatchProgress& progress) {
  if (AlreadyComplete(item)) return;
  if (!item.scene) LoadItem(item, o);  // not kept from the checking pass
  if (!item.scene) return;
  const wf::SceneDesc scene = std::move(*item.scene);
  item.scene.reset();
  std::unique_ptr<wf::RenderOutput> output;
  try {
    if (!o.outputDir.empty()) CreateOutputDirectory(fs::path(item.exr).parent_path().string());
    CheckWritableDirectory(item.exr);
    output = MakeOutput(item, o);
  } catch (const std::exception& e) {
    return Fail(item, fmt::format("{}: {}", item.entry.scene, e.what()));
  }
  wf::RenderSettings settings = item.settings;
  settings.firstSample = item.resume.done;
  progress.BeginScene(index, fs::path(item.entry.scene).filename().string());
  const auto start = std::chrono::steady_clock::now();
  settings.shouldStop = [&] {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return wf::StopSignal() != 0 || (o.timeLimit > 0 && elapsed >= o.timeLimit);
  };
  settings.afterWavefront = [&](const wf::Film& film, uint64_t done) { output->AfterWavefront(film, done); };
  if (!o.quiet) settings.progress = [&](uint64_t d, uint64_t t) { progress.Update(d, t); };
  wf::RenderResult r;
  try {
    r = wf::RenderScene(scene, settings);
  } catch (const std::exception& e) {
    progress.EndScene(0);
    const bool ours = dynamic_cast<const wf::Error*>(&e) != nullptr;
    return Fail(item, fmt::format("{}: {}{}", item.entry.scene, ours ? "" : "internal error: ", e.what()));
  }
  progress.EndScene(r.samples);
  try {
    output->WriteFinal(r);
  } catch (const std::exception& e) {
    return Fail(item, fmt::format("{}: {}", item.entry.scene, e.what()));
  }
  FillRow(item.row, r, item.exr);
  const uint64_t held = output->SamplesHeld(), planned = r.firstSample + r.plannedSamples;
  if (r.stoppedEarly) {
    const int sig = wf::StopSignal();
    std::fprintf(stderr,
                 "render: %s: stopped early (%s) after %llu of %llu samples; the image holds those "
                 "(--resume renders the rest)\n",
                 item.entry.scene.c_str(), sig ? wf::StopSignalName(sig) : "time limit", (unsigned long long)held,
                 (unsigned long long)planned);
  }
  PrintSceneLine(item, scene, r, o, held);
}

void AddOptions(CLI::App& app, Options& o) {
  app.add_option("scenes", o.inputs,
                 "scene files (Nori XML), directories (every *.xml below, sorted; <test> files skipped) "
                 "or scene lists (@FILE or FILE.txt: one path per line, relative to the list, # comments)")
      ->required();
  using wf::cli::IntegerIn;
  app.add_option("--spp", o.spp, "samples per pixel (default: the scene's sampler)")
      ->check(IntegerIn<int>(1, std::numeric_limits<int>::max()));
  app.add_option("--threads", o.threads, "worker threads; 0, the default, uses all cores")
      ->check(IntegerIn<int>(0, 1024));
  app.add_option("--seed", o.seed, "random seed (same seed, same image)")
      ->check(IntegerIn<uint64_t>(0, std::numeric_limits<uint64_t>::max()));
  app.add_option("--sampler", o.sampler, "path sampler instead of the scene's: independent or sobol")
      ->check(CLI::IsMember({"independent", "sobol"}));
  app.add_option("--output", o.output, "output EXR path (one scene only); the PNG preview goes beside it")
      ->check(wf::cli::OutputWithExtension(".exr", "the PNG preview is written beside it"));
  app.add_option("--output-dir", o.outputDir,
                 "write each scene's EXR and PNG here (created if missing), named after the scene; "
                 "scenes found in a directory keep their path below it");
  app.add_option("--resolution", o.resolution, "override the camera's WxH, keeping its field of view")
      ->check(wf::cli::Resolution());
  app.add_option("--integrator", o.integrator, "render with this integrator (its default properties) instead of the scene's");
  wf::AddDialectOption(app, &o.dialect);
  app.add_option("--wavefront", o.wavefront, "samples per wavefront: traced, then splatted together")
      ->check(IntegerIn<size_t>(1, size_t(1) << 30));
  app.add_option("--stream", o.stream, "paths one thread carries through all bounces at a time (bounds memory)")
      ->check(IntegerIn<size_t>(1, size_t(1) << 30));
  app.add_option("--accel-quality", o.accelQuality, "Embree BVH build quality: low, medium, high")
      ->check(CLI::IsMember({"low", "medium", "high"}));
  app.add_flag("--robust", o.robust, "Embree's robust traversal (watertight; slower)");
  app.add_flag("--film-float", o.filmFloat, "accumulate the film in float instead of double");
  wf::AddExrCompressionOption(app, &o.exrCompression, "the EXR");
  app.add_option("--fixed-offset", o.fixedOffset,
                 "offset rays leaving surfaces by this fixed distance instead of the error bound (Nori: 1e-4)")
      ->check(wf::cli::RealAbove(0));
  // The process-wide maths mode (core/simd_math.h), set at parse time: before any render starts.
  app.add_option_function<std::string>(
         "--math", [](const std::string& v) { wf::SimdMath m = wf::SimdMath::kHighway; wf::ParseSimdMath(v, &m); wf::SetSimdMath(m); },
         "exp/log/sin/cos in the SIMD kernels: exact (libm), highway (default) or approx (~1e-6 error)")
      ->check([](const std::string& v) {
        wf::SimdMath m = wf::SimdMath::kHighway;
        return wf::ParseSimdMath(v, &m) ? std::string() : fmt::format("expected one of {}, got '{}'", wf::SimdMathChoices(), v);
      });
  app.add_option("--crop", o.crop, "render only pixels [x0,x1) x [y0,y1) (for merge)")->expected(4);
  app.add_option("--pass", o.pass, "render the i-th of n equal sample ranges, 1-based: i/n (for merge)");
  app.add_option("--time-limit", o.timeLimit, "seconds per scene: stop cleanly when reached, keeping the samples done")
      ->check(wf::cli::RealAbove(0));
  app.add_option("--checkpoint", o.checkpoint,
                 "rewrite the EXR every S seconds during the render (atomically, a partial with its weights "
                 "and sample record), so a kill loses at most S seconds; --resume continues it")
      ->check(wf::cli::RealAbove(0));
  app.add_flag("--resume", o.resume,
               "continue the partial EXR an earlier run of this same render left (stopped, killed, "
               "checkpointed): render only the samples it lacks; no EXR yet: render from scratch");
  app.add_option("--report", o.report, "write the batch summary to FILE.csv or FILE.json (format by extension)");
  app.add_flag("--plan", o.planOnly, "print the stages each scene would run, and exit");
  app.add_flag("--packets", o.packets, "trace with rtcIntersect16 packets instead of the stream API");
  app.add_flag("--stage-times", o.stageTimes,
               "after each scene, print each stage's wall time summed over the threads, and its share");
  app.add_flag("-q,--quiet", o.quiet, "no progress display and no warnings (errors are still printed)");
}

// Renders (or, with --plan, describes) the prepared batch; returns the exit status.
int RunBatch(std::vector<BatchItem>& items, const Options& o, std::chrono::steady_clock::time_point wallStart) {
  bool failed = false;
  if (o.planOnly) {
    for (BatchItem& item : items) {
      if (item.row.status == wf::BatchStatus::kOk && !item.scene) LoadItem(item, o);
      try {
        if (item.scene) std::printf("%s", wf::DescribeScenePlan(*item.scene).c_str());
      } catch (const wf::Error& e) {
        Fail(item, e.what());
      }
      failed |= item.row.status == wf::BatchStatus::kFailed;
    }
    return failed ? kExitSceneFailed : 0;
  }
  // The display counts the scenes that will render (failed and skipped ones are reported already).
  std::vector<uint64_t> planned;
  for (const BatchItem& item : items)
    if (item.row.status == wf::BatchStatus::kOk) planned.push_back(item.row.plannedSamples);
  wf::BatchProgress progress(planned, o.timeLimit);
  size_t index = 0;
  for (BatchItem& item : items) {
    if (item.row.status != wf::BatchStatus::kOk) continue;
    if (wf::StopSignal()) {
      item.row.status = wf::BatchStatus::kNotRun;  // a stop signal ends the batch after the scene in flight
      continue;
    }
    RenderItem(item, index++, o, progress);
  }
  std::vector<wf::BatchRow> rows;
  for (const BatchItem& item : items) {
    rows.push_back(item.row);
    failed |= item.row.status == wf::BatchStatus::kFailed;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  // One scene: its line above says it all (and scripts parse stdout); a batch gets the table.
  if (items.size() > 1) std::printf("\n%s", wf::FormatBatchTable(rows, wall).c_str());
  if (!o.report.empty()) {
    try {
      wf::WriteBatchReport(o.report, rows, wall);
    } catch (const wf::Error& e) {
      PrintError(e.what());
      failed = true;
    }
  }
  if (failed && items.size() > 1)
    std::fprintf(stderr, "render: %d of %zu scenes failed (exit status 1); the others were rendered\n",
                 wf::CountBatch(rows, wall).failed, items.size());
  // Stopped by a signal: the images written are good but incomplete; say so to scripts as a
  // shell would (128 + the signal: 130 SIGINT, 138 SIGUSR1, 143 SIGTERM).
  if (wf::StopSignal()) return kExitSignalBase + wf::StopSignal();
  return failed ? kExitSceneFailed : 0;
}

}  // namespace

int main(int argc, char** argv) {
  const auto wallStart = std::chrono::steady_clock::now();
  CLI::App app{"Render Nori XML scenes with the wavefront path tracer; writes FILE.exr and a FILE.png preview.\n"
               "Exit status: 0 all rendered, 1 a scene failed (the others still render), 2 bad usage, "
               "128 + N stopped by signal N (130 SIGINT, 138 SIGUSR1, 143 SIGTERM)."};
  Options o;
  AddOptions(app, o);
  if (const std::optional<int> status = wf::cli::Parse(app, argc, argv, "render")) return *status;
  wf::InstallStopSignals();
  std::unique_ptr<tbb::global_control> limit;
  if (o.threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(o.threads));
  gWriteThreads = o.threads > 0 ? o.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  wf::SetImageWriteThreads(gWriteThreads);
  std::vector<BatchItem> items;
  try {
    if (!o.outputDir.empty()) CreateOutputDirectory(o.outputDir);  // a report may go in it
    if (!o.output.empty()) CheckWritableDirectory(o.output);
    if (!o.report.empty()) {
      wf::ReportFormatFor(o.report);
      CheckWritableDirectory(o.report);
    }
    if (!o.output.empty() && !o.outputDir.empty()) throw wf::Error("--output and --output-dir exclude each other");
    if (!o.pass.empty()) ParsePass(o.pass, o.passIndex, o.passCount);
    wf::CheckCropOption(o.crop);
    if (!o.integrator.empty()) o.integratorDesc = wf::MakeIntegratorOverride(o.integrator);
    items = PrepareBatch(o);
  } catch (const std::exception& e) {
    PrintError(e.what());
    return kExitUsage;
  }
  return RunBatch(items, o, wallStart);
}
