#pragma once
// Stage: surface resolution. Turns Embree's (geomID, primID, u, v) into what shading needs:
// the hit point (recomputed from the barycentrics, more accurate than o + t d), the unit
// geometric normal (from the triangle's winding, as Nori), the unit shading normal
// (interpolated vertex normals, or the geometric one) and the point's rounding-error bound.
// On SIMD lanes: each hit's triangle read from the triangle records (on AVX-512 sixteen records
// loaded whole and transposed; elsewhere one lane at a time), then points, normals and error
// bounds on whole vectors in the scalar formulas' operations and order (kernels/ray_offset.h,
// core/vec.h), so the results are the same bit for bit. Entries of geometries that are not
// triangle meshes (analytic spheres: their own stage) are left alone.

#include "kernels/queues.h"
#include "kernels/scene_tables.h"

namespace wf {

/// For every hit entry of q[0, q.size): overwrites orgX/Y/Z with the hit point and ngX/Y/Z
/// with the unit geometric normal, fills nsX/Y/Z and pError. Misses are left alone.
void ResolveHits(const SceneTables& tables, RayQueue* q);

}  // namespace wf
