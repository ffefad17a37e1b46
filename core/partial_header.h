#pragma once
// The header of a render's EXR that merge and render --resume read: which render the image
// belongs to (RenderIdentity), where it sits in the full image, and its sample record. Stored
// as string attributes: wf.sceneHash, wf.dialect, wf.sampler, wf.integrator, wf.seed, wf.fullSize,
// wf.rayOffset, wf.crop ("x0 y0 x1 y1"), wf.record (core/sample_record.h), and wf.scene (the scene's path
// where it was rendered: informational, never compared).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/sample_record.h"

namespace wf {

/// What makes two images parts of one render: merge and --resume accept only equal identities.
struct RenderIdentity {
  std::string sceneHash;   ///< the scene's content hash (scene/scene_hash.h)
  std::string dialect;     ///< the Nori edition it was read as (scene/dialect.h): "nori" or "eth"
  std::string sampler;     ///< the path sampler (core/sampler.h): "independent" or "sobol"
  std::string integrator;  ///< its type, then any parameter the scene file did not set
  std::string seed;
  std::string fullSize;    ///< "W H" of the full image
  std::string rayOffset;   ///< "error bound" or "fixed EPS"
};

/// The first field in which two identities differ.
struct IdentityMismatch {
  std::string field;  ///< as a person reads it: "scene content", "seed", "image size", ...
  std::string first, second;
};
/// The first difference of a from b, or nothing when they are equal.
std::optional<IdentityMismatch> CompareIdentities(const RenderIdentity& a, const RenderIdentity& b);

/// Everything the header holds.
struct PartialHeader {
  std::string scene;  ///< path of the scene file where the image was made (not compared)
  RenderIdentity identity;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< the image's window in the full image
  std::vector<SampleBlock> record;
};

/// The attributes WriteExr stores for `h`.
std::map<std::string, std::string> PartialHeaderAttributes(const PartialHeader& h);
/// The header from an EXR's attributes (ReadExrAttributes). Throws wf::Error "FILE: ..." when
/// one is missing ("not an image of this renderer") or unreadable; a missing wf.dialect is
/// "nori" and a missing wf.sampler "independent" (images from before them were all those).
PartialHeader ParsePartialHeader(const std::map<std::string, std::string>& attributes, const std::string& file);
/// ParsePartialHeader of the EXR at `path`.
PartialHeader ReadPartialHeader(const std::string& path);

}  // namespace wf
