#include "scene/plugin_registry.h"

#include <fmt/format.h>

#include "core/bsdf.h"
#include "core/error.h"
#include "scene/compiled_bsdfs.h"
#include "scene/texture_plugins.h"
#include "scene/xml_values.h"

namespace wf {
namespace {

/// One row of a plugin table: the type name and the function reading its properties.
template <typename Desc>
struct Plugin {
  const char* name;
  void (*read)(PropertyList& p, Desc& d);
};

// ---- Range checks: errors point at the offending property (or at the object if defaulted).

std::string Num(double v) { return fmt::format("{}", v); }

float Positive(PropertyList& p, const char* name, float def) {
  const float v = p.GetFloat(name, def);
  if (!(v > 0)) p.Fail(name, "must be > 0 (got " + Num(v) + ")");
  return v;
}

float NonNegative(PropertyList& p, const char* name, float def) {
  const float v = p.GetFloat(name, def);
  if (!(v >= 0)) p.Fail(name, "must be >= 0 (got " + Num(v) + ")");
  return v;
}

int AtLeast(PropertyList& p, const char* name, int def, int min) {
  const int v = p.GetInteger(name, def);
  if (v < min) p.Fail(name, "must be >= " + std::to_string(min) + " (got " + std::to_string(v) + ")");
  return v;
}

/// Like AtLeast, but an absent property stays -1 ("the consumer's default").
int OptionalAtLeast(PropertyList& p, const char* name, int min) {
  return p.Has(name) ? AtLeast(p, name, 0, min) : -1;
}

float Probability(PropertyList& p, const char* name, float def) {
  const float v = p.GetFloat(name, def);
  if (!(v > 0 && v < 1)) p.Fail(name, "must be in (0, 1) (got " + Num(v) + ")");
  return v;
}

/// A reflectance: every component in [0, 1], so that the BSDF conserves energy.
Color3 UnitColor(PropertyList& p, const char* name, Color3 def) {
  const Color3 c = p.GetColor(name, def);
  for (int i = 0; i < 3; ++i)
    if (!(c[i] >= 0 && c[i] <= 1))
      p.Fail(name, fmt::format("must have components in [0, 1] (got {}, {}, {})", c.r, c.g, c.b));
  return c;
}

/// An emitted quantity (radiance, power, energy): required, components >= 0.
Color3 Emission(PropertyList& p, const char* name) {
  const Color3 c = p.GetColor(name);
  if (!(c.r >= 0 && c.g >= 0 && c.b >= 0))
    p.Fail(name, fmt::format("must not be negative (got {}, {}, {})", c.r, c.g, c.b));
  return c;
}

// ---- The tables. Defaults are those of the Desc structs, i.e. Nori's.

// A BSDF reads the parameters its traits list (core/bsdf.h BsdfParamsOf), each by its slot's rule.
void ReadBsdf(PropertyList& p, BsdfDesc& d) {
  for (const BsdfParam& param : BsdfParamsOf(d.type)) {
    switch (param.slot) {
      case BsdfSlot::kColour: d.colour = UnitColor(p, param.name, d.colour); break;
      case BsdfSlot::kAlpha: d.alpha = Positive(p, param.name, d.alpha); break;
      case BsdfSlot::kIor:
        d.intIOR = Positive(p, "intIOR", d.intIOR);
        d.extIOR = Positive(p, "extIOR", d.extIOR);
        break;
    }
  }
}

const Plugin<EmitterDesc> kEmitters[] = {
    {"area", [](PropertyList& p, EmitterDesc& d) {
       d.type = EmitterType::kArea;
       d.radiance = Emission(p, "radiance");
     }},
    {"point", [](PropertyList& p, EmitterDesc& d) {
       d.type = EmitterType::kPoint;
       d.position = p.GetPoint("position");
       d.power = Emission(p, "power");
     }},
};

const Plugin<FilterDesc> kFilters[] = {
    {"gaussian", [](PropertyList& p, FilterDesc& d) {
       d.type = FilterType::kGaussian;
       d.radius = Positive(p, "radius", 2.0f);
       d.stddev = Positive(p, "stddev", 0.5f);
     }},
    {"mitchell", [](PropertyList& p, FilterDesc& d) {
       d.type = FilterType::kMitchell;
       d.radius = Positive(p, "radius", 2.0f);
       d.B = p.GetFloat("B", d.B);
       d.C = p.GetFloat("C", d.C);
     }},
    {"tent", [](PropertyList& p, FilterDesc& d) {
       d.type = FilterType::kTent;
       d.radius = Positive(p, "radius", 1.0f);
     }},
    {"box", [](PropertyList& p, FilterDesc& d) {
       d.type = FilterType::kBox;
       d.radius = Positive(p, "radius", 0.5f);
     }},
};

void NoProperties(PropertyList&, IntegratorDesc&) {}
// Path tracers: optional bounce cap and roulette switch (Embree's tutorial: 8 bounces, no roulette).
void ReadPathOptions(PropertyList& p, IntegratorDesc& d) {
  d.maxDepth = OptionalAtLeast(p, "maxDepth", 1);
  d.russianRoulette = p.GetBoolean("russianRoulette", true);
  if (!d.russianRoulette && d.maxDepth < 0)
    p.Fail("russianRoulette", "false needs a maxDepth (paths would never end)");
}

const Plugin<IntegratorDesc> kIntegrators[] = {
    {"normals", NoProperties},
    {"ao", NoProperties},
    {"simple", [](PropertyList& p, IntegratorDesc& d) {
       d.position = p.GetPoint("position");
       d.energy = Emission(p, "energy");
     }},
    {"whitted", NoProperties},
    // The ETH Zurich edition's: average visibility within `length` (required, as there), and
    // the direct light of every point emitter.
    {"av", [](PropertyList& p, IntegratorDesc& d) {
       if (!p.Has("length")) p.Fail("length", "is required (float length: how far a blocker counts)");
       d.length = Positive(p, "length", 0.0f);
     }},
    {"direct", NoProperties},
    {"direct_ems", NoProperties},
    {"direct_mats", NoProperties},
    {"direct_mis", NoProperties},
    {"path_mats", ReadPathOptions},
    {"path_ems", ReadPathOptions},
    {"path_mis", ReadPathOptions},
};

const Plugin<SamplerDesc> kSamplers[] = {
    {"independent", [](PropertyList& p, SamplerDesc& d) { d.sampleCount = AtLeast(p, "sampleCount", 1, 1); }},
    {"sobol", [](PropertyList& p, SamplerDesc& d) {
       d.sampleCount = AtLeast(p, "sampleCount", 1, 1);
       d.type = SamplerType::kSobol;
     }},
};

const Plugin<CameraDesc> kCameras[] = {
    {"perspective", [](PropertyList& p, CameraDesc& d) {
       d.toWorld = p.GetTransform("toWorld", d.toWorld);
       d.fov = Positive(p, "fov", d.fov);
       if (!(d.fov < 180)) p.Fail("fov", "must be < 180 degrees (got " + Num(d.fov) + ")");
       d.width = AtLeast(p, "width", d.width, 1);
       d.height = AtLeast(p, "height", d.height, 1);
       d.nearClip = Positive(p, "nearClip", d.nearClip);
       d.farClip = Positive(p, "farClip", d.farClip);
       if (!(d.farClip > d.nearClip)) p.Fail("farClip", "must be greater than nearClip");
       d.apertureRadius = NonNegative(p, "apertureRadius", d.apertureRadius);
       d.focalDistance = Positive(p, "focalDistance", d.focalDistance);
     }},
};

const Plugin<MeshProperties> kMeshes[] = {
    {"obj", [](PropertyList& p, MeshProperties& d) {
       d.filename = p.GetString("filename");
       d.filenameWhere = p.Where("filename");
       if (d.filename.empty()) p.Fail("filename", "is empty");
       d.toWorld = p.GetTransform("toWorld", Transform());
     }},
    {"sphere", [](PropertyList& p, MeshProperties& d) {
       d.sphere = true;
       d.center = p.GetPoint("center", Vec3());
       d.radius = Positive(p, "radius", d.radius);
     }},
};

const Plugin<TestDesc> kTests[] = {
    {"ttest", [](PropertyList& p, TestDesc& d) {
       d.references = ParseFloatList(p.GetString("references", ""), p.Where("references"));
       d.angles = ParseFloatList(p.GetString("angles", ""), p.Where("angles"));
       d.sampleCount = OptionalAtLeast(p, "sampleCount", 1);
       d.significanceLevel = Probability(p, "significanceLevel", d.significanceLevel);
     }},
    {"chi2test", [](PropertyList& p, TestDesc& d) {
       d.significanceLevel = Probability(p, "significanceLevel", d.significanceLevel);
       d.cosThetaResolution = AtLeast(p, "cosThetaResolution", d.cosThetaResolution, 1);
       d.phiResolution = AtLeast(p, "phiResolution", 2 * d.cosThetaResolution, 1);
       d.minExpFrequency = Positive(p, "minExpFrequency", d.minExpFrequency);
       d.sampleCount = OptionalAtLeast(p, "sampleCount", 1);
       d.testCount = AtLeast(p, "testCount", d.testCount, 1);
     }},
};

template <typename Desc, size_t N>
std::vector<std::string> Names(const Plugin<Desc> (&table)[N]) {
  std::vector<std::string> names;
  for (const Plugin<Desc>& plugin : table) names.push_back(plugin.name);
  return names;
}

[[noreturn]] void FailUnknownType(const XmlObject& obj, const std::vector<std::string>& names) {
  std::string known;
  for (const std::string& name : names) known += (known.empty() ? "" : ", ") + name;
  throw Error(obj.where.ToString() + ": unknown " + ObjectTagName(obj.tag) + " type '" + obj.type +
              "' (known: " + known + ")");
}

/// Finds the object's type in `table`, reads it, and rejects properties nobody read.
template <typename Desc, size_t N>
Desc Build(XmlObject& obj, const Plugin<Desc> (&table)[N]) {
  for (const Plugin<Desc>& plugin : table) {
    if (obj.type != plugin.name) continue;
    Desc d;
    plugin.read(obj.props, d);
    obj.props.CheckAllUsed();
    return d;
  }
  FailUnknownType(obj, Names(table));
}

}  // namespace

std::vector<std::string> PluginNames(ObjectTag tag) {
  switch (tag) {
    case ObjectTag::kMesh: return Names(kMeshes);
    case ObjectTag::kBsdf: {
      std::vector<std::string> names;
      for (int t = 0; t < kBsdfTypeCount; ++t) names.push_back(BsdfTypeName(BsdfType(t)));
      return names;
    }
    case ObjectTag::kEmitter: return Names(kEmitters);
    case ObjectTag::kCamera: return Names(kCameras);
    case ObjectTag::kIntegrator: return Names(kIntegrators);
    case ObjectTag::kSampler: return Names(kSamplers);
    case ObjectTag::kRFilter: return Names(kFilters);
    case ObjectTag::kTest: return Names(kTests);
    case ObjectTag::kTexture: return TexturePluginNames();
    case ObjectTag::kScene: return {};
  }
  return {};
}

BsdfDesc MakeBsdf(XmlObject& obj) {
  const std::optional<BsdfType> type = BsdfTypeFromName(obj.type);
  if (!type) FailUnknownType(obj, PluginNames(ObjectTag::kBsdf));
  BsdfDesc d;
  d.type = *type;
  ReadBsdf(obj.props, d);
  obj.props.CheckAllUsed();
  CheckBsdfCompiled(d.type, CompiledBsdfTypes(), obj.where);  // a reduced build (WF_BSDF_TYPES)
  d.where = obj.where;
  return d;
}

EmitterDesc MakeEmitter(XmlObject& obj) {
  EmitterDesc d = Build(obj, kEmitters);
  d.where = obj.where;
  return d;
}

FilterDesc MakeFilter(XmlObject& obj) { return Build(obj, kFilters); }

IntegratorDesc MakeIntegrator(XmlObject& obj) {
  IntegratorDesc d = Build(obj, kIntegrators);
  d.type = obj.type;
  d.where = obj.where;
  return d;
}

SamplerDesc MakeSampler(XmlObject& obj) { return Build(obj, kSamplers); }

CameraDesc MakeCamera(XmlObject& obj) {
  CameraDesc d = Build(obj, kCameras);
  d.where = obj.where;
  return d;
}

MeshProperties MakeMeshProperties(XmlObject& obj) { return Build(obj, kMeshes); }

TestDesc MakeTest(XmlObject& obj) {
  TestDesc d = Build(obj, kTests);
  d.type = obj.type;
  d.where = obj.where;
  return d;
}

}  // namespace wf
