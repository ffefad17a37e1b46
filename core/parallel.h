#pragma once
// Deterministic parallel loops: work is cut into chunks of a fixed size that does not depend on
// the thread count, so any per-chunk result (counts, compaction offsets) is the same for 1 or N
// threads.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstddef>

namespace wf {

/// Default chunk of queue entries one task handles: large enough to amortise the task, small
/// enough to keep both cores busy on a small queue.
inline constexpr size_t kChunkSize = 1024;

namespace detail {
inline thread_local int gSerialDepth = 0;
}  // namespace detail

/// While one is alive on a thread, ParallelChunks on that thread runs its chunks inline, in
/// order. The scheduler runs each stream of paths on one thread inside one: the stream's
/// queues stay in that core's cache, no task is spawned per stage, and no other stream can be
/// stolen onto the thread while it waits (TBB does that inside nested parallel loops).
class SerialRegion {
 public:
  SerialRegion() { ++detail::gSerialDepth; }
  ~SerialRegion() { --detail::gSerialDepth; }
  SerialRegion(const SerialRegion&) = delete;
  SerialRegion& operator=(const SerialRegion&) = delete;
};

/// Calls body(begin, end) for consecutive chunks [begin, end) of [0, n) of size `chunk`
/// (the last may be shorter), in parallel (inline inside a SerialRegion). Chunk boundaries are
/// a function of n and chunk only.
template <class Body>
void ParallelChunks(size_t n, size_t chunk, const Body& body) {
  if (n == 0) return;
  if (detail::gSerialDepth > 0) {
    for (size_t b = 0; b < n; b += chunk) body(b, b + chunk < n ? b + chunk : n);
    return;
  }
  const size_t chunks = (n + chunk - 1) / chunk;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, chunks, 1),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t c = r.begin(); c != r.end(); ++c) {
                        const size_t b = c * chunk;
                        body(b, b + chunk < n ? b + chunk : n);
                      }
                    },
                    tbb::simple_partitioner());
}

}  // namespace wf
