// merge: combines partial renders (render --crop / --pass) into the image one run gives.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/image.h"
#include "core/image_merge.h"
#include "tools/exr_compression_option.h"

namespace {

// A header attribute of a partial EXR written by render, or a clear error.
std::string Attribute(const std::map<std::string, std::string>& h, const std::string& file, const char* name) {
  auto it = h.find(name);
  if (it == h.end()) throw wf::Error(fmt::format("{}: not a partial render of ours (no '{}' attribute)", file, name));
  return it->second;
}

struct Range {
  int x0, y0, x1, y1;
  unsigned s0, s1;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Merge partial renders (render --crop / --pass) into one image, weighted by sample counts."};
  std::vector<std::string> inputs;
  std::string output;
  bool allowGaps = false;
  app.add_option("parts", inputs, "partial EXRs written by render --crop / --pass")->required()->check(CLI::ExistingFile);
  app.add_option("--output", output, "merged EXR (a PNG preview goes beside it)")->required();
  app.add_flag("--allow-gaps", allowGaps, "accept pixels that no part covers (left black)");
  wf::ExrCompression compression = wf::ExrCompression::kZip;
  wf::AddExrCompressionOption(app, &compression, "the merged EXR");
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<wf::PartialImage> parts;
    std::vector<Range> ranges;
    std::string scene, seed, fullSize, integrator, dialect;
    for (const std::string& file : inputs) {
      const auto h = wf::ReadExrAttributes(file);
      const std::string s = Attribute(h, file, "wf.scene"), sd = Attribute(h, file, "wf.seed");
      const std::string fs = Attribute(h, file, "wf.fullSize"), in = Attribute(h, file, "wf.integrator");
      // Parts written before the attribute existed were all the original dialect.
      const std::string di = h.count("wf.dialect") ? h.at("wf.dialect") : "nori";
      if (parts.empty()) {
        scene = s, seed = sd, fullSize = fs, integrator = in, dialect = di;
      } else if (s != scene || sd != seed || fs != fullSize || in != integrator || di != dialect) {
        throw wf::Error(fmt::format("{}: a part of another render (scene, seed, size, integrator or dialect differ from {})", file,
                                    inputs.front()));
      }
      Range r{};
      if (std::sscanf(Attribute(h, file, "wf.crop").c_str(), "%d %d %d %d", &r.x0, &r.y0, &r.x1, &r.y1) != 4 ||
          std::sscanf(Attribute(h, file, "wf.samples").c_str(), "%u %u", &r.s0, &r.s1) != 2)
        throw wf::Error(fmt::format("{}: unreadable wf.crop or wf.samples attribute", file));
      // Two parts with overlapping pixels and overlapping samples would count samples twice.
      for (size_t k = 0; k < ranges.size(); ++k) {
        const Range& o = ranges[k];
        if (r.x0 < o.x1 && o.x0 < r.x1 && r.y0 < o.y1 && o.y0 < r.y1 && r.s0 < o.s1 && o.s0 < r.s1)
          throw wf::Error(fmt::format("{}: overlaps {} in pixels and samples", file, inputs[k]));
      }
      ranges.push_back(r);
      parts.push_back({wf::ReadImage(file), wf::ReadExrWeights(file), r.x0, r.y0, file});
    }
    int w = 0, h = 0;
    std::sscanf(fullSize.c_str(), "%d %d", &w, &h);
    size_t gaps = 0;
    const wf::Image merged = wf::MergePartialImages(parts, w, h, &gaps);
    if (gaps && !allowGaps) throw wf::Error(fmt::format("{} pixels are covered by no part (--allow-gaps to accept)", gaps));
    wf::WriteExr(output, merged, {{"wf.scene", scene}, {"wf.integrator", integrator}, {"wf.seed", seed},
                                  {"wf.dialect", dialect}, {"wf.fullSize", fullSize}, {"wf.merged", std::to_string(parts.size()) + " parts"}},
                 nullptr, compression);
    wf::WritePng(std::filesystem::path(output).replace_extension(".png").string(), merged);
    std::printf("merged %zu parts into %s (%dx%d)\n", parts.size(), output.c_str(), w, h);
  } catch (const wf::Error& e) {
    std::fprintf(stderr, "merge: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
