#include "tools/analysis/render_provenance.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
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

bool RecordsOverlap(const PartialHeader& a, const PartialHeader& b) {
  for (const SampleBlock& x : a.record)
    for (const SampleBlock& y : b.record)
      if (BlocksOverlap(x, y)) return true;
  return false;
}

// "samples [s0, s1)" over the record's blocks (their span when there are several).
std::string SamplesText(const PartialHeader& h) {
  if (h.record.empty()) return "no samples recorded";
  uint32_t s0 = h.record[0].s0, s1 = h.record[0].s1;
  for (const SampleBlock& b : h.record) s0 = std::min(s0, b.s0), s1 = std::max(s1, b.s1);
  return fmt::format("samples [{}, {})", s0, s1);
}

}  // namespace

double RenderProvenance::SamplesPerPixel() const {
  if (!header) return 0;
  const double pixels = double(header->x1 - header->x0) * double(header->y1 - header->y0);
  double samples = 0;
  for (const SampleBlock& b : header->record) samples += double(b.Pixels()) * double(b.WholeSamples());
  return pixels > 0 ? samples / pixels : 0;
}

RenderProvenance ReadRenderProvenance(const std::string& path) {
  RenderProvenance p;
  p.path = path;
  if (!IsExr(path)) return p;
  const std::map<std::string, std::string> attributes = ReadExrAttributes(path);
  if (!attributes.count("wf.record")) return p;  // not one of render's EXRs
  p.header = ParsePartialHeader(attributes, path);
  return p;
}

bool SamplerGivesIndependentPasses(const std::string& sampler) { return sampler.empty() || sampler == "independent"; }

std::string SameRender(const RenderProvenance& a, const RenderProvenance& b) {
  if (!a.header || !b.header || CompareIdentities(a.header->identity, b.header->identity)) return "";
  const RenderIdentity& id = a.header->identity;
  if (RecordsOverlap(*a.header, *b.header))
    return fmt::format("{} and {} hold the same samples (one render, seed {}, overlapping sample ranges): they are "
                       "not independent renders",
                       a.path, b.path, id.seed);
  if (!SamplerGivesIndependentPasses(id.sampler))
    return fmt::format("{} and {} are passes of one {} render (seed {}): parts of one scrambled sequence are not "
                       "independent samples of the pixel mean; give each render its own --seed",
                       a.path, b.path, id.sampler, id.seed);
  return "";
}

std::string SharedRandomNumbers(const RenderProvenance& a, const RenderProvenance& b) {
  if (!a.header || !b.header) return "";
  const RenderIdentity &x = a.header->identity, &y = b.header->identity;
  if (x.seed != y.seed || x.sampler != y.sampler) return "";
  if (SamplerGivesIndependentPasses(x.sampler) && !RecordsOverlap(*a.header, *b.header)) return "";
  const std::string integrators = x.integrator == y.integrator ? fmt::format(", both {}", x.integrator)
                                                               : fmt::format(", {} and {}", x.integrator, y.integrator);
  return fmt::format("{} and {} share seed {} ({}, {}{}): their random numbers are the same, not independent",
                     a.path, b.path, x.seed, SamplesText(*a.header), SamplesText(*b.header), integrators);
}

void CheckNoRenderTwice(const std::vector<RenderProvenance>& renders) {
  for (size_t i = 0; i < renders.size(); ++i)
    for (size_t j = 0; j < i; ++j) {
      const std::string why = SameRender(renders[j], renders[i]);
      if (!why.empty()) throw Error(why);
    }
}

std::vector<std::string> DependentWithinGroup(const std::vector<RenderProvenance>& group) {
  std::vector<std::string> problems;
  for (size_t i = 0; i < group.size(); ++i)
    for (size_t j = i + 1; j < group.size(); ++j) {
      std::string s = SharedRandomNumbers(group[i], group[j]);
      if (!s.empty()) problems.push_back(std::move(s));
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
