// calibrate_imgdiff: measures the regression suite's statistical comparison (tools/analysis/image_comparison.h
// at tools/regression_suite.h's settings) on its own scenes.
//   (a) False alarms: P pairs of correct render groups per scene (seeds 1..2P): each group
//       against the stored reference, and the pairs against each other. Reported with the
//       Clopper-Pearson 95% interval, overall and per check.
//   (b) Power: for each change of data/references/changes.txt and a uniform brightening, the
//       smallest relative change caught 95% of the time. Per seed, the change is rendered at one
//       magnitude e1 with the seed of an unchanged group, and the groups in between (pass by pass,
//       base + (e / e1) (changed - base), exact for changes linear in the image) are bisected
//       for the smallest e that fails; the 95th percentile over the seeds is the figure. e1 comes
//       from a pilot of 8 seeds (1.5 x their median). A validation renders the change at that
//       figure with fresh seeds and counts how often it is caught, and by which checks.
// A tool, not a test: at the default 100 pairs it renders ~1000 groups (minutes per scene).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <boost/math/distributions/beta.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/image.h"
#include "scene/scene_loader.h"
#include "tools/cli_checks.h"
#include "tools/regression_suite.h"

namespace {

using Group = std::vector<wf::Image>;

struct Options {
  std::string data = PROJECT_DATA_DIR;
  int pairs = 100, powerSeeds = 40, validationSeeds = 40;
  std::vector<std::string> scenes, kinds;
  bool validate = true;
  wf::RegressionSettings settings;
};

// Clopper-Pearson interval of k successes in n at 95%.
std::pair<double, double> BinomialInterval(int k, int n) {
  using boost::math::beta_distribution;
  const double lo = k == 0 ? 0.0 : boost::math::quantile(beta_distribution<>(k, n - k + 1), 0.025);
  const double hi = k == n ? 1.0 : boost::math::quantile(beta_distribution<>(k + 1, n - k), 0.975);
  return {lo, hi};
}

std::string Rate(int k, int n) {
  const auto [lo, hi] = BinomialInterval(k, n);
  return fmt::format("{}/{} = {:.2f}% [{:.2f}, {:.2f}]", k, n, 100.0 * k / n, 100.0 * lo, 100.0 * hi);
}

// Tallies of comparisons: failures overall and per check.
struct Tally {
  int n = 0, failed = 0, perCell = 0, whole = 0, windows = 0, exact = 0;
  double zSum = 0, zSquares = 0;  // of the whole-image z: mean 0 and sd 1 when calibrated
  void Add(const wf::ImageComparison& c) {
    ++n;
    zSum += c.imageWide.whole.z;
    zSquares += c.imageWide.whole.z * c.imageWide.whole.z;
    failed += !c.pass;
    perCell += !c.cells.pass;
    whole += !c.imageWide.wholePass;
    windows += !c.imageWide.windowsPass;
    exact += c.zeroVariance.failed > 0 || c.cells.nonFinite > 0;
  }
  std::string Text() const {
    const double mean = zSum / n, sd = std::sqrt(std::max(0.0, zSquares / n - mean * mean) * n / std::max(1, n - 1));
    return fmt::format("{}; per cell {}, whole image {}, windows {}, zero-variance/non-finite {}; whole-image z "
                       "{:+.2f} +- {:.2f}",
                       Rate(failed, n), perCell, whole, windows, exact, mean, sd);
  }
};

// base + f (changed - base), pass by pass.
Group Blend(const Group& base, const Group& changed, double f) {
  Group out = base;
  for (size_t k = 0; k < out.size(); ++k)
    for (size_t i = 0; i < 3 * out[k].PixelCount(); ++i)
      out[k].Data()[i] += float(f * (double(changed[k].Data()[i]) - double(base[k].Data()[i])));
  return out;
}

Group Scaled(const Group& g, double s) {
  Group out = g;
  for (wf::Image& im : out)
    for (size_t i = 0; i < 3 * im.PixelCount(); ++i) im.Data()[i] *= float(s);
  return out;
}

// The smallest e in (0, hi] for which fails(e), by bisection (fails assumed monotone); +inf
// when even hi passes.
double SmallestFailing(const std::function<bool(double)>& fails, double hi) {
  if (!fails(hi)) return INFINITY;
  double lo = 0;
  for (int i = 0; i < 14; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fails(mid) ? hi : lo) = mid;
  }
  return hi;
}

// The q-quantile of per-seed thresholds (nearest rank; +inf counts as largest).
double QuantileOf(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const size_t rank = size_t(std::clamp(std::ceil(q * double(v.size())) - 1.0, 0.0, double(v.size() - 1)));
  return v[rank];
}

