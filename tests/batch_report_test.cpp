// render's batches: the summary table, the CSV / JSON reports, the expansion of directories
// and scene lists into scenes, and the batch progress estimates.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "tools/batch_inputs.h"
#include "tools/batch_report.h"
#include "tools/progress.h"

namespace wf {
namespace {

namespace fs = std::filesystem;

// Three rows: a full render, one stopped by the time limit, one that failed to load.
std::vector<BatchRow> SampleRows() {
  BatchRow ok;
  ok.scene = "scenes/cbox.xml";
  ok.integrator = "path_mis";
  ok.spp = 2;
  ok.width = 32;
  ok.height = 24;
  ok.renderSeconds = 0.5;
  ok.buildSeconds = 0.1;
  ok.samples = ok.plannedSamples = 1536;
  ok.rays = 6144;
  ok.output = "out/cbox.exr";
  BatchRow early = ok;
  early.scene = "scenes/veach.xml";
  early.spp = 64;
  early.samples = 20000;
  early.plannedSamples = 49152;
  early.status = BatchStatus::kStoppedEarly;
  early.output = "out/veach.exr";
  BatchRow bad;
  bad.scene = "scenes/bad.xml";
  bad.status = BatchStatus::kFailed;
  bad.note = "scenes/bad.xml:7:3: unknown tag <bdsf>, with \"quotes\", a comma\nand a line break";
  return {ok, early, bad};
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// RFC 4180 records: fields split on commas outside quotes, "" inside quotes is one quote.
std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> records(1, std::vector<std::string>(1));
  bool quoted = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') records.back().back() += text[++i];
      else if (c == '"') quoted = false;
      else records.back().back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      records.back().emplace_back();
    } else if (c == '\n') {
      records.emplace_back(1);
    } else {
      records.back().back() += c;
    }
  }
  if (records.back().size() == 1 && records.back()[0].empty()) records.pop_back();
  return records;
}

TEST(BatchReport, CountsByStatus) {
  const BatchTotals t = CountBatch(SampleRows(), 2.5);
  EXPECT_EQ(t.scenes, 3);
  EXPECT_EQ(t.ok, 1);
  EXPECT_EQ(t.stoppedEarly, 1);
  EXPECT_EQ(t.failed, 1);
  EXPECT_EQ(t.skipped + t.interrupted + t.notRun, 0);
  EXPECT_EQ(t.samples, 1536u + 20000u);
  EXPECT_DOUBLE_EQ(t.wallSeconds, 2.5);
}

TEST(BatchReport, TableHasOneAlignedRowPerSceneAndNotes) {
  const std::vector<BatchRow> rows = SampleRows();
  const std::vector<std::string> lines = Lines(FormatBatchTable(rows, 2.5));
  ASSERT_GE(lines.size(), 6u);
  EXPECT_EQ(lines[0], "batch: 3 scenes in 2.50 s: 1 ok, 1 stopped early, 1 failed");
  // Header and rows: the status column starts at the same place in each.
  const size_t status = lines[1].find("status");
  ASSERT_NE(status, std::string::npos);
  EXPECT_EQ(lines[2].find("ok", status), status);
  EXPECT_EQ(lines[3].find("stopped-early", status), status);
  EXPECT_EQ(lines[4].find("failed", status), status);
  EXPECT_NE(lines[2].find("32x24"), std::string::npos);
  EXPECT_NE(lines[2].find("3.07 k"), std::string::npos);  // 1536 samples in 0.5 s
  EXPECT_NE(lines[2].find("12.3 k"), std::string::npos);  // 6144 rays in 0.5 s
  EXPECT_NE(lines[2].find("out/cbox.exr"), std::string::npos);
  // The stopped scene says how many samples its image holds; the error keeps its file:line:col.
  const std::string table = FormatBatchTable(rows, 2.5);
  EXPECT_NE(table.find("[stopped-early] scenes/veach.xml: 20000 of 49152 samples done (time limit)"), std::string::npos);
  EXPECT_NE(table.find("[failed] scenes/bad.xml:7:3: unknown tag"), std::string::npos);
  EXPECT_EQ(table.find("scenes/bad.xml: scenes/bad.xml"), std::string::npos);  // not named twice
}

