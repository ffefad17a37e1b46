#pragma once
// The BSDF registry: one line per BSDF type in WF_BSDF_LIST. The type enum, the names, the
// delta and transmission flags, the compiled-in set, the plugin table and every dispatch
// switch are generated from it. A type's maths and parameters live in its own file,
// core/bsdf_<name>-inl.h (traits struct <Type>Bsdf), included by core/bsdfs-inl.h.

#include <cstdint>
#include <optional>
#include <string_view>

#include "core/source_location.h"
#include "core/vec.h"

// X(Type, name, delta, transmits):
//   Type       BsdfType::k<Type> and the traits struct <Type>Bsdf of core/bsdf_<name>-inl.h;
//   name       the plugin name in scene files (<bsdf type="name">);
//   delta      every lobe is a Dirac: no light sampling or MIS at its vertices;
//   transmits  wo may lie on the other side of the surface (refraction; changes eta).
// The order is the order of the per-type kernels in a stage plan.
#define WF_BSDF_LIST(X)                              \
  X(Diffuse, diffuse, false, false)                  \
  X(Mirror, mirror, true, false)                     \
  X(Dielectric, dielectric, true, true)              \
  X(Microfacet, microfacet, false, false)            \
  X(RoughDielectric, roughdielectric, false, true)

namespace wf {

/// BSDF kinds, in registry order.
enum class BsdfType : uint8_t {
#define WF_BSDF_ENUM(Type, name, delta, transmits) k##Type,
  WF_BSDF_LIST(WF_BSDF_ENUM)
#undef WF_BSDF_ENUM
};

#define WF_BSDF_COUNT(Type, name, delta, transmits) +1
inline constexpr int kBsdfTypeCount = 0 WF_BSDF_LIST(WF_BSDF_COUNT);
#undef WF_BSDF_COUNT

namespace bsdf_registry {
struct Row {
  const char* name;
  bool delta, transmits;
};
inline constexpr Row kRows[] = {
#define WF_BSDF_ROW(Type, name, delta, transmits) {#name, delta, transmits},
    WF_BSDF_LIST(WF_BSDF_ROW)
#undef WF_BSDF_ROW
};

// WF_BSDF_TYPES (CMake) passes the types compiled into the kernels of a reduced build as
// WF_BSDF_TYPES_COMPILED="diffuse,mirror"; a full build defines nothing. A type left out has no kernel and its scenes fail to load.
#ifdef WF_BSDF_TYPES_COMPILED
inline constexpr std::string_view kCompiledList = WF_BSDF_TYPES_COMPILED;
#else
inline constexpr std::string_view kCompiledList = "*";
#endif
constexpr bool InCompiledList(std::string_view name) {
  if (kCompiledList == "*") return true;
  for (size_t begin = 0; begin <= kCompiledList.size();) {
    size_t end = kCompiledList.find(',', begin);
    if (end == std::string_view::npos) end = kCompiledList.size();
    if (kCompiledList.substr(begin, end - begin) == name) return true;
    begin = end + 1;
  }
  return false;
}
}  // namespace bsdf_registry

/// The plugin name of a BSDF type ("diffuse", "mirror", ...).
constexpr const char* BsdfTypeName(BsdfType t) { return bsdf_registry::kRows[size_t(t)].name; }
/// The type of a plugin name, if it is one.
constexpr std::optional<BsdfType> BsdfTypeFromName(std::string_view name) {
  for (int t = 0; t < kBsdfTypeCount; ++t)
    if (name == bsdf_registry::kRows[t].name) return BsdfType(t);
  return std::nullopt;
}
/// Whether every lobe of the type is a Dirac delta (no light sampling at its vertices). An
/// index-matched roughdielectric also samples a Dirac (BsdfSample::isDelta), but the type is
/// not delta.
constexpr bool IsDeltaBsdf(BsdfType t) { return bsdf_registry::kRows[size_t(t)].delta; }
/// Whether the type transmits (wo on the other side); the others are one-sided and return 0
/// for wi below the surface.
constexpr bool IsTransmissiveBsdf(BsdfType t) { return bsdf_registry::kRows[size_t(t)].transmits; }
/// Whether this build compiled the type's kernels (CMake option WF_BSDF_TYPES).
constexpr bool IsBsdfCompiled(BsdfType t) { return bsdf_registry::InCompiledList(BsdfTypeName(t)); }

/// The parameter slots a BSDF can read. Each type's traits list the slots it reads with their
/// plugin property names (core/bsdf_<name>-inl.h, kParams); the range checks follow the slot.
enum class BsdfSlot : uint8_t {
  kColour,  ///< a reflectance, every component in [0, 1] (diffuse albedo, microfacet kd)
  kAlpha,   ///< Beckmann roughness, > 0
  kIor,     ///< intIOR and extIOR together, each > 0
};
/// One parameter of a type: its property name in scene files and the slot it fills.
struct BsdfParam {
  const char* name;  ///< "albedo", "kd", "alpha"; for kIor unused (intIOR and extIOR)
  BsdfSlot slot;
};

/// Parameters of every BSDF type; a type reads only the slots its traits list. Defaults are
/// Nori's.
struct BsdfDesc {
  BsdfType type = BsdfType::kDiffuse;
  Color3 colour{0.5f};    ///< kColour: diffuse albedo, microfacet kd (ks = 1 - max(kd))
  float alpha = 0.1f;     ///< kAlpha: Beckmann roughness
  float intIOR = 1.5046f; ///< kIor
  float extIOR = 1.000277f;
  /// kColour from a texture (index into SceneDesc::textures, scene/texture_desc.h), or -1.
  int texture = -1;
  SourceLocation where;
};

}  // namespace wf
