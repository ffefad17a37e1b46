// imgdiff: compares images (EXR or PNG). Three modes, chosen by the options given:
//   metrics      imgdiff TEST REF            MSE, RMSE, relMSE, MAPE, max, PSNR; --heatmap
//   statistical  imgdiff T1 T2.. --against R1 [R2..]        per-block Welch t-tests and combined
//                                                           z of renders (tools/analysis/image_comparison.h)
//                imgdiff T --reference-mean M --reference-variance V   per-pixel z-test
//   moments      imgdiff R1 R2.. --write-mean M --write-variance V
// Exit status: 0 pass, 1 the check failed (threshold, statistical test), 2 bad usage or input.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "tools/analysis/heatmap.h"
#include "core/image.h"
#include "tools/analysis/image_comparison.h"
#include "tools/analysis/image_metrics.h"
#include "core/partial_header.h"
#include "tools/analysis/pixel_statistics.h"
#include "tools/analysis/render_provenance.h"
#include "tools/cli_checks.h"

namespace {

struct Options {
  std::vector<std::string> images;
  // metrics
  std::string metric = "rmse";
  double threshold = 0;
  bool thresholdGiven = false;
  bool clamp = false;
  std::string sideBySide;
  int shrink = 1, blur = 0;
  // heatmap (metrics: per-pixel error; statistical: per-cell |z|)
  std::string heatmap, heatmapError = "relative", colormap = "viridis";
  double heatmapMax = 0;
  bool heatmapLog = false;
  // statistical
  std::vector<std::string> against;
  std::string referenceMean, referenceVariance, testVariance;
  int block = 8, pool = 1;
  double referenceSpp = 0;
  bool blockGiven = false, luminance = false;
  double alpha = 0.01, passFraction = 0.99;
  // moments
  std::string writeMean, writeVariance;
};

std::string Size(const wf::Image& im) { return fmt::format("{}x{}", im.Width(), im.Height()); }

void CheckSameSize(const wf::Image& a, const std::string& pathA, const wf::Image& b, const std::string& pathB) {
  if (a.Width() != b.Width() || a.Height() != b.Height())
    throw wf::Error(
        fmt::format("{} is {} but {} is {}: images must have the same size", pathA, Size(a), pathB, Size(b)));
}

std::vector<wf::Image> ReadAll(const std::vector<std::string>& paths, const std::string& sizeOf,
                               const wf::Image* like) {
  std::vector<wf::Image> images;
  for (const std::string& p : paths) {
    images.push_back(wf::ReadImage(p));
    if (like)
      CheckSameSize(images.back(), p, *like, sizeOf);
    else if (images.size() > 1)
      CheckSameSize(images.back(), p, images[0], paths[0]);
  }
  return images;
}

// The statistical mode takes its renders as independent samples of the pixel means. Two of
// render's EXRs of one render (equal identities, core/partial_header.h; other files cannot be
// checked) hold the same samples where their sample records overlap, and under the sobol
// sampler are parts of one scrambled sequence even where they do not: such a pair is refused,
// naming both files (tools/analysis/render_provenance.h).
void CheckIndependentRenders(const std::vector<std::string>& paths) {
  std::vector<wf::RenderProvenance> renders;
  for (const std::string& p : paths) renders.push_back(wf::ReadRenderProvenance(p));
  wf::CheckNoRenderTwice(renders);
}

void PrintMetrics(const wf::ImageMetrics& m) {
  std::printf("%-6s %12s %12s %12s %12s %12s %9s %12s %12s\n", "", "MSE", "RMSE", "relMSE", "MAPE", "max", "PSNR",
              "mean", "mean(ref)");
  auto row = [](const char* name, const wf::ImageMetrics::Values& v) {
    std::printf("%-6s %12.6g %12.6g %12.6g %12.6g %12.6g %9.3f %12.6g %12.6g\n", name, v.mse, v.rmse, v.relMse, v.mape,
                v.maxError, v.psnr, v.meanTest, v.meanReference);
  };
  const char* names[] = {"r", "g", "b"};
  for (int c = 0; c < 3; ++c) row(names[c], m.channel[size_t(c)]);
  row("all", m.all);
}

// Three panels with a 4-pixel gap: the two images and their magnified difference.
void WriteSideBySide(const std::string& path, const wf::Image& a, const wf::Image& b, int shrink) {
  const int w = a.Width(), h = a.Height(), gap = 4;
  wf::Image out(3 * w + 2 * gap, h, wf::Color3(0.2f));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const wf::Color3 ta = a.At(x, y), tb = b.At(x, y);
      out.Set(x, y, ta);
      out.Set(w + gap + x, y, tb);
      out.Set(2 * (w + gap) + x, y,
              wf::Color3(4 * std::fabs(ta.r - tb.r), 4 * std::fabs(ta.g - tb.g), 4 * std::fabs(ta.b - tb.b)));
    }
  if (shrink > 1) out = wf::BlockAverage(out, shrink);
  wf::WritePng(path, out);
}

