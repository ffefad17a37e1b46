// convergence: error against a reference versus render time for several integrators on one
// scene. Writes NAME.csv (every step), NAME.svg (error vs time, one line per integrator) and
// NAME-equal-time.png (each integrator's image at the same time, and the reference).
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <tbb/global_control.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image.h"
#include "tools/analysis/render_provenance.h"
#include "kernels/renderer.h"
#include "scene/scene_loader.h"
#include "tools/dialect_option.h"
#include "tools/bitmap_font.h"
#include "tools/cli_checks.h"
#include "tools/convergence_run.h"
#include "tools/svg_plot.h"

namespace {

struct Options {
  std::string scene, reference, resolution, budget = "60s", outputDir = ".", name, metric = "relmse";
  std::vector<std::string> integrators = {"path_mats", "path_ems", "path_mis"};
  std::vector<std::string> samplers;  ///< empty: the scene's own
  std::vector<std::string> halves;  ///< two half renders of the reference, for its noise floor
  uint64_t seed = wf::kConvergenceDefaultSeed;
  int threads = 0;
  std::string clock = "wall";
  bool clamp = false, linearTime = false, quiet = false, allowCorrelated = false;
  wf::Dialect dialect = wf::Dialect::kNori;
};

// "60", "60s", "1.5m", "2min" -> seconds; throws wf::Error on anything else.
double ParseBudget(const std::string& s) {
  double v = 0;
  char unit[8] = {0};
  const int n = std::sscanf(s.c_str(), "%lf%7s", &v, unit);
  const std::string u = unit;
  double scale = 0;
  if (n == 1 || u == "s") scale = 1;
  else if (u == "m" || u == "min") scale = 60;
  if (n < 1 || scale == 0 || !(v > 0) || !std::isfinite(v))
    throw wf::Error(fmt::format("--budget: expected a positive time such as 60s or 2m, got '{}'", s));
  return v * scale;
}

// "WxH" -> width, height (checked when parsed: wf::cli::Resolution).
void ParseResolution(const std::string& s, int& w, int& h) {
  const auto size = wf::cli::ParseResolution(s);
  if (!size) throw wf::Error(fmt::format("--resolution: '{}' is not WxH", s));
  w = size->first;
  h = size->second;
}

// Fails before any rendering when the outputs could not be written afterwards.
void PrepareOutputDir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir) || access(dir.c_str(), W_OK) != 0)
    throw wf::Error(fmt::format("--output-dir: cannot write to '{}'", dir));
}

// Every integrator name is checked before the first render, so a typo in the last one does not
// cost the others' runs.
void CheckIntegrators(const wf::SceneDesc& scene, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    wf::SceneDesc s = scene;
    s.integrator.type = name;
    try {
      wf::DescribeScenePlan(s);
    } catch (const wf::Error& e) {
      throw wf::Error(fmt::format("--integrators: '{}' cannot render this scene ({})", name, e.what()));
    }
  }
}

void WriteTextFile(const std::string& path, const std::string& text) {
  wf::WriteFileAtomically(path, [&](const std::string& temp) {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    if (!out.flush()) throw wf::Error(fmt::format("cannot write '{}'", path));
  });
}

std::string CsvText(const std::vector<wf::ConvergenceCurve>& curves) {
  // seconds: on the run's clock; both clocks follow for comparison.
  std::string csv = "integrator,spp,seconds,rmse,relmse,mape,wall_seconds,cpu_seconds,sampler\n";
  for (const auto& c : curves)
    for (const auto& s : c.steps)
      csv += fmt::format("{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{}\n", c.integrator, s.spp, s.seconds,
                         s.error.rmse, s.error.relMse, s.error.mape, s.wallSeconds, s.cpuSeconds,
                         wf::SamplerName(c.sampler));
  return csv;
}

const char* MetricLabel(const std::string& metric) {
  return metric == "rmse" ? "RMSE" : metric == "mape" ? "MAPE" : "relMSE";
}

// The floor as a step, so StepMetric reads its metrics; NaN where there is none.
double FloorMetric(const wf::ImageMetrics::Values* floor, const std::string& metric) {
  if (!floor) return NAN;
  wf::ConvergenceStep s;
  s.error = *floor;
  return wf::StepMetric(s, metric);
}

