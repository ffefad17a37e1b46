#pragma once
// Where a render's random numbers came from, as its EXR header records it (the partial header
// of core/partial_header.h: identity with seed and sampler, and the sample record), and whether
// two renders' random numbers overlap.
//
// Statistical comparisons treat renders as independent draws. Two images of one render (equal
// identities) whose records overlap hold the same samples, and two passes of one sobol render
// are parts of one scrambled sequence: either pair is refused. Two renders of the same seed and
// sampler whose records overlap reuse the same random numbers for those samples (the sampler is
// keyed by seed, pixel and sample index), whatever their scene or integrator: their noise is
// correlated, a test between them means little, and an error against such a reference shrinks
// towards zero: that pair is warned about.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/partial_header.h"

namespace wf {

/// What one image file says about how it was sampled.
struct RenderProvenance {
  std::string path;
  /// Absent when the file is not one of render's EXRs (a PNG, another program's EXR, an imgdiff
  /// moments file, a render from before the sample record).
  std::optional<PartialHeader> header;

  /// Samples per pixel, averaged over the image's window (its record's whole samples), 0 when
  /// not recorded.
  double SamplesPerPixel() const;
};

/// Reads the partial header of `path` when it has one. Throws wf::Error "FILE: ..." when an EXR
/// cannot be read or its header is malformed.
RenderProvenance ReadRenderProvenance(const std::string& path);

/// Whether passes of a render made with `sampler` (a wf.sampler value) are independent draws.
/// Pseudo-random samplers give independent passes; a quasi-Monte Carlo sequence split into
/// passes does not.
bool SamplerGivesIndependentPasses(const std::string& sampler);

/// Why `a` and `b` are not two renders at all, or empty: parts of one render (equal identities)
/// whose records overlap (the same samples twice), or passes of one render whose sampler does
/// not give independent passes. Such a pair must be refused.
std::string SameRender(const RenderProvenance& a, const RenderProvenance& b);

/// Why `a` and `b` share random numbers, or empty: the same seed and sampler with overlapping
/// records (or, for a sampler without independent passes, any records). Renders that record
/// nothing are assumed independent.
std::string SharedRandomNumbers(const RenderProvenance& a, const RenderProvenance& b);

/// Throws wf::Error with SameRender's reason for the first such pair among `renders`.
void CheckNoRenderTwice(const std::vector<RenderProvenance>& renders);

/// One line per pair of renders within `group` that share random numbers (a group's renders
/// must be independent for its variance to mean anything).
std::vector<std::string> DependentWithinGroup(const std::vector<RenderProvenance>& group);

/// One line per pair (a from `tests`, b from `references`) that shares random numbers.
std::vector<std::string> DependentAcrossGroups(const std::vector<RenderProvenance>& tests,
                                               const std::vector<RenderProvenance>& references);

}  // namespace wf