// Per-pixel error through the colormap: linear from 0 to the 99th percentile rounded up to a
// short number (or --heatmap-max), or logarithmic over three decades below it. Clipping at a
// high percentile keeps a few fireflies from squeezing all other errors into the bottom colour;
// larger errors take the top colour.
void WriteErrorHeatmap(const Options& o, const wf::Image& a, const wf::Image& b) {
  const bool relative = o.heatmapError == "relative";
  const std::vector<float> e = wf::PixelErrors(a, b, relative);
  const double q99 = wf::Quantile(e, 0.99);
  double high = o.heatmapMax > 0 ? o.heatmapMax : wf::RoundUpToNice(q99 > 0 ? q99 : wf::Quantile(e, 1.0));
  wf::HeatmapScale scale = wf::MakeScale(high, o.heatmapLog);
  const auto above = std::count_if(e.begin(), e.end(), [&](float v) { return v > scale.high; });
  scale.clippedAbove = above > 0;
  wf::WritePng(o.heatmap, wf::RenderHeatmap(e, a.Width(), a.Height(), scale, wf::ParseColormap(o.colormap),
                                            wf::HeatmapMagnification(a.Height())));
  std::printf(
      "heatmap: %s, mean over r,g,b; %s %.4g .. %.4g (%s; %lld pixels above, drawn at the top colour), %s -> %s\n",
      relative ? "relative error |t - r| / (|r| + 0.01)" : "absolute error |t - r|", o.heatmapLog ? "log10" : "linear",
      scale.low, scale.high, o.heatmapMax > 0 ? "--heatmap-max" : "the 99th percentile rounded up",
      static_cast<long long>(above), o.colormap.c_str(), o.heatmap.c_str());
}

int RunMetrics(const Options& o) {
  if (o.images.size() != 2)
    throw wf::Error(fmt::format("comparing needs exactly two images (test and reference), got {}", o.images.size()));
  wf::Image a = wf::ReadImage(o.images[0]), b = wf::ReadImage(o.images[1]);
  CheckSameSize(a, o.images[0], b, o.images[1]);
  if (o.clamp)
    for (wf::Image* im : {&a, &b})
      for (size_t i = 0; i < im->PixelCount() * 3; ++i) im->Data()[i] = std::clamp(im->Data()[i], 0.0f, 1.0f);
  const wf::ImageMetrics m = wf::CompareImages(a, b);
  PrintMetrics(m);
  if (!o.sideBySide.empty()) WriteSideBySide(o.sideBySide, a, b, o.shrink);
  if (!o.heatmap.empty()) WriteErrorHeatmap(o, a, b);
  if (o.blur > 0)
    std::printf("mean |difference| after %dx%d box filter: %.6g\n", o.blur, o.blur,
                wf::BlurredMeanAbsDifference(a, b, o.blur));
  const auto& v = m.all;
  const std::map<std::string, double> values = {{"mse", v.mse},   {"rmse", v.rmse},    {"relmse", v.relMse},
                                                {"mape", v.mape}, {"max", v.maxError}, {"psnr", v.psnr}};
  const double value = values.at(o.metric);
  // PSNR falls as the error grows: it fails below the threshold, the others above it. Written
  // as "not within" so that a NaN metric (a NaN pixel) fails too.
  const bool failed = o.thresholdGiven && (o.metric == "psnr" ? !(value >= o.threshold) : !(value <= o.threshold));
  if (failed) {
    std::printf("FAIL: %s %.6g %s %.6g\n", o.metric.c_str(), value, o.metric == "psnr" ? "<" : ">", o.threshold);
    return 1;
  }
  return 0;
}

