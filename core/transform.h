#pragma once
// Affine transforms as 4x4 matrices (row-major, column vectors), built the way Nori's XML
// transform ops build them: each op left-multiplies the transform accumulated so far.

#include <array>

#include "core/vec.h"

namespace wf {

/// A 4x4 matrix with its inverse, applied to points (w = 1), vectors (w = 0) and normals
/// (inverse transpose). Row-major: m[row][col].
class Transform {
 public:
  using Matrix = std::array<std::array<double, 4>, 4>;

  /// The identity.
  Transform();
  /// From a matrix; the inverse is computed (a singular matrix gives a non-finite inverse:
  /// check `IsInvertible`).
  explicit Transform(const Matrix& m);

  static Transform Translate(Vec3 t);
  static Transform Scale(Vec3 s);
  /// Rotation by `angleDegrees` around `axis` (normalised here), right-handed.
  static Transform Rotate(float angleDegrees, Vec3 axis);
  /// Nori's lookat: columns (left, up', dir, origin), left = normalize(up x dir).
  static Transform LookAt(Vec3 origin, Vec3 target, Vec3 up);

  /// this * other: apply `other` first, then this.
  Transform operator*(const Transform& other) const;
  Transform Inverse() const;
  bool IsInvertible() const;

  Vec3 ApplyPoint(Vec3 p) const;
  Vec3 ApplyVector(Vec3 v) const;
  /// Normals transform with the inverse transpose; the result is not normalised.
  Vec3 ApplyNormal(Vec3 n) const;

  const Matrix& matrix() const { return m_; }
  const Matrix& inverseMatrix() const { return inv_; }

 private:
  Transform(const Matrix& m, const Matrix& inv) : m_(m), inv_(inv) {}
  Matrix m_;
  Matrix inv_;
};

}  // namespace wf
