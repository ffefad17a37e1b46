#pragma once
// Small fixed-size vectors used by the scene description and by scalar (one-lane) code.
// The wavefront kernels keep the same quantities in structure-of-arrays columns instead.

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace wf {

/// A 3-vector of floats: points, directions and normals alike (world or local frame).
struct Vec3 {
  float x = 0, y = 0, z = 0;
  constexpr Vec3() = default;
  constexpr Vec3(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
  constexpr float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  float& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
};

constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(Vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
constexpr Vec3 operator*(float s, Vec3 a) { return a * s; }
constexpr Vec3 operator/(Vec3 a, float s) { return a * (1.0f / s); }
constexpr bool operator==(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
inline Vec3& operator+=(Vec3& a, Vec3 b) { return a = a + b; }

constexpr float Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 Cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float Length(Vec3 a) { return std::sqrt(Dot(a, a)); }
inline Vec3 Normalize(Vec3 a) { return a / Length(a); }
inline Vec3 Abs(Vec3 a) { return {std::fabs(a.x), std::fabs(a.y), std::fabs(a.z)}; }
inline float MaxComponent(Vec3 a) { return std::max(a.x, std::max(a.y, a.z)); }
inline Vec3 Min(Vec3 a, Vec3 b) { return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)}; }
inline Vec3 Max(Vec3 a, Vec3 b) { return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)}; }
inline bool IsFinite(Vec3 a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }

/// A 2-vector of floats: sample values, film positions, texture coordinates.
struct Vec2 {
  float x = 0, y = 0;
};

/// Linear RGB colour (radiance, albedo, throughput). Same layout as Vec3, separate type so that
/// a colour is never passed where a direction is expected.
struct Color3 {
  float r = 0, g = 0, b = 0;
  constexpr Color3() = default;
  constexpr explicit Color3(float v) : r(v), g(v), b(v) {}
  constexpr Color3(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}
  constexpr float operator[](int i) const { return i == 0 ? r : (i == 1 ? g : b); }
};

constexpr Color3 operator+(Color3 a, Color3 b) { return {a.r + b.r, a.g + b.g, a.b + b.b}; }
constexpr Color3 operator-(Color3 a, Color3 b) { return {a.r - b.r, a.g - b.g, a.b - b.b}; }
constexpr Color3 operator*(Color3 a, Color3 b) { return {a.r * b.r, a.g * b.g, a.b * b.b}; }
constexpr Color3 operator*(Color3 a, float s) { return {a.r * s, a.g * s, a.b * s}; }
constexpr Color3 operator*(float s, Color3 a) { return a * s; }
constexpr Color3 operator/(Color3 a, float s) { return a * (1.0f / s); }
constexpr bool operator==(Color3 a, Color3 b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
inline Color3& operator+=(Color3& a, Color3 b) { return a = a + b; }
inline float MaxComponent(Color3 c) { return std::max(c.r, std::max(c.g, c.b)); }
inline bool IsFinite(Color3 c) { return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b); }
inline bool IsBlack(Color3 c) { return c.r == 0 && c.g == 0 && c.b == 0; }
/// Luminance with the Rec. 709 weights Nori uses in its t-tests.
constexpr float Luminance(Color3 c) { return 0.212671f * c.r + 0.715160f * c.g + 0.072169f * c.b; }

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kInvPi = 0.31830988618379067154f;
inline constexpr float kInvFourPi = 0.07957747154594766788f;

}  // namespace wf