// The degrees of freedom of a variance image: from n renders (imgdiff --write-variance records
// n) n - 1, otherwise taken as known.
double VarianceDof(const std::string& path) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext != ".exr") return INFINITY;
  const auto attributes = wf::ReadExrAttributes(path);
  const auto it = attributes.find("wf.varianceRenders");
  const int n = it == attributes.end() ? 0 : std::atoi(it->second.c_str());
  return n >= 2 ? double(n - 1) : INFINITY;
}

// Both sides of the statistical mode, at cell (block) resolution, and a description.
struct StatisticalInputs {
  wf::PixelEstimate test, reference;
  int block = 1, width = 0, height = 0;  ///< cell size and the images' size in pixels
  std::string what;
};

// Samples per pixel of all the test renders together, from their wf.samples attributes.
double TestSamples(const std::vector<std::string>& paths) {
  double total = 0;
  for (const std::string& p : paths) {
    const double spp = wf::ReadRenderProvenance(p).SamplesPerPixel();
    if (spp <= 0)
      throw wf::Error(fmt::format("--reference-spp needs the test renders' sample counts, and {} records none "
                                  "(render's EXRs carry wf.record)",
                                  p));
    total += spp;
  }
  return total;
}

// Groups of independent renders, reduced to blocks. A lone reference is taken as exact (a
// converged render), or as one render of --reference-spp samples; a lone test image as one more
// render like the references, so its variance is theirs per render: s^2 (1 + 1/n) in all.
void ReadGroups(const Options& o, const std::vector<wf::Image>& tests, StatisticalInputs* in) {
  in->block = o.block;
  const std::vector<wf::Image> refs = ReadAll(o.against, o.images[0], &tests[0]);
  if (tests.size() < 2 && refs.size() < 2)
    throw wf::Error(
        "a statistical test needs a variance: give at least two independent test renders, or two references");
  if (o.referenceSpp > 0 && (refs.size() != 1 || tests.size() < 2))
    throw wf::Error("--reference-spp describes one reference render, against at least two test renders");
  const auto estimate = [&](const std::vector<wf::Image>& group) {
    return group.size() > 1 ? wf::EstimateFromRenders(group, in->block, o.luminance)
                            : wf::ExactEstimate(group[0], in->block, o.luminance);
  };
  in->test = estimate(tests);
  in->reference = estimate(refs);
  if (tests.size() == 1) {
    // The test image is one more render like the references: their noise per render is its own.
    wf::PixelEstimate one = wf::ScaledNoise(in->reference, double(refs.size() + 1));
    one.mean = in->test.mean;
    in->test = std::move(one);
    in->reference.variance.Fill(wf::Color3(0.0f));
    in->reference.noise.clear();
    in->reference.dof = INFINITY;
  }
  std::string reference = refs.size() > 1 ? fmt::format("{} reference renders", refs.size())
                                          : std::string("one exact reference");
  if (o.referenceSpp > 0) {
    const double testSamples = TestSamples(o.images);
    in->test = wf::WithReferenceNoise(in->test, testSamples, o.referenceSpp);
    reference = fmt::format("one reference render of {:g} spp (its variance {:.3g} of the test mean's)",
                            o.referenceSpp, testSamples / o.referenceSpp);
  }
  in->what = fmt::format("{} test render{} against {}, {}x{} blocks, {}, {}", tests.size(), tests.size() > 1 ? "s" : "",
                         reference, in->block, in->block, o.luminance ? "luminance" : "r, g, b",
                         o.pool > 0 ? fmt::format("variance pooled over {0}x{0} blocks", 2 * o.pool + 1)
                                    : std::string("variance not pooled"));
}

