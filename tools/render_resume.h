#pragma once
// render --resume: what an earlier, stopped run of the same render left in its output, checked
// to be a partial of this very render (scene content, integrator, seed, size, ray offset, crop,
// pass) before anything renders. The sampler is keyed by pixel and sample index, so rendering
// the samples it lacks and merging gives the uninterrupted render to float rounding.

#include <cstdint>
#include <string>

#include "core/image_merge.h"
#include "core/partial_header.h"

namespace wf {

/// The state of a render's output file.
struct ResumePoint {
  bool found = false;    ///< the file exists (otherwise the render starts from scratch)
  uint64_t done = 0;     ///< samples of the canonical order it holds
  uint64_t planned = 0;  ///< samples of the render
  bool Complete() const { return found && done == planned; }
};

/// Reads the header of `exr` and checks it against `expected` (MakeRenderHeader of this
/// render): the same identity, and one block with the same window, sample range and sample
/// count. No file: found is false. Throws wf::Error "EXR: cannot resume: ..." naming the field
/// that differs and both values.
ResumePoint ReadResumePoint(const std::string& exr, const PartialHeader& expected);

/// The pixels and weights of `exr`, placed at the window of `expected` (checked again, since
/// the file may have changed since ReadResumePoint). Throws wf::Error when they do not fit.
PartialImage ReadResumePixels(const std::string& exr, const PartialHeader& expected);

}  // namespace wf
