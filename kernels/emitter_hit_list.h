#pragma once
// The hits on emitters among queue entries, listed on SIMD lanes (the first pass of
// emitter-hits): after a bounce, which hits land on a light is a coin toss to the branch
// predictor, and a scalar pass without branches still walked each hit's mesh record.

#include <cstddef>
#include <cstdint>

#include "kernels/queues.h"
#include "kernels/scene_tables.h"

namespace wf {

/// Writes the entries i in [begin, end) of q that hit a mesh with an emitter, ascending, to
/// out (room for end - begin); returns their count.
size_t ListEmitterHits(const SceneTables& t, const RayQueue& q, size_t begin, size_t end, uint32_t* out);

}  // namespace wf