// Error vs time, one line per integrator, a dashed Monte Carlo slope through the best final
// point (MSE-like metrics fall as 1/t, RMSE and MAPE as 1/sqrt(t)) to read the curves by, and
// the reference's noise floor when known.
std::string PlotSvg(const std::vector<wf::ConvergenceCurve>& curves, const Options& o, int w, int h,
                    const wf::ImageMetrics::Values* floor) {
  wf::LinePlot plot;
  plot.title = fmt::format("{} at {}x{}: {} vs time", std::filesystem::path(o.scene).filename().string(), w, h,
                           MetricLabel(o.metric));
  const std::string clock = o.clock == "cpu" ? "CPU time, all threads" : "wall time";
  plot.x = {fmt::format("{} [s]{}", clock, o.linearTime ? "" : " (log scale)"), !o.linearTime, o.linearTime};
  plot.y = {fmt::format("{} against the reference (log scale)", MetricLabel(o.metric)), true, false};
  const wf::ConvergenceCurve* best = &curves.front();
  for (const auto& c : curves) {
    wf::PlotSeries s{c.Label(), {}, {}, "", false};
    for (const auto& st : c.steps) s.x.push_back(st.seconds), s.y.push_back(wf::StepMetric(st, o.metric));
    plot.series.push_back(std::move(s));
    if (wf::StepMetric(c.steps.back(), o.metric) < wf::StepMetric(best->steps.back(), o.metric)) best = &c;
  }
  const double slope = o.metric == "relmse" ? -1.0 : -0.5;
  double t0 = INFINITY;
  for (const auto& c : curves) t0 = std::min(t0, c.steps.front().seconds);
  const auto& end = best->steps.back();
  wf::PlotSeries guide{slope == -1.0 ? "slope 1/t" : "slope 1/sqrt(t)", {}, {}, "#888888", true};
  for (int i = 0; i <= 32; ++i) {
    const double t = t0 * std::pow(end.seconds / t0, i / 32.0);
    guide.x.push_back(t);
    guide.y.push_back(wf::StepMetric(end, o.metric) * std::pow(t / end.seconds, slope));
  }
  plot.series.push_back(std::move(guide));
  const double f = FloorMetric(floor, o.metric);
  if (f > 0) {
    double t1 = 0;
    for (const auto& c : curves) t1 = std::max(t1, c.steps.back().seconds);
    plot.series.push_back({"reference noise", {t0, t1}, {f, f}, "#c03030", true});
  }
  return wf::RenderSvgPlot(plot);
}

// The panels side by side, each under a label bar (integrator, samples, time, error).
wf::Image EqualTimeImage(const std::vector<wf::ConvergenceCurve>& curves, double seconds, const wf::Image& reference,
                         const Options& o) {
  struct Panel {
    const wf::Image* image;
    std::vector<std::string> lines;
  };
  std::vector<Panel> panels;
  for (const auto& c : curves) {
    const auto& st = c.steps[wf::NearestStep(c, seconds)];
    panels.push_back({&st.image, {c.Label(), fmt::format("{} SPP {:.1f} S", st.spp, st.seconds),
                                  fmt::format("{} {:.3g}", MetricLabel(o.metric), wf::StepMetric(st, o.metric))}});
  }
  panels.push_back({&reference, {"reference", "", ""}});
  const int w = reference.Width(), h = reference.Height(), gap = 4;
  size_t longest = 1;
  for (const Panel& p : panels)
    for (const auto& l : p.lines) longest = std::max(longest, l.size());
  const int scale = std::clamp(w / (wf::kGlyphAdvance * int(longest) + 4), 1, 2);
  const int lineHeight = (wf::kGlyphHeight + 3) * scale, bar = 3 * lineHeight + 4;
  wf::Image out(int(panels.size()) * (w + gap) - gap, bar + h, wf::Color3(0.01f));
  for (size_t i = 0; i < panels.size(); ++i) {
    // The labels are drawn into the panel's own bar, so text too long for a small image is cut
    // at its edge instead of running into the next panel.
    wf::Image label(w, bar, wf::Color3(0.01f));
    for (int l = 0; l < 3; ++l)
      wf::DrawBitmapText(label, 2, 3 + l * lineHeight, panels[i].lines[size_t(l)], wf::Color3(0.8f), scale);
    const int x0 = int(i) * (w + gap);
    for (int y = 0; y < bar + h; ++y)
      for (int x = 0; x < w; ++x) out.Set(x0 + x, y, y < bar ? label.At(x, y) : panels[i].image->At(x, y - bar));
  }
  return out;
}