// Mitsuba's form: a mean and a per-pixel variance image, tested per pixel.
void ReadMeanAndVariance(const Options& o, const std::vector<wf::Image>& tests, StatisticalInputs* in) {
  if (o.blockGiven && o.block > 1)
    throw wf::Error(
        "--block needs independent renders (--against): a variance image lacks the covariance of neighbouring "
        "pixels, which the reconstruction filter correlates");
  in->block = 1;
  const wf::Image mean = wf::ReadImage(o.referenceMean), variance = wf::ReadImage(o.referenceVariance);
  CheckSameSize(mean, o.referenceMean, tests[0], o.images[0]);
  CheckSameSize(variance, o.referenceVariance, tests[0], o.images[0]);
  in->reference = wf::EstimateFromVariance(mean, variance, VarianceDof(o.referenceVariance), o.luminance);
  if (tests.size() > 1) {
    if (!o.testVariance.empty())
      throw wf::Error("--test-variance goes with one test image; several give their own variance");
    in->test = wf::EstimateFromRenders(tests, 1, o.luminance);
  } else if (!o.testVariance.empty()) {
    const wf::Image tv = wf::ReadImage(o.testVariance);
    CheckSameSize(tv, o.testVariance, tests[0], o.images[0]);
    in->test = wf::EstimateFromVariance(tests[0], tv, VarianceDof(o.testVariance), o.luminance);
  } else {
    in->test = wf::ExactEstimate(tests[0], 1, o.luminance);
  }
  in->what = fmt::format("{} test image{} against a mean and variance, per pixel, {}", tests.size(),
                         tests.size() > 1 ? "s" : "", o.luminance ? "luminance" : "r, g, b");
}

StatisticalInputs ReadStatisticalInputs(const Options& o) {
  StatisticalInputs in;
  const std::vector<wf::Image> tests = ReadAll(o.images, "", nullptr);
  in.width = tests[0].Width();
  in.height = tests[0].Height();
  if (!o.against.empty())
    ReadGroups(o, tests, &in);
  else
    ReadMeanAndVariance(o, tests, &in);
  return in;
}

// Refuses two images of one render (CheckIndependentRenders), and warns (stderr) when the
// renders' headers say that two of them share random numbers: within a group its variance
// shrinks, across the groups the difference does; either way the test means little.
void CheckRenderProvenance(const Options& o) {
  const auto read = [](const std::vector<std::string>& paths) {
    std::vector<wf::RenderProvenance> p;
    for (const std::string& path : paths) p.push_back(wf::ReadRenderProvenance(path));
    return p;
  };
  const auto tests = read(o.images), refs = read(o.against);
  std::vector<wf::RenderProvenance> all = tests;
  all.insert(all.end(), refs.begin(), refs.end());
  wf::CheckNoRenderTwice(all);
  std::vector<std::string> problems = wf::DependentWithinGroup(tests);
  for (std::string& s : wf::DependentWithinGroup(refs)) problems.push_back(std::move(s));
  for (std::string& s : wf::DependentAcrossGroups(tests, refs)) problems.push_back(std::move(s));
  constexpr size_t kShown = 4;
  for (size_t i = 0; i < std::min(kShown, problems.size()); ++i)
    std::fprintf(stderr, "imgdiff: warning: %s\n", problems[i].c_str());
  if (problems.size() > kShown)
    std::fprintf(stderr, "imgdiff: warning: and %zu more pairs like these\n", problems.size() - kShown);
  if (!problems.empty())
    std::fprintf(stderr, "imgdiff: warning: the statistical test assumes independent renders: give each render its "
                         "own --seed, or disjoint --pass ranges of one\n");
}

