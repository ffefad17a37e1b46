#pragma once
// The typed properties of one XML object (<float name="fov" value="30"/>, ...), read by the
// plugin that the object names. Like Nori's PropertyList, lookups are typed and a property of
// the wrong type is an error; unlike it, every property the file gives must be read by the
// plugin (CheckAllUsed), so a misspelt name is reported instead of silently ignored.

#include <cstdint>
#include <string>
#include <vector>

#include "core/transform.h"
#include "core/vec.h"
#include "scene/scene_desc.h"

namespace wf {

/// The XML property tags, by their tag names.
enum class PropertyType : uint8_t { kBoolean, kInteger, kFloat, kString, kPoint, kVector, kColor, kTransform };
/// The tag name of a property type ("integer", "float", ...).
const char* PropertyTypeName(PropertyType t);

/// One property as written in the file; only the member of its type is meaningful.
struct Property {
  PropertyType type = PropertyType::kFloat;
  bool boolean = false;
  int integer = 0;
  float real = 0;
  std::string string;
  Vec3 vec;  ///< point, vector and colour (r, g, b in x, y, z)
  int components = 3;  ///< point, vector: 2 for a 2D value (z = 0); `string` keeps the text
  SourceLocation valueWhere;  ///< the value attribute, for errors found by the getters
  Transform transform;
  SourceLocation where;  ///< the property element
};

/// Named properties of one object, in document order, with a record of which were read.
class PropertyList {
 public:
  /// Names the owning object in messages ("camera 'perspective'") and locates it.
  void SetOwner(std::string owner, SourceLocation where);
  const std::string& Owner() const { return owner_; }
  const SourceLocation& OwnerWhere() const { return ownerWhere_; }

  /// Adds a property; a name given twice in one object is an error at the second one.
  void Add(const std::string& name, Property p);
  bool Has(const std::string& name) const { return Find(name) >= 0; }

  // Typed getters with Nori's defaults; a present property of another type is an error.
  bool GetBoolean(const std::string& name, bool def);
  int GetInteger(const std::string& name, int def);
  float GetFloat(const std::string& name, float def);
  std::string GetString(const std::string& name, const std::string& def);
  Vec3 GetPoint(const std::string& name, Vec3 def);
  Vec3 GetVector(const std::string& name, Vec3 def);
  Color3 GetColor(const std::string& name, Color3 def);
  /// A 2D <point> or <vector> (texture parameters); 3D points and vectors refuse 2 numbers.
  Vec2 GetVec2(const std::string& name, Vec2 def);
  Transform GetTransform(const std::string& name, const Transform& def);

  // Required getters: a missing property is an error at the owning object.
  std::string GetString(const std::string& name);
  Vec3 GetPoint(const std::string& name);
  Color3 GetColor(const std::string& name);

  /// Location of a property, or of the owner when the property is absent (for range errors).
  const SourceLocation& Where(const std::string& name) const;
  /// Throws "where: property 'name' of <owner> <problem>".
  [[noreturn]] void Fail(const std::string& name, const std::string& problem) const;
  /// Throws "unknown property" for the first property (in document order) nobody read.
  void CheckAllUsed() const;

 private:
  int Find(const std::string& name) const;
  /// The property if present (checking its type, marking it read), else nullptr.
  const Property* Lookup(const std::string& name, PropertyType type);
  const Property& Require(const std::string& name, PropertyType type);

  std::vector<std::string> names_;
  std::vector<Property> values_;
  std::vector<bool> used_;
  std::string owner_ = "object";
  SourceLocation ownerWhere_;
};

}  // namespace wf
