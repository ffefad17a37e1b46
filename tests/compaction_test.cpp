// Stable compaction: order kept, identical for any thread count.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <vector>

#include "core/compaction.h"

namespace wf {
namespace {

std::vector<size_t> Compact(size_t n, int threads, size_t chunk) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  std::vector<size_t> out(n, ~size_t(0));
  const size_t kept = CompactStable(
      n, [](size_t i) { return (i * 2654435761u) % 7 < 3; }, [&](size_t i, size_t j) { out[j] = i; }, chunk);
  out.resize(kept);
  return out;
}

TEST(Compaction, KeepsOrderAndIsThreadIndependent) {
  for (size_t n : {0u, 1u, 15u, 1024u, 100003u}) {
    const auto a = Compact(n, 1, 1024);
    for (size_t k = 1; k < a.size(); ++k) EXPECT_LT(a[k - 1], a[k]);
    size_t expected = 0;
    for (size_t i = 0; i < n; ++i) expected += (i * 2654435761u) % 7 < 3;
    EXPECT_EQ(a.size(), expected);
    EXPECT_EQ(a, Compact(n, 2, 1024));
    EXPECT_EQ(a, Compact(n, 2, 64));
  }
}

}  // namespace
}  // namespace wf
