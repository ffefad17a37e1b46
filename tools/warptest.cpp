// warptest: chi-square test of one sample warp against its pdf, with a PNG of the histograms.
//
//   warptest beckmann --param 0.1 --png beckmann.png
//
// Prints the verdict line; exit status 0 on PASS, 1 on FAIL, 2 on bad arguments. New warps
// are one row of kWarps below; every BSDF of the registry with a density has a row of its own.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tools/analysis/chi2_test.h"
#include "core/discrete_pdf.h"
#include "core/error.h"
#include "core/image.h"
#include "core/bsdf.h"
#include "core/warp.h"
#include "tools/cli_checks.h"
#include "tools/stat_runner.h"
#include "tools/warptest_plot.h"

namespace wf {
namespace {

enum class Domain { kPlane, kSphere };

/// One testable warp. Planar warps write z = 0. `param` is the entry's parameter (or unused).
struct WarpEntry {
  const char* name;
  Domain domain;
  PlaneBounds bounds;  // plane: the rectangle that holds the support
  bool hasParam;
  float defaultParam;
  const char* paramName;      // shown in the title, e.g. "ALPHA"
  double defaultCosThetaMin;  // sphere: histogram zoom (-1: Nori's full grid)
  bool (*sample)(SequenceRng& rng, float param, Vec3& out);  // false rejects the sample
  float (*pdf)(const Vec3& v, float param);
  int bsdfType = -1;  // a BSDF row: its BsdfType; -1 for a plain warp
};

// The roughness range --param accepts: below 1e-4 the lobe is far narrower than any histogram
// cell (the hard-case tests reach 1e-4), and alpha squared underflows long before 0.
constexpr double kMinAlpha = 1e-4, kMaxAlpha = 10;

Vec2 Next2(SequenceRng& rng) {
  const float a = rng.Next();
  return {a, rng.Next()};
}
Vec3 Lift(Vec2 p) { return {p.x, p.y, 0}; }
// The fixed strip weights of the "discrete" entry: one zero weight, so that its strip must
// stay empty.
const DiscretePdf& TestStrips() {
  static const DiscretePdf strips = [] {
    DiscretePdf d;
    for (float w : {1.0f, 3.0f, 0.0f, 2.0f, 4.0f}) d.Append(w);
    d.Normalize();
    return d;
  }();
  return strips;
}

// Adapters from the warp API to the table's signatures.
template <Vec2 (*Warp)(Vec2)>
bool PlaneSample(SequenceRng& g, float, Vec3& v) {
  v = Lift(Warp(Next2(g)));
  return true;
}
template <float (*Pdf)(Vec2)>
float PlanePdf(const Vec3& v, float) {
  return Pdf({v.x, v.y});
}
template <Vec3 (*Warp)(Vec2)>
bool SphereSample(SequenceRng& g, float, Vec3& v) {
  v = Warp(Next2(g));
  return true;
}
template <float (*Pdf)(Vec3)>
float SpherePdf(const Vec3& v, float) {
  return Pdf(v);
}
bool DiscreteSample(SequenceRng& g, float, Vec3& v) {
  v = Lift(SquareToDiscreteStrips(TestStrips(), Next2(g)));
  return true;
}
float DiscretePdfAt(const Vec3& v, float) {
  return SquareToDiscreteStripsPdf(TestStrips(), {v.x, v.y});
}
bool BeckmannSample(SequenceRng& g, float alpha, Vec3& v) {
  v = SquareToBeckmann(Next2(g), alpha);
  return true;
}
float BeckmannPdf(const Vec3& v, float alpha) { return SquareToBeckmannPdf(v, alpha); }

// BSDF rows sample wo for a fixed wi; the material comes from the --kd, --int-ior, --ext-ior and
// --theta-i options (set in Run before the test), --param is the roughness alpha.
struct BsdfSetup {
  BsdfDesc desc;
  Vec3 wi{0, 0, 1};
};
BsdfSetup& Bsdf() {
  static BsdfSetup setup;
  return setup;
}
// The BSDF rows read the type and material from Bsdf(), set in Run before the test.
bool BsdfSampleRow(SequenceRng& g, float alpha, Vec3& v) {
  BsdfDesc d = Bsdf().desc;
  d.alpha = alpha;
  const BsdfSample s = SampleBsdf(d, Bsdf().wi, Next2(g));
  v = s.wo;
  return !IsBlack(s.weight);  // Nori rejects zero-weight samples
}
float BsdfPdfRow(const Vec3& v, float alpha) {
  BsdfDesc d = Bsdf().desc;
  d.alpha = alpha;
  return PdfBsdf(d, Bsdf().wi, v);
}

constexpr PlaneBounds kUnit{0, 0, 1, 1}, kSigned{-1, -1, 1, 1};

// clang-format off
const WarpEntry kWarps[] = {
  // name                domain          bounds   param  default name     cosMin  sample / pdf
  {"square",            Domain::kPlane,  kUnit,   false, 0,      "",      -1,
   PlaneSample<SquareToUniformSquare>, PlanePdf<SquareToUniformSquarePdf>},
  {"tent",              Domain::kPlane,  kSigned, false, 0,      "",      -1,
   PlaneSample<SquareToTent>, PlanePdf<SquareToTentPdf>},
  {"disk",              Domain::kPlane,  kSigned, false, 0,      "",      -1,
   PlaneSample<SquareToUniformDisk>, PlanePdf<SquareToUniformDiskPdf>},
  {"triangle",          Domain::kPlane,  kUnit,   false, 0,      "",      -1,
   PlaneSample<SquareToUniformTriangle>, PlanePdf<SquareToUniformTrianglePdf>},
  {"discrete",          Domain::kPlane,  kUnit,   false, 0,      "",      -1,
   DiscreteSample, DiscretePdfAt},
  {"sphere",            Domain::kSphere, {},      false, 0,      "",      -1,
   SphereSample<SquareToUniformSphere>, SpherePdf<SquareToUniformSpherePdf>},
  {"hemisphere",        Domain::kSphere, {},      false, 0,      "",      -1,
   SphereSample<SquareToUniformHemisphere>, SpherePdf<SquareToUniformHemispherePdf>},
  {"cosine_hemisphere", Domain::kSphere, {},      false, 0,      "",      -1,
   SphereSample<SquareToCosineHemisphere>, SpherePdf<SquareToCosineHemispherePdf>},
  {"beckmann",          Domain::kSphere, {},      true,  0.1f,   "ALPHA", -1,
   BeckmannSample, BeckmannPdf},
};
// clang-format on

// The warps above, then one row per BSDF type of the registry that has a density (the delta
// types have none to test); --param is the roughness where the type reads one.
const std::vector<WarpEntry>& Warps() {
  static const std::vector<WarpEntry> warps = [] {
    std::vector<WarpEntry> all(std::begin(kWarps), std::end(kWarps));
    for (int t = 0; t < kBsdfTypeCount; ++t) {
      if (IsDeltaBsdf(BsdfType(t))) continue;
      const bool rough = BsdfReads(BsdfType(t), BsdfSlot::kAlpha);
      all.push_back({BsdfTypeName(BsdfType(t)), Domain::kSphere, {}, rough, rough ? 0.1f : 0.0f,
                     rough ? "ALPHA" : "", -1, BsdfSampleRow, BsdfPdfRow, t});
    }
    return all;
  }();
  return warps;
}
const WarpEntry* FindWarp(const std::string& name) {
  for (const WarpEntry& w : Warps())
    if (name == w.name) return &w;
  return nullptr;
}
std::string WarpNames() {
  std::string s;
  for (const WarpEntry& w : Warps()) s += (s.empty() ? "" : ", ") + std::string(w.name);
  return s;
}

// --cos-min auto: the cos(theta) below which a pilot run puts 0.1% of its samples, minus a
// margin, so that the grid covers the lobe (-1 when the lobe is not narrow).
double AutoCosThetaMin(const WarpEntry& w, float param, uint64_t seed) {
  SequenceRng rng(seed ^ 0x5bd1e995u);
  std::vector<float> z;
  for (int i = 0; i < 20000; ++i) {
    Vec3 v;
    if (w.sample(rng, param, v) && std::isfinite(v.z)) z.push_back(v.z);
  }
  if (z.empty()) return -1;
  std::nth_element(z.begin(), z.begin() + z.size() / 1000, z.end());
  const double q = z[z.size() / 1000];
  const double lo = q - 0.1 * (1 - q);
  return lo < -0.8 ? -1.0 : std::min(lo, 0.999999);
}

// A note for the reader when Nori's grid puts almost everything into one row of cells.
std::string ZoomHint(const Chi2Result& r) {
  std::vector<double> rowSum(size_t(r.rows), 0.0);
  double total = 0;
  for (int row = 0; row < r.rows; ++row)
    for (int col = 0; col < r.cols; ++col)
      rowSum[size_t(row)] += r.observed[size_t(row) * r.cols + col];
  for (double v : rowSum) total += v;
  const double top = rowSum.empty() ? 0 : *std::max_element(rowSum.begin(), rowSum.end());
  if (r.rows < 2 || !(total > 0) || top < 0.9 * total) return "";
  return fmt::format(
      "hint: {:.1f}% of the samples fall into one cos(theta) row; --cos-min auto zooms in",
      100 * top / total);
}

std::string Upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

int Run(int argc, char** argv) {
  CLI::App app{"Chi-square test of a sample warp against its pdf; optional PNG of the histograms"};
  std::string warpName, pngPath, scaleName = "linear";
  float param = 0;
  uint64_t samples = 1'000'000, seed = 1;
  int resolution = 0, pointCount = 4000;
  std::string cosMinText;
  app.add_option("warp", warpName, "one of: " + WarpNames())->required();
  using wf::cli::IntegerIn;
  app.add_option("--param", param,
                 fmt::format("the roughness alpha of beckmann, microfacet and roughdielectric, {} to {} "
                             "(default 0.1)", kMinAlpha, kMaxAlpha))
      ->check(wf::cli::RealIn(kMinAlpha, kMaxAlpha));
  app.add_option("--samples", samples, "number of samples (default 1000000)")
      ->check(IntegerIn<uint64_t>(1, 10'000'000'000));
  app.add_option("--seed", seed, "rng seed (default 1)")
      ->check(IntegerIn<uint64_t>(0, std::numeric_limits<uint64_t>::max()));
  app.add_option("--res", resolution,
                 "bins of cos(theta) (phi gets twice as many) or per axis of the plane; default 10")
      ->check(IntegerIn<int>(1, 1000));
  app.add_option("--cos-min", cosMinText,
                 "sphere: histogram only cos(theta) in [X, 1], the rest in one cell; X in "
                 "[-1, 0.999999] or 'auto' (zoom on a narrow lobe)");
  float kd = 0.5f, intIOR = 1.5046f, extIOR = 1.000277f, thetaI = 30.0f;
  app.add_option("--kd", kd, "BSDF rows: diffuse albedo / microfacet kd (grey, default 0.5)")
      ->check(wf::cli::RealIn(0, 1));
  app.add_option("--int-ior", intIOR, "BSDF rows: interior IOR (default 1.5046)")->check(wf::cli::RealIn(0.01, 100));
  app.add_option("--ext-ior", extIOR, "BSDF rows: exterior IOR (default 1.000277)")->check(wf::cli::RealIn(0.01, 100));
  app.add_option("--theta-i", thetaI, "BSDF rows: incident angle in degrees, > 90 from inside (default 30)")
      ->check(wf::cli::RealIn(0, 180));
  app.add_option("--png", pngPath, "write observed / expected / residual histograms here")
      ->check(wf::cli::OutputWithExtension(".png"));
  app.add_option("--scale", scaleName, "PNG colour scale of the counts: linear, sqrt or log")
      ->check(CLI::IsMember({"linear", "sqrt", "log"}));
  app.add_option("--points", pointCount, "points drawn in the PNG (default 4000)")
      ->check(IntegerIn<int>(0, 1000000));
  if (const std::optional<int> status = cli::Parse(app, argc, argv, "warptest")) return *status;
  const bool paramGiven = app.count("--param") > 0;
  const WarpEntry* warp = FindWarp(warpName);
  if (!warp) {
    std::fprintf(stderr, "warptest: unknown warp '%s' (known: %s)\n", warpName.c_str(),
                 WarpNames().c_str());
    return 2;
  }
  if (!warp->hasParam && paramGiven) {
    std::fprintf(stderr, "warptest: warp '%s' takes no --param\n", warp->name);
    return 2;
  }
  if (warp->domain == Domain::kPlane && !cosMinText.empty()) {
    std::fprintf(stderr, "warptest: --cos-min applies to directional warps only\n");
    return 2;
  }
  if (!paramGiven) param = warp->defaultParam;
  // The BSDF rows' type, material and incident direction (the --cos-min pilot samples them too).
  if (warp->bsdfType >= 0) Bsdf().desc.type = BsdfType(warp->bsdfType);
  Bsdf().desc.colour = Color3(kd);
  Bsdf().desc.intIOR = intIOR;
  Bsdf().desc.extIOR = extIOR;
  const float t = thetaI * kPi / 180.0f;
  Bsdf().wi = {std::sin(t), 0.0f, std::cos(t)};
  double cosThetaMin = warp->defaultCosThetaMin;
  if (cosMinText == "auto") {
    cosThetaMin = AutoCosThetaMin(*warp, param, seed);
  } else if (!cosMinText.empty()) {
    char* end = nullptr;
    cosThetaMin = std::strtod(cosMinText.c_str(), &end);
    if (end == cosMinText.c_str() || *end != '\0' ||
        !(cosThetaMin >= -1 && cosThetaMin <= 0.999999)) {
      std::fprintf(stderr,
                   "warptest: --cos-min must be 'auto' or a number in [-1, 0.999999], not '%s'\n",
                   cosMinText.c_str());
      return 2;
    }
  }

  // The test itself.
  Chi2Options o;
  o.sampleCount = samples;
  o.seed = seed;
  if (resolution > 0) o.cosThetaResolution = o.planeResolution = resolution;
  o.cosThetaMin = cosThetaMin;
  const auto sample = [&](SequenceRng& g, Vec3& v) { return warp->sample(g, param, v); };
  const auto pdf = [&](const Vec3& v) { return warp->pdf(v, param); };
  Chi2Result r;
  if (warp->domain == Domain::kPlane) {
    r = Chi2TestPlane(
        [&](SequenceRng& g, Vec2& p) {
          Vec3 v;
          const bool ok = sample(g, v);
          p = {v.x, v.y};
          return ok;
        },
        [&](const Vec2& p) { return pdf(Vec3(p.x, p.y, 0)); }, warp->bounds, o);
  } else if (warp->bsdfType >= 0 && cosThetaMin == -1) {
    // BSDF rows on Nori's grid: stattest's own binning and graded quadrature, which also gets
    // narrow lobes at cell borders right (nested adaptive Simpson can miss them).
    BsdfDesc d = Bsdf().desc;
    d.alpha = param;
    r = Chi2TestBsdf(d, Bsdf().wi, o);
  } else {
    r = Chi2TestSphere(sample, pdf, o);
  }
  const std::string title =
      warp->hasParam ? fmt::format("{} {}={:g}", warp->name, warp->paramName, param) : warp->name;
  std::printf("%s: %s\n", title.c_str(), r.summary.c_str());
  const std::string hint =
      warp->domain == Domain::kSphere && r.cosThetaMin == -1 ? ZoomHint(r) : "";
  if (!hint.empty()) std::printf("%s\n", hint.c_str());

  if (!pngPath.empty()) {
    // Points in the tables' coordinates, from the same rng sequence as the test.
    WarpPlot plot;
    plot.result = &r;
    plot.scale = scaleName == "sqrt"  ? PlotScale::kSqrt
                 : scaleName == "log" ? PlotScale::kLog
                                      : PlotScale::kLinear;
    plot.title = Upper(fmt::format("{}  SAMPLES={}  SEED={}", title, samples, seed));
    plot.note = Upper(hint);
    SequenceRng rng(seed);
    const PlaneBounds& b = warp->bounds;
    for (int i = 0; i < pointCount; ++i) {
      Vec3 v;
      if (!sample(rng, v)) continue;
      if (warp->domain == Domain::kPlane) {
        plot.points.push_back(
            {float((v.x - b.x0) / (b.x1 - b.x0)), float((v.y - b.y0) / (b.y1 - b.y0))});
      } else if (v.z >= r.cosThetaMin) {
        const float phi = std::atan2(v.y, v.x);
        plot.points.push_back({float((phi < 0 ? phi + 2 * kPi : phi) / (2 * kPi)),
                               float((v.z - r.cosThetaMin) / (1 - r.cosThetaMin))});
      }
    }
    if (warp->domain == Domain::kPlane) {
      plot.xAxis = fmt::format("X: {:g} TO {:g} (LEFT TO RIGHT)", b.x0, b.x1);
      plot.yAxis = fmt::format("Y: {:g} TO {:g} (BOTTOM TO TOP)", b.y0, b.y1);
    } else {
      plot.xAxis = "X: PHI 0 TO 2PI (LEFT TO RIGHT)";
      const bool zoomed = r.observed.size() > size_t(r.rows) * r.cols;
      plot.yAxis = fmt::format("Y: COS THETA {:.6g} TO 1 (BOTTOM TO TOP)", r.cosThetaMin);
      if (zoomed)  // the cell below the grid is not drawn: give its counts
        plot.yAxis +=
            fmt::format(", BELOW: O={:.0f} E={:.1f}", r.observed.back(), r.expected.back());
    }
    WritePng(pngPath, RenderWarpPlot(plot));
    std::printf("wrote %s\n", pngPath.c_str());
  }
  return r.pass ? 0 : 1;
}

}  // namespace
}  // namespace wf

int main(int argc, char** argv) {
  try {
    return wf::Run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warptest: %s\n", e.what());
    return 2;
  }
}
