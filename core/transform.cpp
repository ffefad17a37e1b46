#include "core/transform.h"

#include <cmath>
#include <limits>

namespace wf {
namespace {

Transform::Matrix Identity() {
  Transform::Matrix m{};
  for (int i = 0; i < 4; ++i) m[i][i] = 1.0;
  return m;
}

Transform::Matrix Multiply(const Transform::Matrix& a, const Transform::Matrix& b) {
  Transform::Matrix r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[i][k] * b[k][j];
      r[i][j] = s;
    }
  return r;
}

// Gauss-Jordan elimination with partial pivoting, in double so that the chains of
// scale/translate/lookat in scene files invert without visible error.
Transform::Matrix Invert(const Transform::Matrix& m) {
  double a[4][8];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      a[i][j] = m[i][j];
      a[i][j + 4] = (i == j) ? 1.0 : 0.0;
    }
  for (int col = 0; col < 4; ++col) {
    int pivot = col;
    for (int r = col + 1; r < 4; ++r)
      if (std::fabs(a[r][col]) > std::fabs(a[pivot][col])) pivot = r;
    if (std::fabs(a[pivot][col]) < 1e-300) {
      Transform::Matrix bad{};
      for (auto& row : bad) row.fill(std::numeric_limits<double>::quiet_NaN());
      return bad;
    }
    if (pivot != col)
      for (int j = 0; j < 8; ++j) std::swap(a[pivot][j], a[col][j]);
    const double inv = 1.0 / a[col][col];
    for (int j = 0; j < 8; ++j) a[col][j] *= inv;
    for (int r = 0; r < 4; ++r) {
      if (r == col) continue;
      const double f = a[r][col];
      if (f != 0)
        for (int j = 0; j < 8; ++j) a[r][j] -= f * a[col][j];
    }
  }
  Transform::Matrix r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r[i][j] = a[i][j + 4];
  return r;
}

}  // namespace

Transform::Transform() : m_(Identity()), inv_(Identity()) {}
Transform::Transform(const Matrix& m) : m_(m), inv_(Invert(m)) {}

Transform Transform::Translate(Vec3 t) {
  Matrix m = Identity();
  m[0][3] = t.x;
  m[1][3] = t.y;
  m[2][3] = t.z;
  return Transform(m);
}

Transform Transform::Scale(Vec3 s) {
  Matrix m = Identity();
  m[0][0] = s.x;
  m[1][1] = s.y;
  m[2][2] = s.z;
  return Transform(m);
}

Transform Transform::Rotate(float angleDegrees, Vec3 axis) {
  const double len = std::sqrt(double(axis.x) * axis.x + double(axis.y) * axis.y + double(axis.z) * axis.z);
  const double x = axis.x / len, y = axis.y / len, z = axis.z / len;
  const double theta = double(angleDegrees) * 3.14159265358979323846 / 180.0;
  const double c = std::cos(theta), s = std::sin(theta), t = 1 - c;
  Matrix m = Identity();
  m[0][0] = t * x * x + c;     m[0][1] = t * x * y - s * z; m[0][2] = t * x * z + s * y;
  m[1][0] = t * x * y + s * z; m[1][1] = t * y * y + c;     m[1][2] = t * y * z - s * x;
  m[2][0] = t * x * z - s * y; m[2][1] = t * y * z + s * x; m[2][2] = t * z * z + c;
  return Transform(m);
}

Transform Transform::LookAt(Vec3 origin, Vec3 target, Vec3 up) {
  auto norm = [](double v[3]) {
    const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int i = 0; i < 3; ++i) v[i] /= l;
  };
  auto cross = [](const double a[3], const double b[3], double r[3]) {
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
  };
  double dir[3] = {double(target.x) - origin.x, double(target.y) - origin.y, double(target.z) - origin.z};
  norm(dir);
  double u[3] = {up.x, up.y, up.z};
  norm(u);
  double left[3], newUp[3];
  cross(u, dir, left);
  norm(left);
  cross(dir, left, newUp);
  Matrix m = Identity();
  for (int r = 0; r < 3; ++r) {
    m[r][0] = left[r];
    m[r][1] = newUp[r];
    m[r][2] = dir[r];
  }
  m[0][3] = origin.x;
  m[1][3] = origin.y;
  m[2][3] = origin.z;
  return Transform(m);
}

Transform Transform::operator*(const Transform& o) const {
  return Transform(Multiply(m_, o.m_), Multiply(o.inv_, inv_));
}

Transform Transform::Inverse() const { return Transform(inv_, m_); }

bool Transform::IsInvertible() const {
  for (const auto& row : inv_)
    for (double v : row)
      if (!std::isfinite(v)) return false;
  return true;
}

Vec3 Transform::ApplyPoint(Vec3 p) const {
  double r[4];
  for (int i = 0; i < 4; ++i) r[i] = m_[i][0] * p.x + m_[i][1] * p.y + m_[i][2] * p.z + m_[i][3];
  return {float(r[0] / r[3]), float(r[1] / r[3]), float(r[2] / r[3])};
}

Vec3 Transform::ApplyVector(Vec3 v) const {
  double r[3];
  for (int i = 0; i < 3; ++i) r[i] = m_[i][0] * v.x + m_[i][1] * v.y + m_[i][2] * v.z;
  return {float(r[0]), float(r[1]), float(r[2])};
}

Vec3 Transform::ApplyNormal(Vec3 n) const {
  double r[3];
  for (int i = 0; i < 3; ++i) r[i] = inv_[0][i] * n.x + inv_[1][i] * n.y + inv_[2][i] * n.z;
  return {float(r[0]), float(r[1]), float(r[2])};
}

}  // namespace wf
