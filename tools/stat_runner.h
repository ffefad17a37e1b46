#pragma once
// Runs Nori's statistical test files: <test type="chi2test"> (BSDF sampling against its pdf) and
// <test type="ttest"> (mean sampled weight of a BSDF at given incident angles, or the mean
// radiance a camera sees in a scene, against references). The `stattest` tool and the ctest
// cases call these functions, so a file passes or fails the same way in both.
//
// Procedures as Nori's (see ../shared/nori/README.md), with these choices stated:
// - chi2test: incident directions cos(theta) uniform on (0, 1) (Nori) and on (-1, 1) for the
//   transmissive BSDFs (dielectric, roughdielectric), phi uniform; zero-weight samples dropped;
//   Sidak correction over testCount x the number of BSDFs (Nori's chi2test.cpp). Dirac BSDFs have
//   no density to test: their cases are SKIP (the discrete tests of bsdf_chi2_test cover them).
//   Expected counts come from a graded quadrature instead of Chi2TestSphere's adaptive Simpson,
//   which misses lobes that are narrow at a cell border (see tools/stat_quadrature.h).
// - ttest, BSDF mode: wi = (sin theta, 0, cos theta) for each angle (degrees; cos < 0 past 90,
//   i.e. from inside a dielectric), the mean of N = sampleCount luminance weights (a zero-weight
//   sample counts as 0), two-sided Student t-test, Sidak over all cases of the file.
// - ttest, scene mode: runs through StatRunOptions::estimateSceneCase (the integrators); without
//   one, or when it declines a scene, the case is SKIP ("needs integrator X") and does not fail.
// - sampler sobol: the chi2test histograms the first sampleCount points of one scrambled Sobol
//   pair per case (their counts deviate from the expected ones less than multinomial counts,
//   so a correct BSDF passes more surely and a wrong density shows more clearly); BSDF-mode
//   ttests average kSobolReplicates independently scrambled replicates of sampleCount /
//   replicates points each and test the replicates' means (points of one sequence are not
//   independent, so their spread is not their mean's error); scene cases likewise through
//   the hook (SceneLuminanceEstimates).
// Seeds are fixed: a file gives the same statistics on every run.

#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "tools/analysis/chi2_test.h"
#include "tools/analysis/t_test.h"
#include "core/vec.h"
#include "scene/scene_desc.h"

namespace wf {

/// Estimates a scene-mode ttest case: the statistics of `samples` luminance values of
/// camera weight x Li, film positions uniform over the image (Nori's ttest). Returns nullopt
/// when the scene's integrator is not available; the case is then reported as SKIP.
using SceneCaseEstimator =
    std::function<std::optional<RunningStats>(const SceneDesc& scene, uint64_t samples)>;

struct StatRunOptions {
  /// The hook for scene-mode cases. Empty: they are SKIP. The stattest tool plugs in the
  /// wavefront renderer (tools/analysis/sample_statistics.h); this library does not depend on it.
  SceneCaseEstimator estimateSceneCase;
  std::ostream* log = nullptr;  ///< one line per case as it finishes (nullptr: quiet)
  uint64_t seed = 1;            ///< base seed; every case derives its own from it
  Dialect dialect = Dialect::kNori;  ///< the conventions the files' scenes are read with
  SamplerType sampler = SamplerType::kIndependent;  ///< the BSDF cases' sample points
};

enum class CaseStatus { kPass, kFail, kSkip };

/// One case of a test file: a (BSDF, incident direction) pair or a scene.
struct StatCaseResult {
  CaseStatus status = CaseStatus::kFail;
  std::string line;  ///< "PASS chi2test bsdf 1 (microfacet ...) wi=(...): chi2=... p=..."
};

/// All cases of one file.
struct StatFileResult {
  std::string file, type;
  std::vector<StatCaseResult> cases;
  int passed = 0, failed = 0, skipped = 0;
  bool Pass() const { return failed == 0; }
  /// "file: 14 passed, 0 failed, 1 skipped".
  std::string Summary() const;
};

/// Runs a parsed test description.
StatFileResult RunStatTest(const TestDesc& test, const StatRunOptions& options = {});
/// Loads and runs a test file. Throws wf::Error ("file:line:col: problem") for a malformed file
/// or one whose root is not <test>.
StatFileResult RunStatTestFile(const std::string& path, const StatRunOptions& options = {});

/// Nori's chi-square test of one BSDF at the unit vector wi: options.sampleCount samples of
/// SampleBsdf (points from Philox, or one Sobol pair keyed by options.seed; zero-weight samples
/// dropped) binned on the cosThetaResolution x phiResolution grid over the whole sphere,
/// expected counts from PdfBsdf integrated over every cell by graded Gauss-Legendre (tools/stat_quadrature.h), then Chi2Evaluate of tools/analysis/chi2_test.h (pooling,
/// statistic, Sidak-corrected verdict over options.testCount).
Chi2Result Chi2TestBsdf(const BsdfDesc& bsdf, Vec3 wi, const Chi2Options& options,
                        SamplerType sampler = SamplerType::kIndependent);

/// Short description of a BSDF's parameters, e.g. "microfacet alpha=0.1 intIOR=1.5 ...".
std::string DescribeBsdf(const BsdfDesc& bsdf);

/// The exact expected luminance weight of SampleBsdf at wi: the integral of
/// Luminance(Eval(wi, wo)) |cos theta_o| over the sphere by adaptive quadrature (deterministic,
/// independent of Sample), plus the Dirac lobes in closed form (mirror: 1; dielectric:
/// F + (1 - F) (eta_i / eta_t)^2 with the exact Fresnel term; index-matched roughdielectric: 1).
double ExpectedLuminanceWeight(const BsdfDesc& bsdf, Vec3 wi);

/// The references of a BSDF-mode ttest by ExpectedLuminanceWeight, one per (bsdf, angle) in
/// file order. Throws wf::Error if the test has scene cases (they have no quadrature).
std::vector<double> ComputeTTestReferences(const TestDesc& test);

}  // namespace wf
