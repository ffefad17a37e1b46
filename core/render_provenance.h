#pragma once
// Where a render's random numbers came from, as its EXR header records it (render and merge
// write wf.* attributes), and whether two renders' random numbers overlap.
//
// Statistical comparisons treat renders as independent draws. Two renders of the same seed whose
// sample ranges overlap reuse the same random numbers for those samples (the sampler is keyed by
// seed, pixel and sample index), whatever their scene or integrator: their noise is correlated,
// a test between them is invalid, and an error against such a reference shrinks towards zero.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wf {

/// What one image file says about how it was sampled. Fields are empty when the file does not
/// record them (a PNG, an EXR of another program, an imgdiff moments file).
struct RenderProvenance {
  std::string path;
  std::optional<uint64_t> seed;                             ///< wf.seed
  std::optional<std::pair<uint32_t, uint32_t>> samples;  ///< wf.samples: [begin, end) per pixel
  std::string integrator;                                   ///< wf.integrator
  std::string scene;                                        ///< wf.scene
  std::string sampler;                                      ///< wf.sampler (absent: independent)
  std::map<std::string, std::string> attributes;            ///< every wf.* attribute, as written

  /// Samples per pixel (end - begin), 0 when not recorded.
  uint32_t SamplesPerPixel() const { return samples ? samples->second - samples->first : 0; }
};

/// Reads the wf.* attributes of `path`: an EXR's header, nothing for other formats. Throws
/// wf::Error when an EXR cannot be read or a recorded wf.seed / wf.samples is malformed.
RenderProvenance ReadRenderProvenance(const std::string& path);

/// Whether passes of a render made with `sampler` (a wf.sampler value; empty for renders that do
/// not record one) are independent draws. Pseudo-random samplers give independent passes;
/// a quasi-Monte Carlo sequence split into passes does not.
bool SamplerGivesIndependentPasses(const std::string& sampler);

/// Why `a` and `b` cannot be treated as independent renders, or empty when nothing recorded says
/// so: the same seed with overlapping sample ranges, or with a range unrecorded (merge's output
/// records the seed but not the range, which most likely starts at 0). Renders that record no
/// seed are assumed independent.
std::string SharedRandomNumbers(const RenderProvenance& a, const RenderProvenance& b);

/// One line per pair of renders within `group` that share random numbers (a group's renders
/// must be independent for its variance to mean anything), and per render of `group` whose
/// sampler does not give independent passes (when the group holds several).
std::vector<std::string> DependentWithinGroup(const std::vector<RenderProvenance>& group);

/// One line per pair (a from `tests`, b from `references`) that shares random numbers.
std::vector<std::string> DependentAcrossGroups(const std::vector<RenderProvenance>& tests,
                                               const std::vector<RenderProvenance>& references);

}  // namespace wf
