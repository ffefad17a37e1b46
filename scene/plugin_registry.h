#pragma once
// The plugins of the format as one explicit table per object tag (no static
// self-registration: it is unreliable in static libraries). A plugin reads its properties
// from the object's PropertyList, with Nori's names and defaults, and validates their ranges;
// afterwards any property it did not read is reported as unknown.

#include <string>
#include <vector>

#include "core/transform.h"
#include "scene/scene_desc.h"
#include "scene/xml_tree.h"

namespace wf {

/// The plugin type names accepted for a tag, in table order ("diffuse", "mirror", ... for bsdf).
std::vector<std::string> PluginNames(ObjectTag tag);

// Each Make* reads one object of the matching tag; an unknown `type` is an error naming the
// known ones, and so is any property the plugin does not read. Child objects are not looked at.

/// A <bsdf>: diffuse, mirror, dielectric, microfacet, roughdielectric.
BsdfDesc MakeBsdf(XmlObject& obj);
/// An <emitter>: area or point; `mesh` is left at -1 for the caller to fill.
EmitterDesc MakeEmitter(XmlObject& obj);
/// An <rfilter>: gaussian, mitchell, tent, box, with each type's default radius.
FilterDesc MakeFilter(XmlObject& obj);
/// An <integrator>: normals, ao, simple, whitted, direct_*, path_* (maxDepth on path_* only).
IntegratorDesc MakeIntegrator(XmlObject& obj);
/// A <sampler>: independent or sobol.
SamplerDesc MakeSampler(XmlObject& obj);
/// A <camera>: perspective. The filter is a child object, set by the caller.
CameraDesc MakeCamera(XmlObject& obj);

/// The properties of a <mesh>: the file name as written and the object-to-world transform.
struct MeshProperties {
  bool sphere = false;  ///< type "sphere": center and radius instead of a file
  Vec3 center;
  float radius = 1;
  std::string filename;
  SourceLocation filenameWhere;  ///< of the filename property, for file errors
  Transform toWorld;
};
/// A <mesh>: obj (reads filename and toWorld) or sphere (center, radius); the file itself is loaded by the caller.
MeshProperties MakeMeshProperties(XmlObject& obj);

/// Test parameters of a <test> (ttest or chi2test); bsdfs and scenes are left to the caller.
TestDesc MakeTest(XmlObject& obj);

}  // namespace wf
