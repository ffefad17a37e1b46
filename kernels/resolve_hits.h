#pragma once
// Stage: surface resolution. Turns Embree's (geomID, primID, u, v) into what shading needs:
// the hit point (recomputed from the barycentrics, more accurate than o + t d), the unit
// geometric normal (from the triangle's winding, as Nori), the unit shading normal
// (interpolated vertex normals, or the geometric one) and the point's rounding-error bound.

#include "kernels/queues.h"
#include "kernels/scene_tables.h"

namespace wf {

/// For every hit entry of q[0, q.size): overwrites orgX/Y/Z with the hit point and ngX/Y/Z
/// with the unit geometric normal, fills nsX/Y/Z and pError. Misses are left alone.
void ResolveHits(const SceneTables& tables, RayQueue* q);

}  // namespace wf
