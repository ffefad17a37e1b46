#pragma once
// First stage of loading: Nori XML text to a tree of objects with typed property lists.
// This stage knows the tags and their attributes, converts property values and transform ops,
// and checks which objects may nest in which; it does not know plugin types (that is
// plugin_registry's job) and it reads no meshes.

#include <cstdint>
#include <string>
#include <vector>

#include "scene/property_list.h"
#include "scene/scene_desc.h"

namespace wf {

/// The object tags of the format.
enum class ObjectTag : uint8_t { kScene, kMesh, kBsdf, kEmitter, kCamera, kIntegrator, kSampler, kRFilter, kTest, kTexture };
/// The tag name ("scene", "mesh", ..., "rfilter", "test").
const char* ObjectTagName(ObjectTag t);

/// One object element: its tag, plugin type, properties and nested objects in document order.
struct XmlObject {
  ObjectTag tag = ObjectTag::kScene;
  std::string type;  ///< the `type` attribute; empty for <scene>
  std::string name;  ///< <texture>: the `name` attribute, the BSDF parameter it fills
  SourceLocation where;
  PropertyList props;
  std::vector<XmlObject> children;
};

/// Parses `xml` (named `fileName` in errors) into its root object, a <scene> or a <test>.
/// Throws wf::Error "file:line:col: problem" for malformed XML, unknown tags, unknown or
/// missing attributes, misplaced elements, duplicate properties and unparseable values.
XmlObject ParseXmlTree(const std::string& xml, const std::string& fileName);

}  // namespace wf