// What the comparison at equal time says: the error of each integrator at the time all reached
// (interpolated between steps) and its ratio to the best; with a known reference floor, also
// the error left after taking the floor off (what a noiseless reference would show).
void PrintSummary(const std::vector<wf::ConvergenceCurve>& curves, double seconds, const std::string& metric,
                  const wf::ImageMetrics::Values* floor) {
  const double f = FloorMetric(floor, metric);
  const bool corrected = metric != "rmse" && f > 0;  // RMSE does not add up; its square does
  double best = INFINITY, bestCorrected = INFINITY;
  for (const auto& c : curves) {
    const double v = wf::MetricAtTime(c, metric, seconds);
    best = std::min(best, v);
    bestCorrected = std::min(bestCorrected, v - f);
  }
  std::printf("at equal time %.2f s (the shortest run; %s interpolated in log-log between steps):\n", seconds,
              MetricLabel(metric));
  std::printf("  %-14s %10s %10s %12s %8s", "integrator", "spp/s", "final spp", MetricLabel(metric), "ratio");
  std::printf(corrected ? " %12s %8s\n" : "\n", "minus floor", "ratio");
  for (const auto& c : curves) {
    const double v = wf::MetricAtTime(c, metric, seconds);
    const auto& last = c.steps.back();
    std::printf("  %-14s %10.1f %10d %12.5g %7.2fx", c.Label().c_str(), last.spp / last.seconds, last.spp, v,
                v / best);
    if (corrected) std::printf(" %12.5g %7.2fx", v - f, (v - f) / bestCorrected);
    std::printf("\n");
  }
  if (floor) std::printf("reference noise floor: %s %.5g\n", MetricLabel(metric), f);
}

// The reference's noise floor from its two halves (checked against the reference's size).
wf::ImageMetrics::Values HalvesFloor(const Options& o, const wf::Image& reference) {
  const wf::Image a = wf::ReadImage(o.halves[0]), b = wf::ReadImage(o.halves[1]);
  for (const auto* im : {&a, &b})
    if (im->Width() != reference.Width() || im->Height() != reference.Height())
      throw wf::Error(fmt::format("--reference-halves: {}x{} image, but the reference is {}x{}", im->Width(),
                                  im->Height(), reference.Width(), reference.Height()));
  return wf::ReferenceNoiseFloor(a, b, o.clamp);
}

// Refuses a reference (or a half of it) that shares this run's random numbers: the run renders
// samples [0, n) with o.seed, and a render of the same seed over any of them would make the
// error fall towards the reference's rounding instead of measuring convergence.
void CheckIndependentReference(const Options& o) {
  std::vector<std::string> files = {o.reference};
  files.insert(files.end(), o.halves.begin(), o.halves.end());
  for (const std::string& file : files) {
    const wf::RenderProvenance ref = wf::ReadRenderProvenance(file);
    if (!ref.header || ref.header->identity.seed != std::to_string(o.seed)) continue;
    const std::string& sampler = ref.header->identity.sampler;
    if (!o.samplers.empty() && std::find(o.samplers.begin(), o.samplers.end(), sampler) == o.samplers.end())
      continue;  // another sampler's random numbers
    uint32_t s0 = UINT32_MAX, s1 = 0;  // the span of its record
    for (const wf::SampleBlock& b : ref.header->record) s0 = std::min(s0, b.s0), s1 = std::max(s1, b.s1);
    const std::string what = fmt::format(
        "{} was rendered with seed {} (samples [{}, {})), this run's: the run (samples from 0 up) would reuse its "
        "random numbers",
        file, o.seed, s0, s1);
    if (!o.allowCorrelated) throw wf::Error(what + "; pass another --seed (or --allow-correlated-reference)");
    std::fprintf(stderr, "convergence: warning: %s\n", what.c_str());
  }
}

