// The runner behind `stattest`: chi2test and ttest files, case by case (see stat_runner.h).

#include "tools/stat_runner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/bsdf.h"
#include "tools/analysis/chi2_test.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/sampler.h"
#include "scene/dialect.h"
#include "scene/scene_loader.h"
#include "tools/stat_quadrature.h"

namespace wf {

namespace {

// ---- Reporting: one line per case, counted by verdict.

const char* StatusWord(CaseStatus s) {
  return s == CaseStatus::kPass ? "PASS" : s == CaseStatus::kFail ? "FAIL" : "SKIP";
}

// Appends a case to the file's result and prints it at once (long files show progress).
void Record(StatFileResult& r, CaseStatus status, const std::string& what,
            const std::string& detail, const StatRunOptions& o) {
  StatCaseResult c;
  c.status = status;
  c.line = fmt::format("{} {}: {}", StatusWord(status), what, detail);
  if (o.log) *o.log << c.line << std::endl;
  (status == CaseStatus::kPass ? r.passed : status == CaseStatus::kFail ? r.failed : r.skipped)++;
  r.cases.push_back(std::move(c));
}

std::string Format(Vec3 v) { return fmt::format("({:.4f}, {:.4f}, {:.4f})", v.x, v.y, v.z); }

// Nori's random incident direction: cos(theta) uniform on (0, 1), or on (-1, 1) for BSDFs
// that transmit, so that both sides of the surface are tested.
Vec3 RandomIncident(SequenceRng& rng, bool bothSides) {
  const float u = rng.Next();
  const float cosTheta = bothSides ? 2 * u - 1 : u;
  const float sinTheta = std::sqrt(std::max(0.0f, 1 - cosTheta * cosTheta));
  const float phi = 2 * kPi * rng.Next();
  return {std::cos(phi) * sinTheta, std::sin(phi) * sinTheta, cosTheta};
}

// The (u1, u2) points of one case: Philox's sequence (SequenceRng, two values a point), or
// the scrambled Sobol pair of key `id` (the points of one pixel of a render).
class CasePoints {
 public:
  CasePoints(SamplerType type, uint64_t seed, uint32_t id) : philox_(seed, id), seed_(seed), id_(id), type_(type) {}
  Vec2 Next() {
    if (type_ == SamplerType::kIndependent) {
      const float u1 = philox_.Next();
      return {u1, philox_.Next()};
    }
    const auto u = Sobol4(seed_, PairLayout::k01_23, id_, i_++, 0);
    return {u[0], u[1]};
  }

