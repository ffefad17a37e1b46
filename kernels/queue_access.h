#pragma once
// Reading and writing one entry's vectors in SoA columns, for kernels that work per entry.

#include "core/vec.h"
#include "kernels/queues.h"

namespace wf {

inline Vec3 HitPoint(const RayQueue& q, size_t i) { return {q.orgX[i], q.orgY[i], q.orgZ[i]}; }
inline Vec3 RayDirection(const RayQueue& q, size_t i) { return {q.dirX[i], q.dirY[i], q.dirZ[i]}; }
inline Vec3 GeometricNormal(const RayQueue& q, size_t i) { return {q.ngX[i], q.ngY[i], q.ngZ[i]}; }
inline Vec3 ShadingNormal(const RayQueue& q, size_t i) { return {q.nsX[i], q.nsY[i], q.nsZ[i]}; }

inline Vec3 ShadowDirection(const ShadowQueue& s, size_t j) { return {s.dirX[j], s.dirY[j], s.dirZ[j]}; }

/// Writes shadow ray j: origin, unit direction, [tnear, tfar], the sample it serves and the
/// contribution it adds when unoccluded.
inline void PutShadowRay(ShadowQueue& s, size_t j, Vec3 o, Vec3 d, float tnear, float tfar,
                         uint32_t slot, Color3 c) {
  s.orgX[j] = o.x;
  s.orgY[j] = o.y;
  s.orgZ[j] = o.z;
  s.dirX[j] = d.x;
  s.dirY[j] = d.y;
  s.dirZ[j] = d.z;
  s.tnear[j] = tnear;
  s.tfar[j] = tfar;
  s.slot[j] = slot;
  s.contribR[j] = c.r;
  s.contribG[j] = c.g;
  s.contribB[j] = c.b;
}

}  // namespace wf
