#include "tools/batch_inputs.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "core/bounded_file.h"
#include "core/error.h"
#include "scene/plugin_registry.h"

namespace fs = std::filesystem;

namespace wf {
namespace {

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::string ReadList(const std::string& path) {
  try {
    return ReadBoundedFile(path, uint64_t(64) << 20);  // a regular file: @/dev/zero is refused, not read forever
  } catch (const Error& e) {
    throw Error(fmt::format("cannot read scene list '{}': {}", path, e.what()));
  }
}

// A directory's entries, or an error naming who pointed at it when there are none: an empty
// directory is almost always a wrong path, not an intentionally empty batch.
std::vector<BatchEntry> ScanNonEmpty(const std::string& dir, const std::string& origin) {
  std::vector<BatchEntry> found = ScanSceneDirectory(dir);
  if (found.empty())
    throw Error(fmt::format("{}directory '{}' holds no *.xml files", origin.empty() ? "" : origin + ": ", dir));
  if (!origin.empty())
    for (BatchEntry& e : found) e.origin = origin;
  return found;
}

BatchEntry FileEntry(const std::string& path, const std::string& origin) {
  BatchEntry e;
  e.scene = path;
  e.origin = origin;
  e.outputName = fs::path(path).stem().string();
  return e;
}

}  // namespace

bool IsSceneList(const std::string& input) { return (!input.empty() && input[0] == '@') || EndsWith(input, ".txt"); }

std::vector<BatchEntry> ScanSceneDirectory(const std::string& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  fs::recursive_directory_iterator it(dir, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".xml" && it->is_regular_file(ec)) files.push_back(it->path());
  }
  if (ec) throw Error(fmt::format("cannot read directory '{}': {}", dir, ec.message()));
  // Sorted by path, so a batch renders in the same order on every file system.
  std::sort(files.begin(), files.end());
  std::vector<BatchEntry> entries;
  for (const fs::path& p : files) {
    BatchEntry e = FileEntry(p.lexically_normal().string(), dir + (EndsWith(dir, "/") ? "" : "/"));
    e.outputName = p.lexically_relative(dir).replace_extension().generic_string();
    e.fromDirectory = true;
    entries.push_back(std::move(e));
  }
  return entries;
}

std::vector<BatchEntry> ParseSceneList(const std::string& text, const std::string& listPath) {
  const fs::path base = fs::path(listPath).parent_path();
  std::vector<BatchEntry> entries;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    line = Trim(line);
    if (line.empty() || line[0] == '#') continue;
    const std::string where = fmt::format("{}:{}", listPath, number);
    // Lists naming lists would invite cycles and buy nothing: a list may hold directories.
    if (IsSceneList(line)) throw Error(fmt::format("{}: a scene list cannot name another list ('{}')", where, line));
    const fs::path p = fs::path(line).is_absolute() ? fs::path(line) : (base / line);
    const std::string path = p.lexically_normal().string();
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      for (BatchEntry& e : ScanNonEmpty(path, where)) entries.push_back(std::move(e));
      continue;
    }
    BatchEntry e = FileEntry(path, where);
    if (!fs::exists(path, ec)) e.error = fmt::format("{}: scene '{}' does not exist", where, path);
    entries.push_back(std::move(e));
  }
  return entries;
}

std::vector<BatchEntry> ExpandSceneInputs(const std::vector<std::string>& inputs) {
  std::vector<BatchEntry> entries;
  for (const std::string& input : inputs) {
    std::vector<BatchEntry> more;
    std::error_code ec;
    if (IsSceneList(input)) {
      const std::string list = input[0] == '@' ? input.substr(1) : input;
      more = ParseSceneList(ReadList(list), list);
    } else if (fs::is_directory(input, ec)) {
      more = ScanNonEmpty(input, "");
    } else if (fs::exists(input, ec)) {
      more.push_back(FileEntry(input, ""));
    } else {
      throw Error(fmt::format("'{}' does not exist", input));
    }
    for (BatchEntry& e : more) entries.push_back(std::move(e));
  }
  return entries;
}

IntegratorDesc MakeIntegratorOverride(const std::string& name) {
  const std::vector<std::string> known = PluginNames(ObjectTag::kIntegrator);
  if (std::find(known.begin(), known.end(), name) == known.end())
    throw Error(fmt::format("--integrator: unknown integrator '{}' (known: {})", name, fmt::join(known, ", ")));
  XmlObject obj;
  obj.tag = ObjectTag::kIntegrator;
  obj.type = name;
  obj.where = SourceLocation{"--integrator", 0, 0};
  obj.props.SetOwner("integrator '" + name + "'", obj.where);
  try {
    return MakeIntegrator(obj);
  } catch (const Error& e) {
    // Only `simple` (its light) and `av` (its length) need properties; a scene file has to give them.
    std::string why = e.what();
    const std::string where = obj.where.ToString() + ": ";
    if (why.compare(0, where.size(), where) == 0) why.erase(0, where.size());
    throw Error(fmt::format("--integrator {}: cannot be chosen on the command line: {} (only a scene file "
                            "can give it)", name, why));
  }
}

}  // namespace wf
