#include "core/render_provenance.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "core/image.h"

namespace wf {
namespace {

bool IsExr(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".exr";
}

std::string SamplesText(const RenderProvenance& p) {
  return p.samples ? fmt::format("samples [{}, {})", p.samples->first, p.samples->second)
                   : std::string("samples not recorded");
}

}  // namespace

RenderProvenance ReadRenderProvenance(const std::string& path) {
  RenderProvenance p;
  p.path = path;
  if (!IsExr(path)) return p;
  for (const auto& [name, value] : ReadExrAttributes(path))
    if (name.rfind("wf.", 0) == 0) p.attributes[name] = value;
  const auto get = [&](const char* name) -> const std::string* {
    const auto it = p.attributes.find(name);
    return it == p.attributes.end() ? nullptr : &it->second;
  };
  if (const std::string* s = get("wf.seed")) {
    char* end = nullptr;
    const bool digits = !s->empty() && std::all_of(s->begin(), s->end(), [](unsigned char c) { return std::isdigit(c); });
    errno = 0;
    const unsigned long long v = std::strtoull(s->c_str(), &end, 10);
    if (!digits || *end != '\0' || errno == ERANGE) throw Error(fmt::format("{}: unreadable wf.seed '{}'", path, *s));
    p.seed = uint64_t(v);
  }
  if (const std::string* s = get("wf.samples")) {
    unsigned begin = 0, end = 0;
    char tail = 0;
    if (std::sscanf(s->c_str(), "%u %u%c", &begin, &end, &tail) != 2 || end < begin)
      throw Error(fmt::format("{}: unreadable wf.samples '{}' (expected 'begin end')", path, *s));
    p.samples = std::make_pair(uint32_t(begin), uint32_t(end));
  }
  if (const std::string* s = get("wf.integrator")) p.integrator = *s;
  if (const std::string* s = get("wf.scene")) p.scene = *s;
  if (const std::string* s = get("wf.sampler")) p.sampler = *s;
  return p;
}

bool SamplerGivesIndependentPasses(const std::string& sampler) { return sampler.empty() || sampler == "independent"; }

std::string SharedRandomNumbers(const RenderProvenance& a, const RenderProvenance& b) {
  if (!a.seed || !b.seed || *a.seed != *b.seed) return "";
  if (a.samples && b.samples) {
    const bool overlap = a.samples->first < b.samples->second && b.samples->first < a.samples->second;
    if (!overlap) return "";
  }
  const std::string integrators =
      a.integrator.empty() || b.integrator.empty() ? ""
      : a.integrator == b.integrator              ? fmt::format(", both {}", a.integrator)
                                                  : fmt::format(", {} and {}", a.integrator, b.integrator);
  return fmt::format("{} and {} share seed {} ({}, {}{}): their random numbers are the same, not independent",
                     a.path, b.path, *a.seed, SamplesText(a), SamplesText(b), integrators);
}

std::vector<std::string> DependentWithinGroup(const std::vector<RenderProvenance>& group) {
  std::vector<std::string> problems;
  for (size_t i = 0; i < group.size(); ++i) {
    if (group.size() > 1 && !SamplerGivesIndependentPasses(group[i].sampler))
      problems.push_back(fmt::format("{}: sampler '{}' does not give independent passes", group[i].path,
                                     group[i].sampler));
    for (size_t j = i + 1; j < group.size(); ++j) {
      std::string s = SharedRandomNumbers(group[i], group[j]);
      if (!s.empty()) problems.push_back(std::move(s));
    }
  }
  return problems;
}

std::vector<std::string> DependentAcrossGroups(const std::vector<RenderProvenance>& tests,
                                               const std::vector<RenderProvenance>& references) {
  std::vector<std::string> problems;
  for (const RenderProvenance& t : tests)
    for (const RenderProvenance& r : references) {
      std::string s = SharedRandomNumbers(t, r);
      if (!s.empty()) problems.push_back(std::move(s));
    }
  return problems;
}

}  // namespace wf
