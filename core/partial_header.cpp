#include "core/partial_header.h"

#include <cstdio>

#include <fmt/format.h>

#include "core/error.h"
#include "core/image.h"

namespace wf {
namespace {

// The identity's fields: attribute name, name in messages, member.
struct IdentityField {
  const char* attribute;
  const char* label;
  std::string RenderIdentity::*member;
};
constexpr IdentityField kIdentityFields[] = {
    {"wf.sceneHash", "scene content (hash of the XML and its meshes)", &RenderIdentity::sceneHash},
    {"wf.dialect", "dialect", &RenderIdentity::dialect},
    {"wf.sampler", "sampler", &RenderIdentity::sampler},
    {"wf.integrator", "integrator", &RenderIdentity::integrator},
    {"wf.seed", "seed", &RenderIdentity::seed},
    {"wf.fullSize", "image size", &RenderIdentity::fullSize},
    {"wf.rayOffset", "ray offset", &RenderIdentity::rayOffset},
};

const std::string& Required(const std::map<std::string, std::string>& a, const std::string& file, const char* name) {
  const auto it = a.find(name);
  if (it == a.end())
    throw Error(fmt::format("{}: not a partial render of this renderer (no '{}' attribute)", file, name));
  return it->second;
}

}  // namespace

std::optional<IdentityMismatch> CompareIdentities(const RenderIdentity& a, const RenderIdentity& b) {
  for (const IdentityField& f : kIdentityFields)
    if (a.*f.member != b.*f.member) return IdentityMismatch{f.label, a.*f.member, b.*f.member};
  return {};
}

std::map<std::string, std::string> PartialHeaderAttributes(const PartialHeader& h) {
  std::map<std::string, std::string> a;
  for (const IdentityField& f : kIdentityFields) a[f.attribute] = h.identity.*f.member;
  a["wf.scene"] = h.scene;
  a["wf.crop"] = fmt::format("{} {} {} {}", h.x0, h.y0, h.x1, h.y1);
  a["wf.record"] = FormatSampleRecord(h.record);
  return a;
}

PartialHeader ParsePartialHeader(const std::map<std::string, std::string>& attributes, const std::string& file) {
  PartialHeader h;
  for (const IdentityField& f : kIdentityFields) {
    if (std::string(f.attribute) == "wf.dialect" && !attributes.count(f.attribute)) {
      h.identity.dialect = "nori";  // written before the dialects: the original's
      continue;
    }
    if (std::string(f.attribute) == "wf.sampler" && !attributes.count(f.attribute)) {
      h.identity.sampler = "independent";  // written before the samplers: Nori's
      continue;
    }
    h.identity.*f.member = Required(attributes, file, f.attribute);
  }
  const auto scene = attributes.find("wf.scene");
  if (scene != attributes.end()) h.scene = scene->second;
  char tail = 0;
  const std::string& crop = Required(attributes, file, "wf.crop");
  if (std::sscanf(crop.c_str(), "%d %d %d %d %c", &h.x0, &h.y0, &h.x1, &h.y1, &tail) != 4 || h.x0 < 0 || h.y0 < 0 ||
      h.x0 >= h.x1 || h.y0 >= h.y1)
    throw Error(fmt::format("{}: unreadable wf.crop attribute '{}'", file, crop));
  const std::string& record = Required(attributes, file, "wf.record");
  std::optional<std::vector<SampleBlock>> blocks = ParseSampleRecord(record);
  if (!blocks) throw Error(fmt::format("{}: unreadable wf.record attribute '{}'", file, record));
  h.record = std::move(*blocks);
  return h;
}

PartialHeader ReadPartialHeader(const std::string& path) { return ParsePartialHeader(ReadExrAttributes(path), path); }

}  // namespace wf
