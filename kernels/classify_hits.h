#pragma once
// Stage: sorts the hit entries of a RayQueue by BSDF type into index lists, so each BSDF kernel
// runs over lanes of one type only, with no per-lane branching on the material.

#include <array>

#include "kernels/path_mode.h"
#include "kernels/queues.h"
#include "kernels/scene_tables.h"

namespace wf {

/// Entry indices of q per BSDF type, in entry order. Where a type has at least half of a
/// vector's N entries, the list holds a dense block instead: the vector's N positions, the
/// other types' lanes flagged kEntryNotLive, starting a vector of the list (the entries
/// before it padded by repeating the last). The BSDF kernel then loads and stores the block
/// as one run, masked, instead of permuting or gathering lanes around the other types' hits.
struct BsdfQueues {
  std::array<Column<uint32_t>, kBsdfTypeCount> entries;
  std::array<size_t, kBsdfTypeCount> size{};
  void Reserve(size_t capacity) {
    for (auto& c : entries) c.Reserve(capacity);
  }
};

/// Fills `out` for the types marked in `present` (others stay empty), in one SIMD pass on the
/// calling thread. Vertices with no
/// bounces left (PathMode::maxDepth) are left out: they only emit.
void ClassifyHits(const SceneTables& tables, const RayQueue& q,
                  const std::array<bool, kBsdfTypeCount>& present, const PathMode& mode, BsdfQueues* out);

}  // namespace wf
