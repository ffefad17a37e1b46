// Sample records of partial renders: the header text round trips and rejects damage, overlaps
// are found exactly, coalescing joins only blocks that are one block, coverage counts right.
#include <gtest/gtest.h>

#include "core/sample_record.h"

namespace wf {
namespace {

TEST(SampleRecord, FormatsAndParsesBack) {
  const std::vector<SampleBlock> blocks = {{0, 0, 36, 28, 0, 8, 9000, 9000}, {4, 5, 10, 12, 8, 16, 17, 800}};
  EXPECT_EQ(FormatSampleRecord(blocks), "0 0 36 28 0 8 9000 9000; 4 5 10 12 8 16 17 800");
  const auto back = ParseSampleRecord(FormatSampleRecord(blocks));
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, blocks);
}

TEST(SampleRecord, RejectsDamagedText) {
  for (const char* bad : {"", "0 0 36 28 0 8 9", "0 0 36 28 0 8 9 9 9", "0 0 0 28 0 8 1 1", "0 0 36 28 8 8 1 1",
                          "0 0 36 28 0 8 10 9", "-1 0 36 28 0 8 1 1", "0 0 36 28 -1 8 1 1", "0 0 36 28 0 4294967296 1 1",
                          "0 0 36 28 0 8 1 x", "0 0 36 28 0 8 1 1;"})
    EXPECT_FALSE(ParseSampleRecord(bad)) << bad;
}

TEST(SampleRecord, OverlapNeedsSharedPixelsAndSamples) {
  const SampleBlock a{0, 0, 10, 10, 0, 4, 1, 1};
  EXPECT_TRUE(BlocksOverlap(a, {9, 9, 12, 12, 3, 5, 1, 1}));
  EXPECT_FALSE(BlocksOverlap(a, {10, 0, 20, 10, 0, 4, 1, 1}));  // side by side
  EXPECT_FALSE(BlocksOverlap(a, {0, 0, 10, 10, 4, 8, 1, 1}));   // later samples
  EXPECT_FALSE(BlocksOverlap(a, {0, 10, 10, 20, 0, 4, 1, 1}));  // below
}

TEST(SampleRecord, CoalescesPassesAndTilesButNotIncompleteOrRagged) {
  // Four passes of two tiles, in any order: one block of the whole image and all samples.
  std::vector<SampleBlock> parts;
  for (uint32_t s : {3u, 0u, 2u, 1u})
    for (int x : {16, 0}) parts.push_back({x, 0, x + 16, 8, s, s + 1, 100, 100});
  const std::vector<SampleBlock> joined = CoalesceBlocks(parts);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0].x0, 0);
  EXPECT_EQ(joined[0].x1, 32);
  EXPECT_EQ(joined[0].s0, 0u);
  EXPECT_EQ(joined[0].s1, 4u);
  EXPECT_TRUE(joined[0].Complete());
  // An incomplete block stays apart; tiles of different heights are not one block.
  EXPECT_EQ(CoalesceBlocks({{0, 0, 8, 8, 0, 1, 5, 10}, {0, 0, 8, 8, 1, 2, 10, 10}}).size(), 2u);
  EXPECT_EQ(CoalesceBlocks({{0, 0, 8, 8, 0, 1, 1, 1}, {8, 0, 16, 4, 0, 1, 1, 1}}).size(), 2u);
}

TEST(SampleRecord, CoverageCountsSamplesAndGaps) {
  // Left half 8 samples, right half 4, two pixels of the right column uncovered.
  const std::vector<SampleBlock> blocks = {{0, 0, 5, 4, 0, 8, 1, 1}, {5, 0, 10, 4, 0, 4, 1, 1}, {5, 0, 9, 4, 4, 8, 1, 1}};
  SampleCoverage c = CoverageOf(blocks, 10, 4);
  EXPECT_EQ(c.uncoveredPixels, 0u);
  EXPECT_EQ(c.minSamples, 4u);
  EXPECT_EQ(c.maxSamples, 8u);
  EXPECT_EQ(DescribeCoverage(c), "4 to 8 samples per pixel");
  c = CoverageOf({{0, 0, 10, 3, 0, 8, 1, 1}}, 10, 4);
  EXPECT_EQ(c.uncoveredPixels, 10u);
  EXPECT_EQ(DescribeCoverage(c), "8 samples per pixel, 10 pixels without any");
  // Stopped after 2.5 passes of a 10x4 window (100 of 320 samples): 2 whole samples per pixel.
  c = CoverageOf({{0, 0, 10, 4, 0, 8, 100, 320}}, 10, 4);
  EXPECT_EQ(c.minSamples, 2u);
  EXPECT_EQ(DescribeCoverage(c), "2 samples per pixel (1 block stopped early)");
}

}  // namespace
}  // namespace wf
