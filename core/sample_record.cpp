#include "core/sample_record.h"

#include <algorithm>
#include <climits>
#include <sstream>

#include <fmt/format.h>

namespace wf {

uint32_t SampleBlock::WholeSamples() const {
  if (Complete()) return s1 - s0;
  const uint64_t perIndex = planned / uint64_t(s1 - s0);  // the rendered window's pixels
  return perIndex ? uint32_t(done / perIndex) : 0;
}

bool SampleBlock::operator==(const SampleBlock& o) const {
  return x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1 && s0 == o.s0 && s1 == o.s1 && done == o.done &&
         planned == o.planned;
}

std::string FormatSampleRecord(const std::vector<SampleBlock>& blocks) {
  std::string out;
  for (const SampleBlock& b : blocks) {
    if (!out.empty()) out += "; ";
    out += fmt::format("{} {} {} {} {} {} {} {}", b.x0, b.y0, b.x1, b.y1, b.s0, b.s1, b.done, b.planned);
  }
  return out;
}

std::optional<std::vector<SampleBlock>> ParseSampleRecord(const std::string& text) {
  std::vector<SampleBlock> blocks;
  for (size_t begin = 0; begin <= text.size();) {
    // Items between "; " separators; an empty one (a trailing ';') is damage.
    const size_t end = std::min(text.find(';', begin), text.size());
    const std::string item = text.substr(begin, end - begin);
    begin = end + 1;
    // Signed and wide first: a stream reads "-1" into an unsigned as a huge number.
    std::istringstream in(item);
    long long v[8];
    std::string tail;
    if (!(in >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> v[6] >> v[7]) || (in >> tail)) return {};
    constexpr long long kInt = 1ll << 31, kU32 = 1ll << 32;
    for (int i = 0; i < 8; ++i)
      if (v[i] < 0 || v[i] >= (i < 4 ? kInt : i < 6 ? kU32 : LLONG_MAX)) return {};
    SampleBlock b{int(v[0]), int(v[1]), int(v[2]), int(v[3]), uint32_t(v[4]), uint32_t(v[5]), uint64_t(v[6]), uint64_t(v[7])};
    if (b.x0 >= b.x1 || b.y0 >= b.y1 || b.s0 >= b.s1 || b.done > b.planned) return {};
    blocks.push_back(b);
  }
  if (blocks.empty()) return {};
  return blocks;
}

bool BlocksOverlap(const SampleBlock& a, const SampleBlock& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1 && a.s0 < b.s1 && b.s0 < a.s1;
}

namespace {

// The one block covering exactly a and b (both complete), if there is one.
std::optional<SampleBlock> Join(const SampleBlock& a, const SampleBlock& b) {
  const bool sameWindow = a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1;
  const bool sameSamples = a.s0 == b.s0 && a.s1 == b.s1;
  SampleBlock j = a;
  j.done = j.planned = a.planned + b.planned;
  if (sameWindow && (a.s1 == b.s0 || b.s1 == a.s0)) {
    j.s0 = std::min(a.s0, b.s0);
    j.s1 = std::max(a.s1, b.s1);
    return j;
  }
  if (!sameSamples) return {};
  if (a.y0 == b.y0 && a.y1 == b.y1 && (a.x1 == b.x0 || b.x1 == a.x0)) {  // side by side
    j.x0 = std::min(a.x0, b.x0);
    j.x1 = std::max(a.x1, b.x1);
    return j;
  }
  if (a.x0 == b.x0 && a.x1 == b.x1 && (a.y1 == b.y0 || b.y1 == a.y0)) {  // one above the other
    j.y0 = std::min(a.y0, b.y0);
    j.y1 = std::max(a.y1, b.y1);
    return j;
  }
  return {};
}

}  // namespace

std::vector<SampleBlock> CoalesceBlocks(std::vector<SampleBlock> blocks) {
  // Pairwise joins until none applies: records hold a few hundred blocks at most.
  bool joined = true;
  while (joined) {
    joined = false;
    for (size_t i = 0; i < blocks.size() && !joined; ++i)
      for (size_t k = i + 1; k < blocks.size() && !joined; ++k) {
        if (!blocks[i].Complete() || !blocks[k].Complete()) continue;
        if (const std::optional<SampleBlock> j = Join(blocks[i], blocks[k])) {
          blocks[i] = *j;
          blocks.erase(blocks.begin() + std::ptrdiff_t(k));
          joined = true;
        }
      }
  }
  return blocks;
}

SampleCoverage CoverageOf(const std::vector<SampleBlock>& blocks, int width, int height) {
  SampleCoverage c;
  if (width <= 0 || height <= 0) return c;
  // Per pixel: whether a block covers it, and the samples it holds in full.
  std::vector<uint32_t> samples(size_t(width) * size_t(height), 0);
  std::vector<uint8_t> covered(samples.size(), 0);
  for (const SampleBlock& b : blocks) {
    c.incompleteBlocks += b.Complete() ? 0 : 1;
    const uint32_t n = b.WholeSamples();
    for (int y = std::max(0, b.y0); y < std::min(height, b.y1); ++y)
      for (int x = std::max(0, b.x0); x < std::min(width, b.x1); ++x) {
        const size_t i = size_t(y) * size_t(width) + size_t(x);
        samples[i] += n;
        covered[i] = 1;
      }
  }
  bool first = true;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (!covered[i]) {
      ++c.uncoveredPixels;
      continue;
    }
    c.minSamples = first ? samples[i] : std::min(c.minSamples, samples[i]);
    c.maxSamples = first ? samples[i] : std::max(c.maxSamples, samples[i]);
    first = false;
  }
  return c;
}

std::string DescribeCoverage(const SampleCoverage& c) {
  std::string s = c.minSamples == c.maxSamples ? fmt::format("{} samples per pixel", c.minSamples)
                                               : fmt::format("{} to {} samples per pixel", c.minSamples, c.maxSamples);
  if (c.uncoveredPixels) s += fmt::format(", {} pixels without any", c.uncoveredPixels);
  if (c.incompleteBlocks)
    s += fmt::format(" ({} block{} stopped early)", c.incompleteBlocks, c.incompleteBlocks == 1 ? "" : "s");
  return s;
}

}  // namespace wf
