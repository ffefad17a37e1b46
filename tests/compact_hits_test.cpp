// compact-hits moves what the rest of the bounce reads and nothing else: the hits' entries
// keep their order in every moved column, and the path columns the integrator does not read
// (PathColumns, from the plan) stay where they were. The plan reads eta only where the scene
// refracts and roulette plays, the previous vertex only where emission is weighted by it.
#include <gtest/gtest.h>

#include <vector>

#include "kernels/compact_hits.h"
#include "kernels/intersect.h"
#include "kernels/plan.h"

namespace wf {
namespace {

constexpr size_t kEntries = 77;  // a partial last vector

bool Hit(size_t i) { return (i * 2654435761u) % 5 < 3; }

// Entry i's value in column c: distinct per column and entry.
uint32_t Value(size_t c, size_t i) { return uint32_t(c * 1000 + i); }

#define WF_MOVED_COLUMNS(X) \
  X(dirX) X(dirY) X(dirZ) X(tfar) X(u) X(v) X(primId) X(slot) X(pixel) X(sample) X(depth) X(betaR) X(betaG) X(betaB)
#define WF_OPTIONAL_COLUMNS(X) X(eta) X(prevPdf) X(prevFlags)

template <typename T>
uint32_t* Bits(Column<T>& c) {
  return reinterpret_cast<uint32_t*>(c.data());
}

void Fill(RayQueue* q) {
  q->Reserve(kEntries);
  size_t c = 0;
#define WF_FILL(name) \
  for (size_t i = 0; i < kEntries; ++i) Bits(q->name)[i] = Value(c, i); \
  ++c;
  WF_MOVED_COLUMNS(WF_FILL)
  WF_OPTIONAL_COLUMNS(WF_FILL)
#undef WF_FILL
  for (size_t i = 0; i < kEntries; ++i) q->geomId[i] = Hit(i) ? 0u : RayTracer::kInvalidId;
  q->size = q->live = kEntries;
}

// Column c after compaction: the hits' values in order, or (unmoved) the values as they were.
void ExpectColumn(const uint32_t* column, size_t c, bool moved, const char* name) {
  size_t j = 0;
  for (size_t i = 0; i < kEntries; ++i) {
    if (!Hit(i)) continue;
    EXPECT_EQ(column[j], Value(c, moved ? i : j)) << name << " at " << j;
    ++j;
  }
}

void ExpectCompacted(const PathColumns& read) {
  RayQueue q;
  Fill(&q);
  CompactHits(&q, read);
  size_t hits = 0;
  for (size_t i = 0; i < kEntries; ++i) hits += Hit(i);
  ASSERT_EQ(q.size, hits);
  EXPECT_EQ(q.live, hits);
  for (size_t j = 0; j < hits; ++j) EXPECT_EQ(q.geomId[j], 0u);
  size_t c = 0;
#define WF_EXPECT_MOVED(name) ExpectColumn(Bits(q.name), c++, true, #name);
  WF_MOVED_COLUMNS(WF_EXPECT_MOVED)
#undef WF_EXPECT_MOVED
  ExpectColumn(Bits(q.eta), c++, read.eta, "eta");
  ExpectColumn(Bits(q.prevPdf), c++, read.prevPdf, "prevPdf");
  ExpectColumn(Bits(q.prevFlags), c++, read.prevFlags, "prevFlags");
}

TEST(CompactHitsTest, MovesTheColumnsReadAndLeavesTheOthers) {
  ExpectCompacted(PathColumns());  // the default: every column
  ExpectCompacted(PathColumns{false, false, false});
  ExpectCompacted(PathColumns{true, false, true});
  ExpectCompacted(PathColumns{false, true, false});
}

PathColumns ColumnsOf(const std::string& integrator, bool refracts, bool roulette = true) {
  IntegratorDesc in;
  in.type = integrator;
  in.russianRoulette = roulette;
  SceneFeatures f;
  f.hasAreaEmitters = true;
  f.hasBsdf[size_t(BsdfType::kDiffuse)] = true;
  if (refracts) f.hasBsdf[size_t(BsdfType::kRoughDielectric)] = true;
  return ReadColumns(MakePlan(in, f).mode);
}

TEST(CompactHitsTest, ThePlanReadsTheColumnsItsWeightsNeed) {
  const PathColumns mats = ColumnsOf("path_mats", false), ems = ColumnsOf("path_ems", false),
                    mis = ColumnsOf("path_mis", false);
  EXPECT_FALSE(mats.eta || mats.prevPdf || mats.prevFlags);
  EXPECT_TRUE(!ems.eta && !ems.prevPdf && ems.prevFlags);
  EXPECT_TRUE(!mis.eta && mis.prevPdf && mis.prevFlags);
  EXPECT_TRUE(ColumnsOf("path_mats", true).eta);
  EXPECT_FALSE(ColumnsOf("path_mats", true, false).eta) << "eta read without russian roulette";
  EXPECT_FALSE(ColumnsOf("whitted", true).eta) << "whitted plays no roulette";
  // A dielectric refracts too.
  IntegratorDesc in;
  in.type = "path_mis";
  SceneFeatures f;
  f.hasBsdf[size_t(BsdfType::kDielectric)] = true;
  EXPECT_TRUE(ReadColumns(MakePlan(in, f).mode).eta);
}

}  // namespace
}  // namespace wf