TEST(BatchReport, CsvHasAHeaderAndQuotesAwkwardFields) {
  const std::vector<BatchRow> rows = SampleRows();
  const auto records = ParseCsv(BatchReportCsv(rows));
  ASSERT_EQ(records.size(), 4u);
  const std::vector<std::string>& header = records[0];
  for (const auto& r : records) EXPECT_EQ(r.size(), header.size());
  const auto column = [&](const std::string& name) {
    return size_t(std::find(header.begin(), header.end(), name) - header.begin());
  };
  ASSERT_LT(column("note"), header.size());
  EXPECT_EQ(records[1][column("scene")], "scenes/cbox.xml");
  EXPECT_EQ(records[1][column("samples_per_second")], "3072");
  EXPECT_EQ(records[2][column("status")], "stopped-early");
  EXPECT_EQ(records[2][column("samples")], "20000");
  EXPECT_EQ(records[2][column("planned_samples")], "49152");
  EXPECT_EQ(records[3][column("note")], rows[2].note);  // comma, quotes, line break survive
}

TEST(BatchReport, JsonEscapesStringsAndCarriesTotals) {
  std::vector<BatchRow> rows = SampleRows();
  rows[0].scene = "a\\b\x01.xml";
  const std::string json = BatchReportJson(rows, 2.5);
  EXPECT_NE(json.find("\"scene\": \"a\\\\b\\u0001.xml\""), std::string::npos) << json;
  EXPECT_NE(json.find("with \\\"quotes\\\", a comma\\nand"), std::string::npos) << json;
  EXPECT_NE(json.find("\"status\": \"stopped-early\""), std::string::npos);
  EXPECT_NE(json.find("\"samples\": 20000, \"plannedSamples\": 49152"), std::string::npos);
  EXPECT_NE(json.find("\"totals\": {\"scenes\": 3, \"ok\": 1, \"stoppedEarly\": 1"), std::string::npos) << json;
  // No raw control characters inside the document (they would make it invalid JSON).
  for (const char c : json) EXPECT_TRUE(c == '\n' || static_cast<unsigned char>(c) >= 0x20);
}

TEST(BatchReport, FormatComesFromTheExtension) {
  EXPECT_EQ(ReportFormatFor("out/report.csv"), ReportFormat::kCsv);
  EXPECT_EQ(ReportFormatFor("REPORT.JSON"), ReportFormat::kJson);
  EXPECT_THROW(ReportFormatFor("report.txt"), Error);
  EXPECT_THROW(ReportFormatFor("csv"), Error);
  try {
    ReportFormatFor("summary.xml");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("summary.xml"), std::string::npos);
  }
}