 private:
  SequenceRng philox_;
  uint64_t seed_;
  uint32_t id_, i_ = 0;
  SamplerType type_;
};

// ---- chi2test: testCount random incident directions per BSDF, each one chi-square test.

void RunChi2Test(const TestDesc& t, const StatRunOptions& o, StatFileResult& r) {
  // Nori's parameters; sampleCount -1 means 5000 samples per cell on average, as Nori.
  Chi2Options opt;
  opt.cosThetaResolution = t.cosThetaResolution;
  opt.phiResolution = t.phiResolution;
  opt.minExpFrequency = t.minExpFrequency;
  opt.significanceLevel = t.significanceLevel;
  opt.sampleCount = t.sampleCount > 0 ? uint64_t(t.sampleCount)
                                      : uint64_t(t.cosThetaResolution) * t.phiResolution * 5000;
  opt.testCount = t.testCount * int(t.bsdfs.size());  // Nori: Sidak over every (BSDF, wi)
  // One stream draws the incident directions (in file order, as Nori's single generator), and
  // each test seeds its own sample stream.
  SequenceRng directions(o.seed, 0x5eed);
  for (size_t k = 0; k < t.bsdfs.size(); ++k) {
    const BsdfDesc& b = t.bsdfs[k];
    const std::string what =
        fmt::format("chi2test bsdf {} (line {}: {})", k + 1, b.where.line, DescribeBsdf(b));
    // Dirac types, and instances that degenerate to one (an index-matched roughdielectric).
    if (IsDeltaBsdf(b.type) || SampleBsdf(b, Vec3(0, 0, 1), {0.5f, 0.5f}).isDelta) {
      Record(r, CaseStatus::kSkip, what, "Dirac BSDF: no density to test", o);
      continue;
    }
    for (int l = 0; l < t.testCount; ++l) {
      const Vec3 wi = RandomIncident(directions, IsTransmissiveBsdf(b.type));
      opt.seed = o.seed * 1000003u + k * 101 + uint64_t(l);
      const Chi2Result c = Chi2TestBsdf(b, wi, opt, o.sampler);
      // The summary starts with its own verdict word; drop it, Record writes one.
      const std::string detail = c.summary.substr(c.summary.find(' ') + 1);
      Record(r, c.pass ? CaseStatus::kPass : CaseStatus::kFail, what + " wi=" + Format(wi), detail,
             o);
    }
  }
}

// ---- ttest: BSDF cases (each angle of each BSDF), then scene cases, one reference each in that
// order, one Sidak-corrected level for all of them.

void RunTTest(const TestDesc& t, const StatRunOptions& o, StatFileResult& r) {
  const size_t bsdfCases = t.bsdfs.size() * t.angles.size();
  const int total = int(bsdfCases + t.scenes.size());
  const double alpha = SidakSignificance(t.significanceLevel, total);
  const uint64_t n = t.sampleCount > 0 ? uint64_t(t.sampleCount) : 100000;
  size_t ref = 0;
  for (size_t k = 0; k < t.bsdfs.size(); ++k)
    for (float angle : t.angles) {
      const BsdfDesc& b = t.bsdfs[k];
      const double theta = double(angle) * M_PI / 180.0;
      const Vec3 wi(float(std::sin(theta)), 0.0f, float(std::cos(theta)));
      // Nori's estimator: the mean luminance of N sampled weights, zero weights included;
      // under sobol, the means of independently scrambled replicates.
      RunningStats stats;
      if (o.sampler == SamplerType::kIndependent) {
        CasePoints points(o.sampler, o.seed, uint32_t(ref));
        for (uint64_t i = 0; i < n; ++i) stats.Add(double(Luminance(SampleBsdf(b, wi, points.Next()).weight)));
      } else {
        for (uint32_t r = 0; r < kSobolReplicates; ++r) {
          CasePoints points(o.sampler, o.seed, uint32_t(ref) * kSobolReplicates + r);
          RunningStats replicate;
          for (uint64_t i = 0; i < (n + kSobolReplicates - 1) / kSobolReplicates; ++i)
            replicate.Add(double(Luminance(SampleBsdf(b, wi, points.Next()).weight)));
          stats.Add(replicate.Mean());
        }
      }
      const TTestResult tt = StudentTTest(stats, t.references[ref++], alpha);
      const std::string what = fmt::format("ttest bsdf {} (line {}: {}) angle={:g}", k + 1,
                                           b.where.line, DescribeBsdf(b), angle);
      Record(r, tt.pass ? CaseStatus::kPass : CaseStatus::kFail, what,
             tt.summary.substr(tt.summary.find(' ') + 1), o);
    }
  // Scene cases through the hook; without an integrator they are reported, not failed.
  for (size_t s = 0; s < t.scenes.size(); ++s) {
    const SceneDesc& scene = t.scenes[s];
    const std::string what = fmt::format("ttest scene {} (line {}: integrator {})", s + 1,
                                         scene.integrator.where.line, scene.integrator.type);
    const std::optional<RunningStats> stats =
        o.estimateSceneCase ? o.estimateSceneCase(scene, n) : std::nullopt;
    if (!stats) {
      Record(r, CaseStatus::kSkip, what, "needs integrator " + scene.integrator.type, o);
      ++ref;
      continue;
    }
    const TTestResult tt = StudentTTest(*stats, t.references[ref++], alpha);
    Record(r, tt.pass ? CaseStatus::kPass : CaseStatus::kFail, what,
           tt.summary.substr(tt.summary.find(' ') + 1), o);
  }
}

}  // namespace

Chi2Result Chi2TestBsdf(const BsdfDesc& b, Vec3 wi, const Chi2Options& o, SamplerType sampler) {
  const int rows = std::max(1, o.cosThetaResolution);
  const int cols = o.phiResolution > 0 ? o.phiResolution : 2 * rows;
  std::vector<double> observed(size_t(rows) * cols, 0.0), expected(observed.size(), 0.0);

  // Histogram over (cos theta, phi), cells as Nori's chi2test.
  CasePoints points(sampler, o.seed, 0);
  uint64_t rejected = 0, invalid = 0;
  for (uint64_t i = 0; i < o.sampleCount; ++i) {
    const BsdfSample s = SampleBsdf(b, wi, points.Next());
    if (IsBlack(s.weight)) {  // Nori drops zero-weight samples
      ++rejected;
      continue;
    }
    if (!IsFinite(s.wo) || std::fabs(Length(s.wo) - 1) > 1e-3f) {
      ++invalid;
      continue;
    }
    const double u = std::clamp(double(s.wo.z), -1.0, 1.0);
    double phi = std::atan2(double(s.wo.y), double(s.wo.x));
    if (phi < 0) phi += 2 * M_PI;
    const int row = std::min(int((u + 1) / 2 * rows), rows - 1);
    const int col = std::min(int(phi / (2 * M_PI) * cols), cols - 1);
    observed[size_t(row) * cols + col] += 1;
  }

  // Expected counts: the pdf integrated over each cell.
  const BsdfFeatures features = FindBsdfFeatures(b, wi);
  const DirectionBatch pdf = PdfOf(b, wi);
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < cols; ++col)
      expected[size_t(row) * cols + col] =
          double(o.sampleCount) *
          IntegrateDirections(pdf, wi, features, -1 + 2.0 * row / rows, -1 + 2.0 * (row + 1) / rows,
                              2 * M_PI * col / cols, 2 * M_PI * (col + 1) / cols);

