#pragma once
// Orthonormal frames around a normal: local z is the normal, as in Nori's shading frame.

#include <cmath>

#include "core/vec.h"

namespace wf {

/// Right-handed orthonormal basis (s, t, n) with n the given unit normal.
struct Frame {
  Vec3 s, t, n;

  /// Branchless construction (Duff et al. 2017, "Building an Orthonormal Basis, Revisited"),
  /// continuous everywhere except n.z = -1 exactly, where it stays orthonormal.
  static Frame FromNormal(Vec3 n) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float b = n.x * n.y * a;
    Frame f;
    f.n = n;
    f.s = {1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x};
    f.t = {b, sign + n.y * n.y * a, -n.y};
    return f;
  }
  /// World to local (z along n).
  Vec3 ToLocal(Vec3 v) const { return {Dot(v, s), Dot(v, t), Dot(v, n)}; }
  /// Local to world.
  Vec3 ToWorld(Vec3 v) const { return s * v.x + t * v.y + n * v.z; }
};

}  // namespace wf
