#pragma once
// BSDF parameter sets shared by the BSDF tests, with readable names for gtest.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/vec.h"
#include "scene/scene_desc.h"

namespace wf::test {

inline BsdfDesc Diffuse(Color3 albedo) {
  BsdfDesc b;
  b.type = BsdfType::kDiffuse;
  b.colour = albedo;
  return b;
}
inline BsdfDesc Mirror() {
  BsdfDesc b;
  b.type = BsdfType::kMirror;
  return b;
}
inline BsdfDesc Dielectric(float intIOR, float extIOR) {
  BsdfDesc b;
  b.type = BsdfType::kDielectric;
  b.intIOR = intIOR;
  b.extIOR = extIOR;
  return b;
}
inline BsdfDesc Microfacet(float alpha, float intIOR, float extIOR, Color3 kd) {
  BsdfDesc b;
  b.type = BsdfType::kMicrofacet;
  b.alpha = alpha;
  b.intIOR = intIOR;
  b.extIOR = extIOR;
  b.colour = kd;
  return b;
}
inline BsdfDesc RoughDielectric(float alpha, float intIOR, float extIOR) {
  BsdfDesc b;
  b.type = BsdfType::kRoughDielectric;
  b.alpha = alpha;
  b.intIOR = intIOR;
  b.extIOR = extIOR;
  return b;
}

/// A short identifier-safe name: "microfacet_a10_i150_e101_kd50".
inline std::string CaseName(const BsdfDesc& b) {
  const auto num = [](float v) { return std::to_string(int(std::lround(v * 100))); };
  std::string s = BsdfTypeName(b.type);
  switch (b.type) {
    case BsdfType::kDiffuse:
      s += "_alb" + num(MaxComponent(b.colour));
      break;
    case BsdfType::kMirror:
      break;
    case BsdfType::kDielectric:
      s += "_i" + num(b.intIOR) + "_e" + num(b.extIOR);
      break;
    case BsdfType::kMicrofacet:
      s += "_a" + num(b.alpha) + "_i" + num(b.intIOR) + "_e" + num(b.extIOR) + "_kd" +
           num(MaxComponent(b.colour));
      break;
    case BsdfType::kRoughDielectric:
      s += "_a" + num(b.alpha) + "_i" + num(b.intIOR) + "_e" + num(b.extIOR);
      break;
  }
  return s;
}

/// Unit direction at polar angle theta (radians) in the xz plane: Nori's ttest convention.
inline Vec3 DirectionAt(double theta) {
  return Vec3(float(std::sin(theta)), 0.0f, float(std::cos(theta)));
}

}  // namespace wf::test