std::string Percent(double e) { return std::isfinite(e) ? fmt::format("{:.2f}%", 100.0 * e) : std::string("not caught"); }

struct SceneRun {
  wf::RegressionCase c;
  wf::SceneDesc scene;
  wf::Image reference;
  std::vector<Group> groups;  // seeds 1..2P, unchanged
};

// Renders the scene's 2P correct groups one at a time (seeds 1..2P), each compared with the
// reference and each odd one with the one before; keeps the first powerSeeds for the power
// figures. Returns the scene's two table rows, and adds to the totals.
std::string FalseAlarms(const Options& o, SceneRun* run, Tally* againstRef, Tally* pairs) {
  Tally ref, two;
  Group previous;
  for (int k = 0; k < std::max(2 * o.pairs, o.powerSeeds); ++k) {
    Group g = wf::RenderPasses(run->scene, run->c, uint64_t(k + 1), o.settings);
    if (k < 2 * o.pairs) {
      ref.Add(wf::CompareWithReference(g, run->reference, o.settings));
      if (k % 2 == 1) two.Add(wf::CompareGroups(previous, g, o.settings));
    }
    if (k < o.powerSeeds) run->groups.push_back(g);
    previous = std::move(g);
  }
  for (Tally* t : {againstRef, pairs}) {
    const Tally& s = t == againstRef ? ref : two;
    t->n += s.n, t->failed += s.failed, t->perCell += s.perCell, t->whole += s.whole, t->windows += s.windows,
        t->exact += s.exact, t->zSum += s.zSum, t->zSquares += s.zSquares;
  }
  return fmt::format("| {0} | against the reference | {1} |\n| {0} | seed against seed | {2} |\n", run->c.name,
                     ref.Text(), two.Text());
}

// Per-seed thresholds of a change rendered at e1 (renders `seeds` changed groups).
std::vector<double> Thresholds(const Options& o, const SceneRun& run, const wf::SceneChange& ch, double e1,
                               int seeds) {
  const wf::SceneDesc changed = wf::ApplyChange(run.scene, ch, e1);
  std::vector<double> t;
  for (int k = 0; k < seeds; ++k) {
    const Group& base = run.groups[size_t(k)];
    const Group at = wf::RenderPasses(changed, run.c, uint64_t(k + 1), o.settings);
    t.push_back(SmallestFailing(
        [&](double e) { return !wf::CompareWithReference(Blend(base, at, e / e1), run.reference, o.settings).pass; },
        4 * e1));
  }
  return t;
}

// One power row: a scene change (or, with no change, a uniform brightening).
std::string Power(const Options& o, const SceneRun& run, const wf::SceneChange* ch) {
  const int seeds = std::min(o.powerSeeds, int(run.groups.size()));
  std::vector<double> t;
  double e95 = 0;
  std::string what = "uniform brightening";
  if (!ch) {
    for (int k = 0; k < seeds; ++k) {
      const Group& g = run.groups[size_t(k)];
      t.push_back(SmallestFailing(
          [&](double e) { return !wf::CompareWithReference(Scaled(g, 1 + e), run.reference, o.settings).pass; }, 1.0));
    }
    e95 = QuantileOf(t, 0.95);
  } else {
    what = fmt::format("{} of {}", ch->kind, ch->what);
    // A pilot at 5% sets the magnitude the change is rendered at: near the 95th percentile, where
    // the blend is most nearly exact.
    const std::vector<double> pilot = Thresholds(o, run, *ch, 0.05, std::min(8, seeds));
    double e1 = 1.5 * QuantileOf(pilot, 0.5);
    if (!std::isfinite(e1)) e1 = 0.5;
    t = Thresholds(o, run, *ch, e1, seeds);
    e95 = QuantileOf(t, 0.95);
  }
  // Validation: fresh renders of the change at the 95% figure (a brightening of fresh unchanged
  // renders), and which checks caught them.
  std::string validation = "-", decided = "-";
  if (o.validate && std::isfinite(e95)) {
    const wf::SceneDesc changed = ch ? wf::ApplyChange(run.scene, *ch, e95) : run.scene;
    Tally v;
    for (int k = 0; k < o.validationSeeds; ++k) {
      const Group g = wf::RenderPasses(changed, run.c, uint64_t(100000 + k), o.settings);
      v.Add(wf::CompareWithReference(ch ? g : Scaled(g, 1 + e95), run.reference, o.settings));
    }
    validation = Rate(v.failed, v.n);
    decided = fmt::format("{} / {} / {} / {}", v.perCell, v.whole, v.windows, v.exact);
  }
  return fmt::format("| {} | {} | {} | {} | {} | {} |\n", run.c.name, what, Percent(QuantileOf(t, 0.5)),
                     Percent(e95), validation, decided);
}