int RunStatistical(const Options& o) {
  if (!o.against.empty() && !o.referenceMean.empty())
    throw wf::Error("give either --against or --reference-mean, not both");
  if (o.referenceMean.empty() != o.referenceVariance.empty())
    throw wf::Error("--reference-mean and --reference-variance go together");
  if (o.referenceSpp > 0 && o.against.empty()) throw wf::Error("--reference-spp goes with --against");
  CheckRenderProvenance(o);
  const StatisticalInputs in = ReadStatisticalInputs(o);
  // The mean-and-variance form takes its variance images as given: no pooling.
  const int pool = o.against.empty() ? 0 : o.pool;
  const wf::ImageComparison c = wf::CompareEstimates(in.test, in.reference, {o.alpha, o.passFraction, pool, in.block});
  std::printf("statistical test: %s\n", in.what.c_str());
  const std::vector<std::string> lines = wf::DescribeComparison(c, in.block);
  for (size_t i = 0; i + 1 < lines.size(); ++i) std::printf("%s\n", lines[i].c_str());
  if (!o.heatmap.empty()) {
    wf::WritePng(o.heatmap, wf::ComparisonHeatmap(c, in.block, in.width, in.height));
    std::printf("heatmap: signed z per %s (blue: test darker, red: brighter), linear -%.3g .. +%.3g (the per-cell "
                "threshold at +-%.3g; grey: no z), -> %s\n",
                in.block > 1 ? "block" : "pixel", 2 * c.cells.criticalZ, 2 * c.cells.criticalZ, c.cells.criticalZ,
                o.heatmap.c_str());
  }
  std::printf("%s\n", lines.back().c_str());
  return c.pass ? 0 : 1;
}

int RunMoments(const Options& o) {
  const std::vector<wf::Image> renders = ReadAll(o.images, "", nullptr);
  if (renders.size() < 2) throw wf::Error("--write-mean/--write-variance need at least two independent renders");
  if (!o.writeVariance.empty()) CheckIndependentRenders(o.images);
  const std::string n = std::to_string(renders.size());
  if (!o.writeMean.empty()) {
    wf::WriteExr(o.writeMean, wf::EstimateFromRenders(renders).mean, {{"wf.meanRenders", n}});
    std::printf("mean of %s renders -> %s\n", n.c_str(), o.writeMean.c_str());
  }
  if (!o.writeVariance.empty()) {
    wf::WriteExr(o.writeVariance, wf::RenderVariance(renders), {{"wf.varianceRenders", n}});
    std::printf("per-pixel variance of one render (from %s) -> %s\n", n.c_str(), o.writeVariance.c_str());
  }
  return 0;
}

