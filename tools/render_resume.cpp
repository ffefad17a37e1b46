#include "tools/render_resume.h"

#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"
#include "core/image.h"

namespace wf {
namespace {

std::string Window(const SampleBlock& b) { return fmt::format("{} {} {} {}", b.x0, b.y0, b.x1, b.y1); }
std::string Samples(const SampleBlock& b) { return fmt::format("[{}, {})", b.s0, b.s1); }

// The header of `exr` after the checks; throws naming the first difference.
PartialHeader CheckedHeader(const std::string& exr, const PartialHeader& expected) {
  const PartialHeader h = ReadPartialHeader(exr);
  const std::string what = fmt::format("{}: cannot resume: not a partial of this render", exr);
  if (const auto m = CompareIdentities(h.identity, expected.identity))
    throw Error(fmt::format("{}: {} is '{}' in the file, '{}' here", what, m->field, m->first, m->second));
  if (h.record.size() != 1)
    throw Error(fmt::format("{}: it holds {} blocks of samples (a merged image), a render writes one", what,
                            h.record.size()));
  const SampleBlock& got = h.record.front();
  const SampleBlock& want = expected.record.front();
  if (Window(got) != Window(want))
    throw Error(fmt::format("{}: crop is '{}' in the file, '{}' here", what, Window(got), Window(want)));
  if (Samples(got) != Samples(want))
    throw Error(fmt::format("{}: sample range (--spp, --pass) is {} in the file, {} here", what, Samples(got),
                            Samples(want)));
  if (got.planned != want.planned)
    throw Error(fmt::format("{}: {} samples planned in the file, {} here", what, got.planned, want.planned));
  return h;
}

}  // namespace

ResumePoint ReadResumePoint(const std::string& exr, const PartialHeader& expected) {
  ResumePoint p;
  std::error_code ec;
  if (!std::filesystem::exists(exr, ec)) return p;
  const PartialHeader h = CheckedHeader(exr, expected);
  p.found = true;
  p.done = h.record.front().done;
  p.planned = h.record.front().planned;
  return p;
}

PartialImage ReadResumePixels(const std::string& exr, const PartialHeader& expected) {
  const PartialHeader h = CheckedHeader(exr, expected);
  PartialImage part{ReadImage(exr), ReadExrWeights(exr), h.x0, h.y0, exr};
  if (part.image.Width() != h.x1 - h.x0 || part.image.Height() != h.y1 - h.y0)
    throw Error(fmt::format("{}: cannot resume: a {}x{} image for the window {}", exr, part.image.Width(),
                            part.image.Height(), Window(h.record.front())));
  return part;
}

}  // namespace wf
