// The three ways a vector of queue entries reaches a column (kernels/entry_access-inl.h): a
// run, a two-vector window (AVX-512) and a gather with scalar stores. Each entry list is read
// and written back through EntryAccess, and must change exactly its entries, whatever the mode;
// so must classify-hits' lists with their dense blocks, on every target.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "tests/entry_access_test.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "kernels/entry_access-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {

// col[e] = 2 col[e] + 1 for the float column and ucol[e] += 7 for the integer one, at every
// live entry of the vectors holding entries [0, n) of the padded list; counts the vectors of
// each mode.
void RoundTripImpl(const uint32_t* entries, size_t n, size_t capacity, float* col, uint32_t* ucol,
                   size_t* modes) {
  const hn::ScalableTag<float> d;
  const hn::RebindToSigned<decltype(d)> di;
  const hn::RebindToUnsigned<decltype(d)> du;
  for (size_t j = 0; j < n; j += hn::Lanes(d)) {
    const EntryAccess<decltype(di)> a(di, entries, j, capacity);
    ++modes[size_t(a.mode)];
    Put(d, a, hn::Add(hn::Mul(Fetch(d, a, col), hn::Set(d, 2.0f)), hn::Set(d, 1.0f)), col);
    Put(du, a, hn::Add(Fetch(du, a, ucol), hn::Set(du, 7u)), ucol);
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace wf
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

#include "core/soa.h"
#include "hwy/targets.h"
#include "kernels/classify_hits.h"
#include "kernels/intersect.h"

namespace wf {
HWY_EXPORT(RoundTripImpl);
namespace {

TEST(EntryAccessTest, ReadsAndWritesExactlyTheEntriesInEveryMode) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  size_t modes[3] = {0, 0, 0};
  for (float density : {1.0f, 0.97f, 0.9f, 0.6f, 0.3f, 0.05f}) {
    for (size_t size : {size_t(16), size_t(100), size_t(1000), size_t(4099)}) {
      const size_t capacity = RoundUpToLanes(size);
      std::vector<uint32_t> entries;
      for (uint32_t e = 0; e < size; ++e)
        if (u(rng) < density) entries.push_back(e);
      if (entries.empty()) entries.push_back(uint32_t(size - 1));
      const size_t m = entries.size(), padded = RoundUpToLanes(m);
      while (entries.size() < padded) entries.push_back(entries[m - 1]);  // the kernels' padding
      std::vector<float> col(capacity), want(capacity);
      std::vector<uint32_t> ucol(capacity), uwant(capacity);
      for (size_t i = 0; i < capacity; ++i) {
        col[i] = want[i] = float(i) * 0.25f - 3.0f;
        ucol[i] = uwant[i] = uint32_t(rng());
      }
      for (size_t k = 0; k < m; ++k) {
        want[entries[k]] = 2.0f * want[entries[k]] + 1.0f;
        uwant[entries[k]] += 7u;
      }
      HWY_DYNAMIC_DISPATCH(RoundTripImpl)(entries.data(), m, capacity, col.data(), ucol.data(), modes);
      EXPECT_EQ(col, want) << "density " << density << " size " << size;
      EXPECT_EQ(ucol, uwant) << "density " << density << " size " << size;
    }
  }
  EXPECT_GT(modes[0], 0u);  // runs
  EXPECT_GT(modes[2], 0u);  // gathers
  if (hwy::SupportedTargets() & HWY_AVX3) {
    EXPECT_GT(modes[1], 0u);  // windows, where AVX-512 runs
  }
}

// Classify-hits' lists (kernels/classify_hits.h) on a queue where one type fills regions and
// the others are scattered: the live entries of each list are exactly that type's hits with
// bounces left, in order; dense blocks appear (on targets wider than one lane) and are runs;
// and a round trip through EntryAccess, padded as the BSDF kernels pad their chunks and
// walking only the vectors of the list's own entries, changes exactly those entries, on every
// target (the padding to 16 lanes spans two vectors where a target has 8).
TEST(EntryAccessTest, ClassifiedListsTouchExactlyTheirTypesEntries) {
  std::mt19937 rng(11);
  SceneTables t;
  // Meshes 0-3: diffuse, microfacet, dielectric, diffuse.
  t.meshBsdfType = {uint32_t(BsdfType::kDiffuse), uint32_t(BsdfType::kMicrofacet), uint32_t(BsdfType::kDielectric),
                    uint32_t(BsdfType::kDiffuse)};
  std::array<bool, kBsdfTypeCount> present{};
  for (uint32_t type : t.meshBsdfType) present[type] = true;
  PathMode mode;
  mode.maxDepth = 5;
  for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    SCOPED_TRACE(hwy::TargetName(target));
    for (size_t size : {size_t(37), size_t(1000), size_t(4099)}) {
      RayQueue q;
      q.Reserve(size);
      q.size = size;
      for (size_t i = 0; i < q.Capacity(); ++i) {
        // Regions of mostly mesh 0, regions of mixed hits, some misses and exhausted paths;
        // past `size`, garbage that must never be read as entries.
        const bool region = (i / 50) % 2 == 0;
        const uint32_t r = uint32_t(rng() % 10);
        q.geomId[i] = i >= size ? 0xdeadbeefu : r == 9 ? RayTracer::kInvalidId : region && r < 7 ? 0u : r % 4;
        q.depth[i] = i < size && rng() % 20 == 0 ? 5u : 1u;
      }
      BsdfQueues out;
      out.Reserve(q.Capacity());
      ClassifyHits(t, q, present, mode, &out);
      size_t flagged = 0;
      for (int k = 0; k < kBsdfTypeCount; ++k) {
        SCOPED_TRACE(k);
        std::vector<uint32_t> want;
        for (uint32_t i = 0; i < size; ++i)
          if (q.geomId[i] != RayTracer::kInvalidId && q.depth[i] < 5u && t.meshBsdfType[q.geomId[i]] == uint32_t(k))
            want.push_back(i);
        const size_t m = out.size[size_t(k)];
        std::vector<uint32_t> entries(out.entries[size_t(k)].data(), out.entries[size_t(k)].data() + m), live;
        for (uint32_t e : entries) {
          if (e & kEntryNotLive) ++flagged;
          else if (live.empty() || live.back() != e) live.push_back(e);
        }
        EXPECT_EQ(live, want);
        if (m == 0) continue;
        // The round trip, as RunBsdfKernel: 16-lane padding by the last entry, vectors of [0, m).
        const size_t padded = RoundUpToLanes(m), capacity = q.Capacity();
        while (entries.size() < padded) entries.push_back(entries[m - 1]);
        std::vector<float> col(capacity), wantCol(capacity);
        std::vector<uint32_t> ucol(capacity), uwant(capacity);
        for (size_t i = 0; i < capacity; ++i) {
          col[i] = wantCol[i] = float(i) * 0.5f + 1.0f;
          ucol[i] = uwant[i] = uint32_t(rng());
        }
        for (uint32_t e : want) {
          wantCol[e] = 2.0f * wantCol[e] + 1.0f;
          uwant[e] += 7u;
        }
        size_t modes[3] = {0, 0, 0};
        HWY_DYNAMIC_DISPATCH(RoundTripImpl)(entries.data(), m, capacity, col.data(), ucol.data(), modes);
        EXPECT_EQ(col, wantCol) << "size " << size;
        EXPECT_EQ(ucol, uwant) << "size " << size;
      }
      if (target != HWY_SCALAR && target != HWY_EMU128 && size > 100) {
        EXPECT_GT(flagged, 0u) << "no dense block";
      }
    }
  }
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace
}  // namespace wf
#endif  // HWY_ONCE
