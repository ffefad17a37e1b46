#include "tools/batch_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace wf {
namespace {

bool Rendered(const BatchRow& r) {
  return r.status == BatchStatus::kOk || r.status == BatchStatus::kStoppedEarly ||
         r.status == BatchStatus::kInterrupted;
}

// Render times as a person reads them: milliseconds matter for tiny test renders only.
std::string FormatSeconds(double s) {
  if (s < 1) return fmt::format("{:.3f} s", s);
  if (s < 10) return fmt::format("{:.2f} s", s);
  if (s < 1000) return fmt::format("{:.1f} s", s);
  return fmt::format("{:.0f} s", s);
}

// Rates with an SI prefix and three significant digits ("1.23 M").
std::string FormatRate(double x) {
  const char* prefix = "";
  if (x >= 1e9) {
    x *= 1e-9;
    prefix = " G";
  } else if (x >= 1e6) {
    x *= 1e-6;
    prefix = " M";
  } else if (x >= 1e3) {
    x *= 1e-3;
    prefix = " k";
  }
  return fmt::format("{:.3g}{}", x, prefix);
}

// What the table says below the rows about one scene ("[status] scene: note"), or "" when
// there is nothing to say. Scenes stopped early always say how many samples their image holds.
std::string TableNote(const BatchRow& r) {
  std::string note = r.note;
  if (r.status == BatchStatus::kStoppedEarly || r.status == BatchStatus::kInterrupted) {
    const std::string done =
        fmt::format("{} of {} samples done ({}), the image holds those", r.samples, r.plannedSamples,
                    r.status == BatchStatus::kInterrupted ? "Ctrl-C" : "time limit");
    note = note.empty() ? done : done + "; " + note;
  }
  if (note.empty()) return "";
  // Scene errors already name the file ("file:line:col: problem").
  const bool named = note.find(r.scene) != std::string::npos;
  return fmt::format("[{}] {}", BatchStatusName(r.status), named ? note : r.scene + ": " + note);
}

// JSON string literal with the escapes RFC 8259 requires.
std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += fmt::format("\\u{:04x}", static_cast<unsigned char>(c));
        else
          out += c;
    }
  }
  return out + "\"";
}

// JSON has no NaN or infinity: those become null (no row should ever hold one).
std::string JsonNumber(double x) { return std::isfinite(x) ? fmt::format("{}", x) : "null"; }

// A CSV field, quoted when it holds a separator, a quote or a line break (RFC 4180).
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

const char* BatchStatusName(BatchStatus s) {
  switch (s) {
    case BatchStatus::kOk: return "ok";
    case BatchStatus::kStoppedEarly: return "stopped-early";
    case BatchStatus::kInterrupted: return "interrupted";
    case BatchStatus::kFailed: return "failed";
    case BatchStatus::kSkipped: return "skipped";
    case BatchStatus::kNotRun: return "not-run";
  }
  return "?";
}

BatchTotals CountBatch(const std::vector<BatchRow>& rows, double wallSeconds) {
  BatchTotals t;
  t.wallSeconds = wallSeconds;
  for (const BatchRow& r : rows) {
    ++t.scenes;
    t.samples += r.samples;
    switch (r.status) {
      case BatchStatus::kOk: ++t.ok; break;
      case BatchStatus::kStoppedEarly: ++t.stoppedEarly; break;
      case BatchStatus::kInterrupted: ++t.interrupted; break;
      case BatchStatus::kFailed: ++t.failed; break;
      case BatchStatus::kSkipped: ++t.skipped; break;
      case BatchStatus::kNotRun: ++t.notRun; break;
    }
  }
  return t;
}

std::string FormatBatchTable(const std::vector<BatchRow>& rows, double wallSeconds) {
  const BatchTotals t = CountBatch(rows, wallSeconds);
  // Totals line: only the categories that occur.
  std::string out = fmt::format("batch: {} scene{} in {}", t.scenes, t.scenes == 1 ? "" : "s", FormatSeconds(wallSeconds));
  const std::pair<int, const char*> counts[] = {{t.ok, "ok"},           {t.stoppedEarly, "stopped early"},
                                                {t.interrupted, "interrupted"}, {t.failed, "failed"},
                                                {t.skipped, "skipped"}, {t.notRun, "not run"}};
  const char* sep = ": ";
  for (const auto& [n, what] : counts) {
    if (n == 0) continue;
    out += fmt::format("{}{} {}", sep, n, what);
    sep = ", ";
  }
  out += "\n";

  // The cells, then each column padded to its widest cell (numbers right-aligned).
  std::vector<std::vector<std::string>> cells = {
      {"scene", "integrator", "spp", "resolution", "time", "samples/s", "rays/s", "status", "output"}};
  for (const BatchRow& r : rows) {
    const bool rendered = Rendered(r);
    cells.push_back({r.scene, r.integrator.empty() ? "-" : r.integrator, r.spp > 0 ? std::to_string(r.spp) : "-",
                     r.width > 0 ? fmt::format("{}x{}", r.width, r.height) : "-",
                     rendered ? FormatSeconds(r.renderSeconds) : "-", rendered ? FormatRate(r.SamplesPerSecond()) : "-",
                     rendered ? FormatRate(r.RaysPerSecond()) : "-", BatchStatusName(r.status),
                     r.output.empty() ? "-" : r.output});
  }
  const size_t columns = cells[0].size();
  std::vector<size_t> width(columns, 0);
  for (const auto& row : cells)
    for (size_t c = 0; c < columns; ++c) width[c] = std::max(width[c], row[c].size());
  const auto rightAligned = [](size_t c) { return c >= 2 && c <= 6; };
  for (const auto& row : cells) {
    std::string line;
    for (size_t c = 0; c < columns; ++c) {
      const size_t pad = width[c] - row[c].size();
      if (c > 0) line += "  ";
      line += rightAligned(c) ? std::string(pad, ' ') + row[c] : row[c] + (c + 1 < columns ? std::string(pad, ' ') : "");
    }
    out += line + "\n";
  }
  for (const BatchRow& r : rows) {
    const std::string note = TableNote(r);
    if (!note.empty()) out += "  " + note + "\n";
  }
  return out;
}

