#pragma once
// The sample record of an image: which samples of which pixels it holds, as blocks. A render
// writes one block (its crop window and sample range, and how much of it was done before a
// stop); merge writes the union of its parts' blocks. With it merge refuses parts that would
// count a sample twice, finds pixels no part covers, and merges merged images again; render
// --resume knows where to continue.
//
// A block's `done` and `planned` count samples in the render's canonical order
// (kernels/work_range.h: sample index major, then pixels row by row). A crop renders the
// samples of the pixels within the filter radius around it too, so `planned` is the samples
// of that wider window: planned / (s1 - s0) pixels per sample index.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wf {

/// Pixels [x0,x1) x [y0,y1) of the full image, sample indices [s0,s1) of each; `done` of the
/// block's `planned` samples were rendered (the first ones in canonical order).
struct SampleBlock {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  uint32_t s0 = 0, s1 = 0;
  uint64_t done = 0, planned = 0;

  bool Complete() const { return done == planned; }
  uint64_t Pixels() const { return uint64_t(x1 - x0) * uint64_t(y1 - y0); }
  /// Sample indices every pixel of the block has in full: s1 - s0 when complete, else the
  /// passes over the whole window done before the stop.
  uint32_t WholeSamples() const;
  bool operator==(const SampleBlock& o) const;
};

/// "x0 y0 x1 y1 s0 s1 done planned" per block, blocks joined by "; ".
std::string FormatSampleRecord(const std::vector<SampleBlock>& blocks);
/// Parses FormatSampleRecord's text. Returns nothing for anything else, including an empty
/// window, an empty sample range or done > planned.
std::optional<std::vector<SampleBlock>> ParseSampleRecord(const std::string& text);

/// Whether two blocks share a pixel and a sample index (by their planned ranges).
bool BlocksOverlap(const SampleBlock& a, const SampleBlock& b);

/// The same samples in fewer blocks: complete blocks are joined while two of them are exactly
/// one block (the same window with adjacent sample ranges, or the same sample range on windows
/// that share a whole edge). Incomplete blocks are kept as they are.
std::vector<SampleBlock> CoalesceBlocks(std::vector<SampleBlock> blocks);

/// How a width x height image is covered by a record.
struct SampleCoverage {
  uint64_t uncoveredPixels = 0;  ///< pixels no block covers
  uint32_t minSamples = 0;       ///< over the covered pixels: samples held in full (WholeSamples)
  uint32_t maxSamples = 0;
  uint64_t incompleteBlocks = 0;  ///< blocks stopped before their end
};
/// The coverage of the image by `blocks` (parts of blocks outside the image are ignored).
SampleCoverage CoverageOf(const std::vector<SampleBlock>& blocks, int width, int height);
/// The coverage in words, e.g. "64 samples per pixel", "16 to 64 samples per pixel, 120 pixels
/// without any", with "(1 block stopped early)" when some are incomplete.
std::string DescribeCoverage(const SampleCoverage& c);

}  // namespace wf
