#pragma once
// Stage: sorts the hit entries of a RayQueue by BSDF type into index lists, so each BSDF kernel
// runs over lanes of one type only, with no per-lane branching on the material.

#include <array>

#include "kernels/path_mode.h"
#include "kernels/queues.h"
#include "kernels/scene_tables.h"

namespace wf {

/// Entry indices of q per BSDF type, in entry order.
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