void AddOptions(CLI::App& app, Options& o) {
  app.add_option("images", o.images, "test image(s) (.exr or .png); in the metrics mode: TEST REFERENCE")->required();
  auto* m = app.add_option_group("metrics", "imgdiff TEST REFERENCE");
  m->add_option("--metric", o.metric, "metric compared with --threshold: mse rmse relmse mape max psnr")
      ->check(CLI::IsMember({"mse", "rmse", "relmse", "mape", "max", "psnr"}));
  m->add_option("--threshold", o.threshold, "exit 1 when the metric exceeds this (psnr: falls below it)")
      ->check(wf::cli::Finite());
  m->add_flag("--clamp", o.clamp, "clamp both images to [0, 1] first (for 8-bit references)");
  m->add_option("--side-by-side", o.sideBySide, "write a PNG: test | reference | 4x |difference|")
      ->check(wf::cli::OutputWithExtension(".png"));
  m->add_option("--shrink", o.shrink, "box-filter the side-by-side PNG down by this factor")
      ->check(wf::cli::IntegerIn<int>(1, 4096));
  m->add_option("--blur", o.blur, "also print the mean |difference| after KxK box filtering")
      ->check(wf::cli::IntegerIn<int>(1, 4096));
  m->add_option("--heatmap-error", o.heatmapError, "heatmap quantity: relative |t-r|/(|r|+0.01) or absolute |t-r|")
      ->check(CLI::IsMember({"relative", "absolute"}));
  m->add_option("--heatmap-max", o.heatmapMax, "top of the heatmap scale (default: the 99th percentile)")
      ->check(wf::cli::RealAbove(0));
  m->add_flag("--heatmap-log", o.heatmapLog, "log10 scale over three decades below the top");
  app.add_option("--heatmap", o.heatmap,
                 "write a false-colour PNG: per-pixel error, or per-cell signed z (statistical, diverging map)")
      ->check(wf::cli::OutputWithExtension(".png"));
  app.add_option("--colormap", o.colormap, "error heatmap colormap: viridis or inferno")
      ->check(CLI::IsMember({"viridis", "inferno"}));
  auto* s = app.add_option_group("statistical",
                                 "imgdiff T1 T2.. --against R1 [R2..] | T --reference-mean M --reference-variance V");
  s->add_option("--against", o.against,
                "reference renders (one: taken as exact); the positional images are the test renders")
      ->expected(1, -1);
  s->add_option("--reference-mean", o.referenceMean, "reference mean image");
  s->add_option("--reference-variance", o.referenceVariance,
                "per-pixel variance added to the test's: the noise of one render like the test (--write-variance)");
  s->add_option("--test-variance", o.testVariance, "per-pixel variance of the single test image (default 0)");
  s->add_option("--block", o.block, "test KxK block means (with --against; default 8)")
      ->check(wf::cli::IntegerIn<int>(1, 4096));
  s->add_option("--pool", o.pool, "pool each block's variance with its neighbours within R blocks (default 1; 0: off)")
      ->check(wf::cli::IntegerIn<int>(0, 64));
  s->add_flag("--luminance", o.luminance, "test Rec. 709 luminance instead of r, g and b");
  s->add_option("--reference-spp", o.referenceSpp,
                "the one --against image is a noisy render of this many spp (same integrator as the tests)")
      ->check(wf::cli::RealAbove(0));
  s->add_option("--alpha", o.alpha, "chance that a correct image fails, over all checks (default 0.01)")
      ->check(wf::cli::RealIn(1e-12, 0.5));
  s->add_option("--pass-fraction", o.passFraction, "fraction of cells that must pass (default 0.99)")
      ->check(wf::cli::RealIn(0, 1));
  auto* w = app.add_option_group("moments", "imgdiff R1 R2.. --write-mean M.exr --write-variance V.exr");
  w->add_option("--write-mean", o.writeMean, "write the per-pixel mean of the renders (EXR)")
      ->check(wf::cli::OutputWithExtension(".exr"));
  w->add_option("--write-variance", o.writeVariance, "write the per-pixel variance of one render (EXR)")
      ->check(wf::cli::OutputWithExtension(".exr"));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Compare images: error metrics and heatmaps, or a statistical test of noisy renders."};
  Options o;
  AddOptions(app, o);
  app.footer(
      "Examples:\n"
      "  imgdiff test.exr ref.exr --metric relmse --threshold 0.01 --heatmap err.png\n"
      "  imgdiff pass-*.exr --against ref.exr --block 8        (render --pass i/n gives the passes)\n"
      "  imgdiff seed1-*.exr --against seed2-*.exr\n"
      "  imgdiff pass-*.exr --against nori.exr --reference-spp 256   (a noisy reference)\n"
      "  imgdiff r-*.exr --write-mean m.exr --write-variance v.exr\n"
      "  imgdiff test.exr --reference-mean m.exr --reference-variance v.exr\n"
      "Exit status: 0 pass, 1 the check failed, 2 bad usage or input.");
  if (const std::optional<int> status = wf::cli::Parse(app, argc, argv, "imgdiff")) return *status;
  o.blockGiven = app.count("--block") > 0;
  o.thresholdGiven = app.count("--threshold") > 0;
  if (o.thresholdGiven && o.metric != "psnr" && o.threshold < 0) {
    std::fprintf(stderr, "imgdiff: --threshold: must be >= 0 for %s (only a psnr threshold may be negative), got %g\n",
                 o.metric.c_str(), o.threshold);
    return wf::cli::kExitUsage;
  }
  try {
    const bool moments = !o.writeMean.empty() || !o.writeVariance.empty();
    const bool statistical = !o.against.empty() || !o.referenceMean.empty() || !o.referenceVariance.empty();
    if (moments && statistical)
      throw wf::Error("--write-mean/--write-variance cannot be combined with a statistical test");
    if (moments) return RunMoments(o);
    if (statistical) return RunStatistical(o);
    return RunMetrics(o);
  } catch (const wf::Error& e) {
    std::fprintf(stderr, "imgdiff: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imgdiff: error: %s\n", e.what());
    return 2;
  }
}
