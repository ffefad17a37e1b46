// The three ways a vector of queue entries reaches a column (kernels/entry_access-inl.h): a
// run, a two-vector window (AVX-512) and a gather with scalar stores. Each entry list is read
// and written back through EntryAccess, and must change exactly its entries, whatever the mode.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "tests/entry_access_test.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "kernels/entry_access-inl.h"

HWY_BEFORE_NAMESPACE();
namespace wf {
namespace HWY_NAMESPACE {

// col[e] = 2 col[e] + 1 for the float column and ucol[e] += 7 for the integer one, at every
// entry of the padded list; counts the vectors of each mode.
void RoundTripImpl(const uint32_t* entries, size_t padded, size_t capacity, float* col, uint32_t* ucol,
                   size_t* modes) {
  const hn::ScalableTag<float> d;
  const hn::RebindToSigned<decltype(d)> di;
  const hn::RebindToUnsigned<decltype(d)> du;
  for (size_t j = 0; j < padded; j += hn::Lanes(d)) {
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

#include <random>
#include <vector>

#include "core/soa.h"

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
      HWY_DYNAMIC_DISPATCH(RoundTripImpl)(entries.data(), padded, capacity, col.data(), ucol.data(), modes);
      EXPECT_EQ(col, want) << "density " << density << " size " << size;
      EXPECT_EQ(ucol, uwant) << "density " << density << " size " << size;
    }
  }
  EXPECT_GT(modes[0], 0u);  // runs
  EXPECT_GT(modes[2], 0u);  // gathers
  if (hwy::SupportedTargets() & HWY_AVX3) EXPECT_GT(modes[1], 0u);  // windows, where AVX-512 runs
}

}  // namespace
}  // namespace wf
#endif  // HWY_ONCE
