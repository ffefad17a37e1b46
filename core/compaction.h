#pragma once
// Stable, deterministic stream compaction: entries that pass `keep` are written in their
// original order. Work is cut into fixed chunks (independent of the thread count): count per
// chunk, exclusive scan, then each chunk writes its survivors from its own offset, so the
// output is identical for any number of threads and needs no atomics.

#include <cstddef>
#include <vector>

#include "core/parallel.h"

namespace wf {

/// For i in [0, n) with keep(i), calls emit(i, j) with j = number of kept entries before i.
/// Returns the number kept. keep must be cheap and pure (it runs twice per entry).
template <class Keep, class Emit>
size_t CompactStable(size_t n, const Keep& keep, const Emit& emit, size_t chunk = kChunkSize) {
  if (n == 0) return 0;
  const size_t chunks = (n + chunk - 1) / chunk;
  std::vector<size_t> offset(chunks + 1, 0);
  ParallelChunks(n, chunk, [&](size_t b, size_t e) {
    size_t c = 0;
    for (size_t i = b; i < e; ++i) c += keep(i) ? 1 : 0;
    offset[b / chunk + 1] = c;
  });
  for (size_t c = 0; c < chunks; ++c) offset[c + 1] += offset[c];
  ParallelChunks(n, chunk, [&](size_t b, size_t e) {
    size_t j = offset[b / chunk];
    for (size_t i = b; i < e; ++i)
      if (keep(i)) emit(i, j++);
  });
  return offset[chunks];
}

}  // namespace wf