// A fresh directory under the temporary directory, removed at the end of the test.
struct TempDir {
  fs::path path = fs::temp_directory_path() / ("wf_batch_test_" + std::to_string(getpid()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  void Write(const std::string& name, const std::string& text) const {
    fs::create_directories((path / name).parent_path());
    std::ofstream(path / name) << text;
  }
};

std::string ReadText(const fs::path& p) {
  std::ifstream f(p);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(BatchReport, WritesAtomicallyOrFailsNamingThePath) {
  TempDir dir;
  const std::vector<BatchRow> rows = SampleRows();
  const fs::path csv = dir.path / "r.csv", json = dir.path / "r.json";
  WriteBatchReport(csv.string(), rows, 1);
  WriteBatchReport(json.string(), rows, 1);
  EXPECT_EQ(ReadText(csv), BatchReportCsv(rows));
  EXPECT_EQ(ReadText(json), BatchReportJson(rows, 1));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 2);  // no temporaries left
  const std::string missing = (dir.path / "no/such/dir/r.csv").string();
  try {
    WriteBatchReport(missing, rows, 1);
    FAIL() << "wrote into a missing directory";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
}

TEST(BatchInputs, ListFileSkipsCommentsAndResolvesAgainstItsDirectory) {
  TempDir dir;
  dir.Write("scenes/a.xml", "<scene/>");
  dir.Write("scenes/b.xml", "<scene/>");
  const std::string list = (dir.path / "lists/batch.txt").string();
  const std::string text = "# a comment\n\n  ../scenes/b.xml  \r\n../scenes/missing.xml\n" +
                           (dir.path / "scenes/a.xml").string() + "\n";
  const std::vector<BatchEntry> e = ParseSceneList(text, list);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].scene, (dir.path / "scenes/b.xml").string());
  EXPECT_EQ(e[0].origin, list + ":3");
  EXPECT_EQ(e[0].outputName, "b");
  EXPECT_TRUE(e[0].error.empty());
  EXPECT_FALSE(e[0].fromDirectory);
  // A missing scene is an entry that fails (the batch goes on), named by list file and line.
  EXPECT_EQ(e[1].error.find(list + ":4: scene"), 0u) << e[1].error;
  EXPECT_EQ(e[2].scene, (dir.path / "scenes/a.xml").string());  // absolute paths stay
  // A list may not name another list: an error at its line.
  try {
    ParseSceneList("a.xml\nmore.txt\n", list);
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(std::string(err.what()).find(list + ":2:"), 0u) << err.what();
  }
}

TEST(BatchInputs, DirectoryGivesItsXmlFilesRecursivelyInSortedOrder) {
  TempDir dir;
  for (const char* name : {"z.xml", "b/c.xml", "a.xml", "b/a.xml", "notes.txt", "mesh.obj"}) dir.Write(name, "<scene/>");
  const std::vector<BatchEntry> e = ScanSceneDirectory(dir.path.string());
  ASSERT_EQ(e.size(), 4u);
  const char* expected[] = {"a", "b/a", "b/c", "z"};
  for (size_t i = 0; i < e.size(); ++i) {
    EXPECT_EQ(e[i].outputName, expected[i]);
    EXPECT_EQ(e[i].scene, (dir.path / (std::string(expected[i]) + ".xml")).string());
    EXPECT_TRUE(e[i].fromDirectory);
  }
}

TEST(BatchInputs, ExpandsFilesDirectoriesAndListsInOrder) {
  TempDir dir;
  dir.Write("one.xml", "<scene/>");
  dir.Write("d/two.xml", "<scene/>");
  dir.Write("d/three.xml", "<scene/>");
  dir.Write("list.txt", "one.xml\nd\n");
  fs::create_directories(dir.path / "empty");
  const std::string p = dir.path.string();
  const std::vector<BatchEntry> e = ExpandSceneInputs({p + "/one.xml", p + "/d", "@" + p + "/list.txt"});
  ASSERT_EQ(e.size(), 6u);
  EXPECT_EQ(fs::path(e[1].scene).filename(), "three.xml");
  EXPECT_EQ(fs::path(e[2].scene).filename(), "two.xml");
  EXPECT_EQ(e[3].origin, p + "/list.txt:1");
  EXPECT_EQ(e[5].origin, p + "/list.txt:2");  // a directory named by a list
  EXPECT_TRUE(IsSceneList("@scenes"));
  EXPECT_TRUE(IsSceneList("batch.txt"));
  EXPECT_FALSE(IsSceneList("cbox.xml"));
  // Inputs that name nothing are usage errors, before anything renders.
  EXPECT_THROW(ExpandSceneInputs({p + "/nothing.xml"}), Error);
  EXPECT_THROW(ExpandSceneInputs({p + "/empty"}), Error);
  EXPECT_THROW(ExpandSceneInputs({"@" + p + "/nolist"}), Error);
}

TEST(BatchInputs, IntegratorOverrideTakesDefaultsAndNamesTheKnownOnes) {
  const IntegratorDesc path = MakeIntegratorOverride("path_ems");
  EXPECT_EQ(path.type, "path_ems");
  EXPECT_EQ(path.maxDepth, -1);  // the default, whatever the scene said
  EXPECT_EQ(path.where.file, "--integrator");
  EXPECT_EQ(MakeIntegratorOverride("normals").type, "normals");
  try {
    MakeIntegratorOverride("path_tracer");
    FAIL();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'path_tracer'"), std::string::npos) << m;
    for (const char* name : {"normals", "ao", "whitted", "direct_mis", "path_mats", "path_mis"})
      EXPECT_NE(m.find(name), std::string::npos) << name << " missing from: " << m;
  }
  // `simple` has no default light position: refused with the reason.
  try {
    MakeIntegratorOverride("simple");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("position"), std::string::npos) << e.what();
  }
}

TEST(BatchProgress, DurationsAndBatchEstimates) {
  EXPECT_EQ(FormatDuration(0.44), "0.4 s");
  EXPECT_EQ(FormatDuration(12.4), "12 s");
  EXPECT_EQ(FormatDuration(185), "3 min 05 s");
  EXPECT_EQ(FormatDuration(3900), "1 h 05 min");
  EXPECT_EQ(FormatDuration(-1), "?");
  // 10 s left in this scene, then 1000 and 3000 samples at 100 samples/s.
  EXPECT_DOUBLE_EQ(BatchSecondsLeft(10, {1000, 3000}, 100, 0), 50);
  // A 20 s time limit caps the second later scene.
  EXPECT_DOUBLE_EQ(BatchSecondsLeft(10, {1000, 3000}, 100, 20), 40);
  EXPECT_LT(BatchSecondsLeft(10, {1000}, 0, 0), 0);  // no rate yet: unknown
}

}  // namespace
}  // namespace wf
