#include "scene/property_list.h"

#include "core/error.h"

namespace wf {

const char* PropertyTypeName(PropertyType t) {
  switch (t) {
    case PropertyType::kBoolean: return "boolean";
    case PropertyType::kInteger: return "integer";
    case PropertyType::kFloat: return "float";
    case PropertyType::kString: return "string";
    case PropertyType::kPoint: return "point";
    case PropertyType::kVector: return "vector";
    case PropertyType::kColor: return "color";
    case PropertyType::kTransform: return "transform";
  }
  return "unknown";
}

void PropertyList::SetOwner(std::string owner, SourceLocation where) {
  owner_ = std::move(owner);
  ownerWhere_ = std::move(where);
}

void PropertyList::Add(const std::string& name, Property p) {
  const int prev = Find(name);
  if (prev >= 0)
    throw Error(p.where.ToString() + ": property '" + name + "' is given twice (first at " +
                values_[size_t(prev)].where.ToString() + ")");
  names_.push_back(name);
  values_.push_back(std::move(p));
  used_.push_back(false);
}

int PropertyList::Find(const std::string& name) const {
  for (size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return int(i);
  return -1;
}

const Property* PropertyList::Lookup(const std::string& name, PropertyType type) {
  const int i = Find(name);
  if (i < 0) return nullptr;
  const Property& p = values_[size_t(i)];
  if (p.type != type)
    throw Error(p.where.ToString() + ": property '" + name + "' of " + owner_ +
                " has the wrong type: expected <" + PropertyTypeName(type) + ">, got <" +
                PropertyTypeName(p.type) + ">");
  used_[size_t(i)] = true;
  return &p;
}

const Property& PropertyList::Require(const std::string& name, PropertyType type) {
  const Property* p = Lookup(name, type);
  if (!p)
    throw Error(ownerWhere_.ToString() + ": " + owner_ + " requires the <" +
                PropertyTypeName(type) + "> property '" + name + "', which is missing");
  return *p;
}

bool PropertyList::GetBoolean(const std::string& name, bool def) {
  const Property* p = Lookup(name, PropertyType::kBoolean);
  return p ? p->boolean : def;
}

int PropertyList::GetInteger(const std::string& name, int def) {
  const Property* p = Lookup(name, PropertyType::kInteger);
  return p ? p->integer : def;
}

float PropertyList::GetFloat(const std::string& name, float def) {
  const Property* p = Lookup(name, PropertyType::kFloat);
  return p ? p->real : def;
}

std::string PropertyList::GetString(const std::string& name, const std::string& def) {
  const Property* p = Lookup(name, PropertyType::kString);
  return p ? p->string : def;
}

namespace {
const Property* WithComponents(const Property* p, const std::string& name, const std::string& owner, int count) {
  if (p && p->components != count)
    throw Error(p->valueWhere.ToString() + ": property '" + name + "' of " + owner + ": expected " +
                std::to_string(count) + " numbers, got " + std::to_string(p->components) + " in '" + p->string + "'");
  return p;
}
}  // namespace

Vec3 PropertyList::GetPoint(const std::string& name, Vec3 def) {
  const Property* p = WithComponents(Lookup(name, PropertyType::kPoint), name, owner_, 3);
  return p ? p->vec : def;
}

Vec3 PropertyList::GetVector(const std::string& name, Vec3 def) {
  const Property* p = WithComponents(Lookup(name, PropertyType::kVector), name, owner_, 3);
  return p ? p->vec : def;
}

Vec2 PropertyList::GetVec2(const std::string& name, Vec2 def) {
  // Either tag: the ETH edition writes <point name="delta"> and <vector name="scale">.
  const int i = Find(name);
  if (i < 0) return def;
  const PropertyType t = values_[size_t(i)].type == PropertyType::kVector ? PropertyType::kVector : PropertyType::kPoint;
  const Property* p = WithComponents(Lookup(name, t), name, owner_, 2);
  return {p->vec.x, p->vec.y};
}

Color3 PropertyList::GetColor(const std::string& name, Color3 def) {
  const Property* p = Lookup(name, PropertyType::kColor);
  return p ? Color3(p->vec.x, p->vec.y, p->vec.z) : def;
}

Transform PropertyList::GetTransform(const std::string& name, const Transform& def) {
  const Property* p = Lookup(name, PropertyType::kTransform);
  return p ? p->transform : def;
}

std::string PropertyList::GetString(const std::string& name) {
  return Require(name, PropertyType::kString).string;
}

Vec3 PropertyList::GetPoint(const std::string& name) {
  return WithComponents(&Require(name, PropertyType::kPoint), name, owner_, 3)->vec;
}

Color3 PropertyList::GetColor(const std::string& name) {
  const Vec3 v = Require(name, PropertyType::kColor).vec;
  return {v.x, v.y, v.z};
}

const SourceLocation& PropertyList::Where(const std::string& name) const {
  const int i = Find(name);
  return i >= 0 ? values_[size_t(i)].where : ownerWhere_;
}

void PropertyList::Fail(const std::string& name, const std::string& problem) const {
  throw Error(Where(name).ToString() + ": property '" + name + "' of " + owner_ + " " + problem);
}

void PropertyList::CheckAllUsed() const {
  for (size_t i = 0; i < names_.size(); ++i)
    if (!used_[i])
      throw Error(values_[i].where.ToString() + ": unknown property '" + names_[i] + "' for " +
                  owner_);
}

}  // namespace wf