  // Pooling, statistic and verdict by the shared machinery; the summary adds the sample counts.
  Chi2Result r =
      Chi2Evaluate(std::move(observed), std::move(expected), rows, cols, o.sampleCount, o);
  r.rejected = rejected;
  r.invalid = invalid;
  if (invalid > 0) {
    r.pass = false;
    r.reason += fmt::format("{}{} samples were NaN/Inf or not unit vectors",
                            r.reason.empty() ? "" : "; ", invalid);
  }
  r.summary = fmt::format(
      "{} chi2={:.2f} dof={} p={:.4g} threshold={:.2f} (alpha={:.3g}) samples={} "
      "rejected={}",
      r.pass ? "PASS" : "FAIL", r.statistic, r.dof, r.pValue, r.threshold, r.significance,
      r.sampleCount, r.rejected);
  if (!r.reason.empty()) r.summary += " [" + r.reason + "]";
  return r;
}

std::string StatFileResult::Summary() const {
  return fmt::format("{}: {} passed, {} failed, {} skipped", file, passed, failed, skipped);
}

std::string DescribeBsdf(const BsdfDesc& b) {
  std::string s = BsdfTypeName(b.type);
  for (const BsdfParam& param : BsdfParamsOf(b.type)) {
    switch (param.slot) {
      case BsdfSlot::kColour:
        s += fmt::format(" {}=({:g}, {:g}, {:g})", param.name, b.colour.r, b.colour.g, b.colour.b);
        break;
      case BsdfSlot::kAlpha: s += fmt::format(" {}={:g}", param.name, b.alpha); break;
      case BsdfSlot::kIor: s += fmt::format(" intIOR={:g} extIOR={:g}", b.intIOR, b.extIOR); break;
    }
  }
  return s;
}

StatFileResult RunStatTest(const TestDesc& test, const StatRunOptions& options) {
  StatFileResult r;
  r.file = test.file;
  r.type = test.type;
  if (test.type == "chi2test")
    RunChi2Test(test, options, r);
  else
    RunTTest(test, options, r);
  return r;
}

StatFileResult RunStatTestFile(const std::string& path, const StatRunOptions& options) {
  SceneFile file = LoadSceneFile(path);
  if (!file.test)
    throw Error(path +
                ": not a statistical test file (the root element is <scene>, expected <test>)");
  ApplyDialect(*file.test, options.dialect);
  return RunStatTest(*file.test, options);
}

}  // namespace wf