bool Wanted(const std::vector<std::string>& list, const std::string& v) {
  return list.empty() || std::find(list.begin(), list.end(), v) != list.end();
}

int Run(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  const auto progress = [&](const std::string& what) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "calibrate_imgdiff: %.0f s: %s\n", t, what.c_str());
  };
  const wf::RegressionSettings& s = o.settings;
  const std::vector<wf::SceneChange> changes = wf::ReadSceneChanges(o.data);
  std::string falseAlarms, power;
  Tally againstRef, pairs;
  // One scene at a time: its groups are freed before the next one's are rendered.
  for (const wf::RegressionCase& c : wf::ReadRegressionCases(o.data)) {
    if (!Wanted(o.scenes, c.name)) continue;
    SceneRun run{c, wf::LoadScene(o.data + "/scenes/" + c.scene),
                 wf::ReadImage(o.data + "/references/" + c.name + ".exr"), {}};
    falseAlarms += FalseAlarms(o, &run, &againstRef, &pairs);
    progress(c.name + ": false alarms done");
    if (Wanted(o.kinds, "brightening")) power += Power(o, run, nullptr);
    for (const wf::SceneChange& ch : changes)
      if (ch.scene == c.scene && Wanted(o.kinds, ch.kind)) {
        power += Power(o, run, &ch);
        progress(c.name + ": " + ch.kind + " done");
      }
  }
  std::printf("settings: %d passes of %d spp, %dx%d blocks, pool %d, alpha %g, pass fraction %g, reference %g spp\n\n",
              s.passes, s.sppPerPass, s.block, s.block, s.pool, s.alpha, s.passFraction, s.referenceSpp);
  std::printf("False alarms (failures of correct renders; 95%% Clopper-Pearson interval; failures per check; the "
              "whole-image z's mean and standard deviation):\n\n");
  std::printf("| scene | comparison | failed; per check; whole-image z |\n|---|---|---|\n%s", falseAlarms.c_str());
  std::printf("| all | against the reference | %s |\n| all | seed against seed | %s |\n\n", againstRef.Text().c_str(),
              pairs.Text().c_str());
  std::printf("Power (relative change caught by half and by 95%% of %d seeds; validation: caught at the 95%% figure "
              "in %d fresh renders, and by which checks: per cell / whole image / windows / zero-variance):\n\n",
              o.powerSeeds, o.validationSeeds);
  std::printf("| scene | change | caught 50%% | caught 95%% | validation | failed checks |\n"
              "|---|---|---|---|---|---|\n%s",
              power.c_str());
  std::printf("\n%.0f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"False-alarm rate and power of the regression suite's statistical image comparison, measured on its "
               "scenes. Prints Markdown tables."};
  Options o;
  app.add_option("--pairs", o.pairs, "pairs of correct render groups per scene (2 x pairs groups)")
      ->check(wf::cli::IntegerIn(1, 100000))->capture_default_str();
  app.add_option("--power-seeds", o.powerSeeds, "seeds per power figure")->check(wf::cli::IntegerIn(2, 100000))
      ->capture_default_str();
  app.add_option("--validation-seeds", o.validationSeeds, "fresh seeds that check each power figure")
      ->check(wf::cli::IntegerIn(1, 100000))->capture_default_str();
  app.add_flag("!--no-validate", o.validate, "skip the validation renders");
  app.add_option("--scenes", o.scenes, "reference names to run (default all), e.g. cbox,veach")->delimiter(',');
  app.add_option("--changes", o.kinds, "kinds to measure: brightening, albedo, alpha, ior, radiance (default all)")
      ->delimiter(',');
  app.add_option("--passes", o.settings.passes, "passes per group (the suite's by default)")
      ->check(wf::cli::IntegerIn(2, 4096))->capture_default_str();
  app.add_option("--spp", o.settings.sppPerPass, "samples per pixel per pass")->check(wf::cli::IntegerIn(1, 1 << 20))
      ->capture_default_str();
  app.add_option("--data", o.data, "the project's data directory")->capture_default_str();
  if (const std::optional<int> status = wf::cli::Parse(app, argc, argv, "calibrate_imgdiff")) return *status;
  try {
    return Run(o);
  } catch (const wf::Error& e) {
    std::fprintf(stderr, "calibrate_imgdiff: error: %s\n", e.what());
    return 2;
  }
}
