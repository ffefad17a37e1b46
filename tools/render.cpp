// render: renders Nori XML scenes with the wavefront engine and writes EXR + PNG.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <tbb/global_control.h>

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/image.h"
#include "kernels/renderer.h"
#include "scene/scene_loader.h"
#include "tools/progress.h"

namespace {

// Set by SIGINT: the render stops after the wavefront in flight and writes what it has.
volatile std::sig_atomic_t gInterrupted = 0;
void OnInterrupt(int) { gInterrupted = 1; }

// "WxH" -> width, height; throws wf::Error on anything else.
void ParseResolution(const std::string& s, int& w, int& h) {
  char x = 0;
  char tail = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &tail) != 3 || (x != 'x' && x != 'X') || w <= 0 || h <= 0)
    throw wf::Error(fmt::format("--resolution: expected WxH with positive integers, got '{}'", s));
}

// Where the images of `scene` go: --output if given, else beside the scene (as Nori does).
std::string OutputExrPath(const std::string& scene, const std::string& output) {
  if (!output.empty()) return output;
  return std::filesystem::path(scene).replace_extension(".exr").string();
}

// Fails before a long render when its images could not be written afterwards.
void CheckWritableDirectory(const std::string& file) {
  std::filesystem::path dir = std::filesystem::path(file).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw wf::Error(fmt::format("cannot write '{}': directory '{}' does not exist", file, dir.string()));
  if (access(dir.c_str(), W_OK) != 0)
    throw wf::Error(fmt::format("cannot write '{}': directory '{}' is not writable", file, dir.string()));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Render Nori XML scenes with the wavefront path tracer; writes FILE.exr and a FILE.png preview."};
  std::vector<std::string> scenes;
  int spp = 0, threads = 0;
  uint64_t seed = 0;
  size_t wavefront = size_t(1) << 18;
  std::string output, resolution;
  bool planOnly = false, quiet = false, packets = false;
  std::vector<int> crop;
  std::string pass;
  app.add_option("scenes", scenes, "scene files (Nori XML)")->required()->check(CLI::ExistingFile);
  app.add_option("--spp", spp, "samples per pixel (default: the scene's sampler)")->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
  app.add_option("--seed", seed, "random seed (same seed, same image)");
  app.add_option("--output", output, "output EXR path (one scene only); the PNG goes beside it");
  app.add_option("--resolution", resolution, "override the camera's WxH, keeping its field of view");
  app.add_option("--wavefront", wavefront, "paths in flight per wavefront (bounds memory)")->check(CLI::PositiveNumber);
  app.add_option("--crop", crop, "render only pixels [x0,x1) x [y0,y1) (for merge)")->expected(4);
  app.add_option("--pass", pass, "render the i-th of n equal sample ranges, 1-based: i/n (for merge)");
  double timeLimit = 0;
  app.add_option("--time-limit", timeLimit, "seconds per scene: stop cleanly when reached, keeping the samples done")
      ->check(CLI::PositiveNumber);
  app.add_flag("--plan", planOnly, "print the stages each scene would run, and exit");
  app.add_flag("--packets", packets, "trace with rtcIntersect16 packets instead of the stream API");
  app.add_flag("-q,--quiet", quiet, "no progress display");
  CLI11_PARSE(app, argc, argv);

  std::signal(SIGINT, OnInterrupt);
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(threads));
  try {
    if (!output.empty() && scenes.size() > 1) throw wf::Error("--output needs exactly one scene");
    wf::RenderSettings settings;
    settings.spp = spp;
    settings.seed = seed;
    settings.wavefrontSize = wavefront;
    settings.accel.api = packets ? wf::TraceApi::kPacket16 : wf::TraceApi::kStream;
    if (!resolution.empty()) ParseResolution(resolution, settings.width, settings.height);
    if (!crop.empty()) {
      settings.cropX0 = crop[0];
      settings.cropY0 = crop[1];
      settings.cropX1 = crop[2];
      settings.cropY1 = crop[3];
    }
    int passIndex = 0, passCount = 0;
    if (!pass.empty()) {
      char slash = 0, tail = 0;
      if (std::sscanf(pass.c_str(), "%d%c%d%c", &passIndex, &slash, &passCount, &tail) != 3 || slash != '/' ||
          passCount < 1 || passIndex < 1 || passIndex > passCount)
        throw wf::Error(fmt::format("--pass: expected i/n with 1 <= i <= n, got '{}'", pass));
    }
    const bool partial = !crop.empty() || passCount > 0;
    for (const std::string& path : scenes) {
      const wf::SceneDesc scene = wf::LoadScene(path);
      if (passCount > 0) {
        // The i-th of n equal ranges of the sample indices [0, spp).
        const uint64_t spp = uint64_t(settings.spp > 0 ? settings.spp : scene.sampler.sampleCount);
        settings.sampleBegin = uint32_t(spp * uint64_t(passIndex - 1) / uint64_t(passCount));
        settings.sampleEnd = uint32_t(spp * uint64_t(passIndex) / uint64_t(passCount));
      }
      if (planOnly) {
        std::printf("%s", wf::DescribeScenePlan(scene).c_str());
        continue;
      }
      const std::string exr = OutputExrPath(path, output);
      const std::string png = std::filesystem::path(exr).replace_extension(".png").string();
      CheckWritableDirectory(exr);
      const auto start = std::chrono::steady_clock::now();
      settings.shouldStop = [&] {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return gInterrupted != 0 || (timeLimit > 0 && elapsed >= timeLimit);
      };
      wf::Progress progress(std::filesystem::path(path).filename().string());
      if (!quiet) settings.progress = [&](uint64_t d, uint64_t t) { progress.Update(d, t); };
      const wf::RenderResult r = wf::RenderScene(scene, settings);
      progress.Finish();
      // What merge needs to put the parts together, and to refuse parts of different renders.
      const std::map<std::string, std::string> header = {
          {"wf.scene", std::filesystem::absolute(path).string()},
          {"wf.integrator", scene.integrator.type},
          {"wf.seed", std::to_string(seed)},
          {"wf.fullSize", fmt::format("{} {}", r.width, r.height)},
          {"wf.crop", fmt::format("{} {} {} {}", r.cropX0, r.cropY0, r.cropX0 + r.image.Width(), r.cropY0 + r.image.Height())},
          {"wf.samples", fmt::format("{} {}", r.sampleBegin, r.sampleEnd)}};
      wf::WriteExr(exr, r.image, header, partial ? &r.weights : nullptr);
      wf::WritePng(png, r.image);
      if (r.stoppedEarly)
        std::fprintf(stderr, "render: %s: stopped early (%s) after %llu of %llu samples; the image holds those\n",
                     path.c_str(), gInterrupted ? "interrupted" : "time limit", (unsigned long long)r.samples,
                     (unsigned long long)r.plannedSamples);
      const double rays = double(r.closestRays + r.shadowRays);
      std::printf("%s: %dx%d, %d spp, %s: %.3f s render (+%.3f s build), %.2f M samples/s, %.2f M rays/s%s -> %s\n",
                  path.c_str(), r.width, r.height, r.spp, scene.integrator.type.c_str(), r.renderSeconds,
                  r.buildSeconds, r.samples / r.renderSeconds * 1e-6, rays / r.renderSeconds * 1e-6,
                  r.rejectedSamples ? fmt::format(", {} non-finite/negative samples dropped", r.rejectedSamples).c_str() : "",
                  exr.c_str());
      if (gInterrupted) break;  // Ctrl-C ends the batch after writing this scene's image
    }
  } catch (const wf::Error& e) {
    std::fprintf(stderr, "render: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render: internal error: %s\n", e.what());
    return 2;
  }
  // Interrupted: the images written are good but incomplete; say so to scripts (128 + SIGINT).
  return gInterrupted ? 130 : 0;
}
