#pragma once
// What a batch of renders did, one row per scene: the summary table `render` prints after a
// batch, and the same rows as a CSV or JSON report file (`render --report`).

#include <cstdint>
#include <string>
#include <vector>

namespace wf {

/// How a scene of the batch ended.
enum class BatchStatus : uint8_t {
  kOk,            ///< rendered all its samples
  kStoppedEarly,  ///< --time-limit reached: the image holds the samples done (a correct, noisier image)
  kInterrupted,   ///< Ctrl-C during its render: the image holds the samples done
  kFailed,        ///< did not load, render or write; `note` says why (file:line:col for scene errors)
  kSkipped,       ///< not a scene (a <test> file found in a directory)
  kNotRun,        ///< the batch was interrupted before it
};
/// The status as written in tables and reports: "ok", "stopped-early", "interrupted", "failed",
/// "skipped", "not-run".
const char* BatchStatusName(BatchStatus s);

/// One scene of a batch. Counts are zero for scenes that did not render.
struct BatchRow {
  std::string scene;       ///< the scene file as found (relative to the working directory or absolute)
  std::string integrator;  ///< the integrator that ran (after --integrator)
  std::string dialect = "nori";  ///< the edition of Nori the scene was read as (render --dialect)
  std::string sampler;     ///< the path sampler that ran ("independent", "sobol"; "" if none)
  int spp = 0;             ///< samples per pixel asked for
  int width = 0, height = 0;
  double renderSeconds = 0;  ///< wall time of the render, wavefronts only
  double buildSeconds = 0;   ///< BVH, tables and plan
  uint64_t samples = 0;         ///< samples rendered
  uint64_t plannedSamples = 0;  ///< samples asked for (more than `samples` when stopped early)
  uint64_t rays = 0;            ///< closest-hit plus shadow rays
  uint64_t rejectedSamples = 0; ///< non-finite or negative samples the film dropped
  std::string output;           ///< EXR written ("" if none)
  BatchStatus status = BatchStatus::kOk;
  std::string note;  ///< the error of a failed scene, the reason of a skipped one
  /// Samples per second of render time (0 when nothing rendered).
  double SamplesPerSecond() const { return renderSeconds > 0 ? double(samples) / renderSeconds : 0; }
  /// Rays per second of render time (0 when nothing rendered).
  double RaysPerSecond() const { return renderSeconds > 0 ? double(rays) / renderSeconds : 0; }
};

/// Counts of a batch by status, plus its wall time.
struct BatchTotals {
  int scenes = 0, ok = 0, stoppedEarly = 0, interrupted = 0, failed = 0, skipped = 0, notRun = 0;
  double wallSeconds = 0;  ///< the whole batch, loading included
  uint64_t samples = 0;    ///< over all scenes
};
/// Counts `rows` by status; `wallSeconds` is passed through.
BatchTotals CountBatch(const std::vector<BatchRow>& rows, double wallSeconds);

/// The summary table for a terminal: a totals line, then one aligned row per scene (scene,
/// integrator, spp, resolution, time, samples/s, rays/s, status, output), then the notes of
/// scenes that failed, were skipped or stopped early. Ends with a newline.
std::string FormatBatchTable(const std::vector<BatchRow>& rows, double wallSeconds);

/// The rows as CSV (RFC 4180: a header line, fields quoted when they hold a comma, quote or
/// line break), one line per scene.
std::string BatchReportCsv(const std::vector<BatchRow>& rows);

/// The rows as a JSON object {"scenes": [...], "totals": {...}}.
std::string BatchReportJson(const std::vector<BatchRow>& rows, double wallSeconds);

/// Report formats, chosen by the file extension.
enum class ReportFormat : uint8_t { kCsv, kJson };
/// The format of `path` by its extension (.csv or .json, any case); throws wf::Error naming
/// the path for any other.
ReportFormat ReportFormatFor(const std::string& path);

/// Writes the report to `path` in the format its extension names, atomically (a temporary
/// file renamed over `path`). Throws wf::Error naming `path` on failure.
void WriteBatchReport(const std::string& path, const std::vector<BatchRow>& rows, double wallSeconds);

}  // namespace wf
