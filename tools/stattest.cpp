// stattest: runs Nori's statistical test files and prints every case with its verdict.
//
//   stattest ../shared/nori/scenes/pa5/tests/chi2test-microfacet.xml data/tests/*.xml
//   stattest --compute-references data/tests/ttest-microfacet.xml
//
// Exit status: 0 when every case passed (SKIP does not fail), 1 when any case failed, 2 for a
// malformed file or bad arguments (one line "file:line:col: problem" on stderr). Scene-mode
// ttest cases run on the wavefront renderer (tools/analysis/sample_statistics.h).
// --compute-references prints the exact references of a BSDF-mode ttest by quadrature, in the
// form of the file's references property, so that new cases need no guessed values.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "tools/analysis/sample_statistics.h"
#include "scene/scene_loader.h"
#include "tools/cli_checks.h"
#include "tools/dialect_option.h"
#include "tools/stat_runner.h"

namespace {

// Prints the references of one BSDF-mode ttest file (throws wf::Error for other files).
void PrintReferences(const std::string& path) {
  const wf::SceneFile file = wf::LoadSceneFile(path);
  if (!file.test) throw wf::Error(path + ": not a statistical test file (root is <scene>)");
  const std::vector<double> refs = wf::ComputeTTestReferences(*file.test);
  std::string list;
  size_t k = 0;
  for (const wf::BsdfDesc& b : file.test->bsdfs)
    for (float angle : file.test->angles) {
      fmt::print("{} angle={:g}: {:.9g}\n", wf::DescribeBsdf(b), angle, refs[k]);
      list += fmt::format("{}{:.9g}", k ? ", " : "", refs[k]);
      ++k;
    }
  fmt::print("<string name=\"references\" value=\"{}\"/>\n", list);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run Nori statistical test files (chi2test, ttest) against the renderer's BSDFs.\n"
               "Exit status: 0 every case passed, 1 a case failed, 2 a malformed file or bad usage."};
  std::vector<std::string> files;
  bool computeReferences = false;
  uint64_t seed = 1;
  wf::Dialect dialect = wf::Dialect::kNori;
  app.add_option("files", files, "test files (Nori XML, root <test>)")
      ->required()
      ->check(wf::cli::ExistingFile());
  app.add_flag("--compute-references", computeReferences,
               "print the exact references of BSDF-mode ttests by quadrature instead of testing");
  app.add_option("--seed", seed, "base seed of the random numbers (fixed by default)")
      ->check(wf::cli::IntegerIn<uint64_t>(0, std::numeric_limits<uint64_t>::max()));
  wf::AddDialectOption(app, &dialect);
  std::string sampler = "independent";
  app.add_option("--sampler", sampler, "sample points: independent (Philox) or sobol (scrambled replicates)")
      ->check(CLI::IsMember({"independent", "sobol"}))
      ->capture_default_str();
  if (const std::optional<int> status = wf::cli::Parse(app, argc, argv, "stattest")) return *status;

  try {
    if (computeReferences) {
      for (const std::string& f : files) PrintReferences(f);
      return 0;
    }
    wf::StatRunOptions options;
    options.log = &std::cout;
    options.seed = seed;
    options.dialect = dialect;
    wf::ParseSamplerName(sampler, &options.sampler);
    // Scene-mode cases: the wavefront renderer's raw per-sample radiance, as Nori's ttest.
    options.estimateSceneCase = [seed, &options](const wf::SceneDesc& scene, uint64_t samples) {
      return std::optional<wf::RunningStats>(wf::SceneLuminanceEstimates(scene, samples, seed, options.sampler));
    };
    int failedFiles = 0;
    for (const std::string& f : files) {
      fmt::print("== {}\n", f);
      std::fflush(stdout);
      const wf::StatFileResult r = wf::RunStatTestFile(f, options);
      fmt::print("{}\n", r.Summary());
      failedFiles += r.Pass() ? 0 : 1;
    }
    if (files.size() > 1)
      fmt::print("{} of {} files passed\n", files.size() - failedFiles, files.size());
    return failedFiles ? 1 : 0;
  } catch (const wf::Error& e) {
    std::fflush(stdout);
    fmt::print(stderr, "stattest: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fflush(stdout);
    fmt::print(stderr, "stattest: unexpected error: {}\n", e.what());
    return 2;
  }
}