int Run(const Options& o) {
  std::unique_ptr<tbb::global_control> limit;
  if (o.threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(o.threads));
  wf::ConvergenceSettings cs;
  cs.budgetSeconds = ParseBudget(o.budget);
  cs.clock = o.clock == "cpu" ? wf::ConvergenceClock::kCpu : wf::ConvergenceClock::kWall;
  cs.seed = o.seed;
  cs.clamp = o.clamp;
  for (const std::string& name : o.samplers) {
    wf::SamplerType t;
    if (!wf::ParseSamplerName(name, &t))
      throw wf::Error(fmt::format("--samplers: unknown sampler '{}' (independent or sobol)", name));
    cs.samplers.push_back(t);
  }
  if (!o.resolution.empty()) ParseResolution(o.resolution, cs.width, cs.height);
  if (!std::filesystem::is_regular_file(o.reference))
    throw wf::Error(fmt::format("--reference: '{}' does not exist", o.reference));
  CheckIndependentReference(o);
  const wf::Image reference = wf::ReadImage(o.reference);
  wf::SceneDesc scene = wf::LoadScene(o.scene);
  wf::ApplyDialect(scene, o.dialect);
  wf::ImageMetrics::Values floorValues;
  const wf::ImageMetrics::Values* floor = nullptr;
  if (!o.halves.empty()) floorValues = HalvesFloor(o, reference), floor = &floorValues;
  CheckIntegrators(scene, o.integrators);
  PrepareOutputDir(o.outputDir);
  const std::string stem = o.name.empty() ? "convergence-" + std::filesystem::path(o.scene).stem().string() : o.name;
  const std::string base = (std::filesystem::path(o.outputDir) / stem).string();
  const std::string ext = std::filesystem::path(o.reference).extension().string();
  if (!o.clamp && (ext == ".png" || ext == ".PNG"))
    std::fprintf(stderr, "convergence: note: an 8-bit PNG reference is clipped at 1; --clamp compares like with like\n");

  if (!o.quiet)
    cs.onStep = [](const wf::ConvergenceCurve& c) {
      const auto& s = c.steps.back();
      std::fprintf(stderr, "%-12s %7d spp %8.2f s  RMSE %.5g  relMSE %.5g  MAPE %.5g\n", c.Label().c_str(), s.spp,
                   s.seconds, s.error.rmse, s.error.relMse, s.error.mape);
    };
  const std::vector<wf::ConvergenceCurve> curves = wf::RunConvergence(scene, o.integrators, reference, cs);

  double equalTime = INFINITY;
  for (const auto& c : curves) equalTime = std::min(equalTime, c.steps.back().seconds);
  WriteTextFile(base + ".csv", CsvText(curves));
  WriteTextFile(base + ".svg", PlotSvg(curves, o, reference.Width(), reference.Height(), floor));
  wf::WritePng(base + "-equal-time.png", EqualTimeImage(curves, equalTime, reference, o));
  PrintSummary(curves, equalTime, o.metric, floor);
  std::printf("wrote %s.csv, %s.svg, %s-equal-time.png\n", base.c_str(), base.c_str(), base.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Error against a reference versus render time, for several integrators on one scene. Each integrator renders "
      "progressively (sample ranges [0,1), [1,2), [2,4), ... merged) until its budget is spent, one pass of each in "
      "turn; time counts the scene build once and the sampling of every pass. Writes NAME.csv, NAME.svg (error vs time) and "
      "NAME-equal-time.png (the images at the time all integrators reached, and the reference).\n"
      "Exit status: 0 done, 2 bad usage or input (missing reference, size mismatch, unknown integrator), 1 failure."};
  Options o;
  app.add_option("scene", o.scene, "scene file (Nori XML); its integrator is replaced")->required()->check(wf::cli::ExistingFile());
  app.add_option("--reference", o.reference, "reference image (.exr, or .png with --clamp), at the render's size")
      ->required();
  app.add_option("--samplers", o.samplers,
                 "comma-separated path samplers to run each integrator with: independent, sobol (default: the scene's)")
      ->delimiter(',');
  app.add_option("--integrators", o.integrators, "comma-separated integrators to compare")->delimiter(',')
      ->capture_default_str();
  app.add_option("--budget", o.budget, "time per integrator on --clock, e.g. 60s or 2m (the run takes about budget x integrators)")
      ->capture_default_str();
  app.add_option("--reference-halves", o.halves,
                 "two independent half renders merged into the reference (A,B): plots and subtracts its noise")
      ->delimiter(',')->expected(2);
  app.add_option("--resolution", o.resolution, "render at WxH (the reference's size), keeping the field of view")
      ->check(wf::cli::Resolution());
  app.add_option("--output-dir", o.outputDir, "where the CSV, SVG and PNG go (created if missing)")->capture_default_str();
  app.add_option("--name", o.name, "output file name stem (default: convergence-<scene stem>)");
  app.add_option("--seed", o.seed, "random seed (the default is never render's)")
      ->check(wf::cli::IntegerIn<uint64_t>(0, std::numeric_limits<uint64_t>::max()))->capture_default_str();
  app.add_flag("--allow-correlated-reference", o.allowCorrelated,
               "run even when the reference's header records this run's seed (its errors then mean little)");
  wf::AddDialectOption(app, &o.dialect);
  app.add_option("--metric", o.metric, "error plotted and summarised: relmse, rmse or mape")
      ->check(CLI::IsMember({"relmse", "rmse", "mape"}))->capture_default_str();
  app.add_option("--clock", o.clock, "time by wall clock, or by the process's CPU time (steady on a shared machine)")
      ->check(CLI::IsMember({"wall", "cpu"}))->capture_default_str();
  app.add_option("--threads", o.threads, "worker threads; 0, the default, uses all cores")
      ->check(wf::cli::IntegerIn<int>(0, 1024));
  app.add_flag("--clamp", o.clamp, "compare both images clamped to [0, 1] (for 8-bit references)");
  app.add_flag("--linear-time", o.linearTime, "linear time axis (default: log)");
  app.add_flag("-q,--quiet", o.quiet, "no line per step on stderr");
  if (const std::optional<int> status = wf::cli::Parse(app, argc, argv, "convergence")) return *status;
  try {
    return Run(o);
  } catch (const wf::Error& e) {
    std::fprintf(stderr, "convergence: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "convergence: internal error: %s\n", e.what());
    return 1;
  }
}