std::string BatchReportCsv(const std::vector<BatchRow>& rows) {
  std::string out =
      "scene,integrator,dialect,spp,width,height,render_seconds,build_seconds,samples,planned_samples,samples_per_second,"
      "rays_per_second,rays,rejected_samples,status,output,note,sampler\n";
  for (const BatchRow& r : rows)
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", CsvField(r.scene),
                       CsvField(r.integrator), CsvField(r.dialect), r.spp, r.width, r.height, r.renderSeconds,
                       r.buildSeconds, r.samples, r.plannedSamples, r.SamplesPerSecond(), r.RaysPerSecond(), r.rays,
                       r.rejectedSamples,
                       BatchStatusName(r.status), CsvField(r.output), CsvField(r.note), CsvField(r.sampler));
  return out;
}

std::string BatchReportJson(const std::vector<BatchRow>& rows, double wallSeconds) {
  std::string out = "{\n  \"scenes\": [";
  for (size_t i = 0; i < rows.size(); ++i) {
    const BatchRow& r = rows[i];
    out += fmt::format(
        "{}\n    {{\"scene\": {}, \"integrator\": {}, \"dialect\": {}, \"spp\": {}, \"width\": {}, \"height\": {}, "
        "\"renderSeconds\": {}, \"buildSeconds\": {}, \"samples\": {}, \"plannedSamples\": {}, "
        "\"samplesPerSecond\": {}, \"raysPerSecond\": {}, \"rays\": {}, \"rejectedSamples\": {}, "
        "\"status\": {}, \"output\": {}, \"note\": {}, \"sampler\": {}}}",
        i ? "," : "", JsonString(r.scene), JsonString(r.integrator), JsonString(r.dialect), r.spp, r.width, r.height,
        JsonNumber(r.renderSeconds), JsonNumber(r.buildSeconds), r.samples, r.plannedSamples,
        JsonNumber(r.SamplesPerSecond()), JsonNumber(r.RaysPerSecond()), r.rays, r.rejectedSamples,
        JsonString(BatchStatusName(r.status)), JsonString(r.output), JsonString(r.note), JsonString(r.sampler));
  }
  const BatchTotals t = CountBatch(rows, wallSeconds);
  out += fmt::format(
      "\n  ],\n  \"totals\": {{\"scenes\": {}, \"ok\": {}, \"stoppedEarly\": {}, \"interrupted\": {}, "
      "\"failed\": {}, \"skipped\": {}, \"notRun\": {}, \"samples\": {}, \"wallSeconds\": {}}}\n}}\n",
      t.scenes, t.ok, t.stoppedEarly, t.interrupted, t.failed, t.skipped, t.notRun, t.samples,
      JsonNumber(t.wallSeconds));
  return out;
}

ReportFormat ReportFormatFor(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  const auto endsWith = [&](const std::string& ext) {
    return lower.size() > ext.size() && lower.compare(lower.size() - ext.size(), ext.size(), ext) == 0;
  };
  if (endsWith(".csv")) return ReportFormat::kCsv;
  if (endsWith(".json")) return ReportFormat::kJson;
  throw Error(fmt::format("--report '{}': the file name must end in .csv or .json (that picks the format)", path));
}

void WriteBatchReport(const std::string& path, const std::vector<BatchRow>& rows, double wallSeconds) {
  const std::string text =
      ReportFormatFor(path) == ReportFormat::kCsv ? BatchReportCsv(rows) : BatchReportJson(rows, wallSeconds);
  WriteFileAtomically(path, [&](const std::string& temp) {
    std::ofstream f(temp, std::ios::binary);
    f << text;
    f.close();
    if (!f) throw Error(fmt::format("cannot write report '{}'", path));
  });
}

}  // namespace wf
