// merge: combines partial renders (render --crop / --pass, stopped or checkpointed renders,
// earlier merges) into the image one run gives. Parts belong together when their identities
// match (scene content hash, integrator, seed, size, ray offset: core/partial_header.h), and
// their sample records (core/sample_record.h) say which samples each holds. The merged image
// keeps the weights W and the union of the records, so it can be merged again; an existing
// partial --output is added to.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/image.h"
#include "core/image_merge.h"
#include "core/partial_header.h"
#include "core/sample_record.h"
#include "tools/cli_checks.h"
#include "tools/exr_compression_option.h"

namespace fs = std::filesystem;

namespace {

struct Part {
  std::string file;
  wf::PartialHeader header;
};

std::string Describe(const wf::SampleBlock& b) {
  return fmt::format("samples [{}, {}) of pixels [{}, {}) x [{}, {})", b.s0, b.s1, b.x0, b.x1, b.y0, b.y1);
}

// An existing --output joins the parts (first), when it is a partial render with weights.
void AddExistingOutput(const std::string& output, std::vector<std::string>& files) {
  std::error_code ec;
  if (!fs::exists(output, ec)) return;
  const std::string hint = "merge adds to an existing --output; choose another name to start anew";
  wf::PartialHeader h;
  try {
    h = wf::ReadPartialHeader(output);
  } catch (const wf::Error& e) {
    throw wf::Error(fmt::format("{} ({})", e.what(), hint));
  }
  try {
    wf::ReadExrWeights(output);
  } catch (const wf::Error&) {
    throw wf::Error(fmt::format("{}: exists but has no weight channel W to add parts to ({})", output, hint));
  }
  // Named as a part too: read it once.
  files.erase(std::remove_if(files.begin(), files.end(), [&](const std::string& f) { return fs::equivalent(f, output, ec); }),
              files.end());
  files.insert(files.begin(), output);
}

// Every part belongs to the render of the first; no two hold the same sample of a pixel.
void CheckParts(const std::vector<Part>& parts, const std::string& output, bool allowIncomplete) {
  const Part& first = parts.front();
  for (size_t i = 0; i < parts.size(); ++i) {
    const Part& p = parts[i];
    if (const auto m = wf::CompareIdentities(p.header.identity, first.header.identity))
      throw wf::Error(fmt::format("{}: a part of another render: {} is '{}' there but '{}' in {}", p.file, m->field,
                                  m->first, m->second, first.file));
    for (const wf::SampleBlock& b : p.header.record) {
      if (!b.Complete() && !allowIncomplete)
        throw wf::Error(fmt::format("{}: holds {} of the {} samples of its {} (it was stopped early): finish it with "
                                    "render --resume, or pass --allow-incomplete",
                                    p.file, b.done, b.planned, Describe(b)));
      // Two parts with the same samples of a pixel would count them twice.
      for (size_t k = 0; k < i; ++k)
        for (const wf::SampleBlock& o : parts[k].header.record)
          if (wf::BlocksOverlap(b, o)) {
            const wf::SampleBlock both{std::max(b.x0, o.x0), std::max(b.y0, o.y0), std::min(b.x1, o.x1),
                                       std::min(b.y1, o.y1), std::max(b.s0, o.s0), std::min(b.s1, o.s1), 0, 0};
            const bool out = parts[k].file == output;
            throw wf::Error(fmt::format("{} overlaps {}: both hold {}{}", p.file, parts[k].file, Describe(both),
                                        out ? " (the existing --output has them already)" : ""));
          }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Merge partial renders (render --crop / --pass, stopped renders, earlier merges) into one image, "
               "weighted by their filter weights. An existing partial --output is added to.\n"
               "Exit status: 0 merged, 1 the parts cannot be read or merged or the output not written, 2 bad usage."};
  std::vector<std::string> inputs;
  std::string output;
  bool allowGaps = false, allowIncomplete = false;
  app.add_option("parts", inputs, "partial EXRs written by render or merge")->required()->check(wf::cli::ExistingFile());
  app.add_option("--output", output, "merged EXR (a PNG preview goes beside it); if it exists, the parts are added to it")
      ->required()
      ->check(wf::cli::OutputWithExtension(".exr", "the PNG preview is written beside it"));
  app.add_flag("--allow-gaps", allowGaps, "accept pixels that no part covers (left black)");
  app.add_flag("--allow-incomplete", allowIncomplete, "accept parts that were stopped before their end");
  wf::ExrCompression compression = wf::ExrCompression::kZip;
  wf::AddExrCompressionOption(app, &compression, "the merged EXR");
  if (const std::optional<int> status = wf::cli::Parse(app, argc, argv, "merge")) return *status;
  try {
    AddExistingOutput(output, inputs);
    std::vector<Part> parts;
    for (const std::string& file : inputs) parts.push_back({file, wf::ReadPartialHeader(file)});
    CheckParts(parts, output, allowIncomplete);
    int w = 0, h = 0;
    std::sscanf(parts.front().header.identity.fullSize.c_str(), "%d %d", &w, &h);
    std::vector<wf::PartialImage> images;
    std::vector<wf::SampleBlock> record;
    for (const Part& p : parts) {
      images.push_back({wf::ReadImage(p.file), wf::ReadExrWeights(p.file), p.header.x0, p.header.y0, p.file});
      record.insert(record.end(), p.header.record.begin(), p.header.record.end());
    }
    record = wf::CoalesceBlocks(std::move(record));
    const wf::SampleCoverage coverage = wf::CoverageOf(record, w, h);
    if (coverage.uncoveredPixels && !allowGaps)
      throw wf::Error(fmt::format("{} pixels are covered by no part (--allow-gaps to accept)", coverage.uncoveredPixels));
    const wf::MergedImage merged = wf::MergePartialImages(images, 0, 0, w, h);
    // The merged image is a partial like its parts: weights and the union of their records.
    wf::PartialHeader header = parts.front().header;
    header.x0 = header.y0 = 0;
    header.x1 = w;
    header.y1 = h;
    header.record = record;
    wf::WriteExr(output, merged.image, wf::PartialHeaderAttributes(header), &merged.weights, compression);
    wf::WritePng(fs::path(output).replace_extension(".png").string(), merged.image);
    std::printf("merged %zu parts into %s (%dx%d): %s\n", parts.size(), output.c_str(), w, h,
                wf::DescribeCoverage(coverage).c_str());
  } catch (const wf::Error& e) {
    std::fprintf(stderr, "merge: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
