// Small math vocabulary on top of Imath (the same types OpenEXR uses).
#pragma once

#include <Imath/ImathMatrix.h>
#include <Imath/ImathVec.h>

#include <algorithm>
#include <cmath>

namespace pf {

using Vec2 = Imath::V2f;
using Vec3 = Imath::V3f;
using Mat4 = Imath::M44f;  // row-vector convention: p' = p * M

constexpr float kPi = 3.14159265358979323846f;

inline float dot(const Vec3& a, const Vec3& b) {
  return a.dot(b);
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return a.cross(b);
}
inline float length(const Vec3& v) {
  return v.length();
}
inline Vec3 normalize(const Vec3& v) {
  float l = v.length();
  return l > 0.f ? v / l : Vec3(0.f);
}
// to = from, as 16 floats in one block copy (Imath's operator= copies element by element,
// which GCC does not merge): for the matrices every hit point carries.
inline void copyMatrix(const Mat4& from, Mat4& to) {
  std::copy_n(&from.x[0][0], 16, &to.x[0][0]);
}
inline Vec3 transformPoint(const Mat4& m, const Vec3& p) {
  Vec3 r;
  m.multVecMatrix(p, r);
  return r;
}
inline Vec3 transformDir(const Mat4& m, const Vec3& d) {
  Vec3 r;
  m.multDirMatrix(d, r);
  return r;
}
// Normals transform by the inverse transpose of the point transform.
inline Vec3 transformNormal(const Mat4& inverseOfM, const Vec3& n) {
  const Mat4& m = inverseOfM;
  return Vec3(m[0][0] * n.x + m[0][1] * n.y + m[0][2] * n.z,
              m[1][0] * n.x + m[1][1] * n.y + m[1][2] * n.z,
              m[2][0] * n.x + m[2][1] * n.y + m[2][2] * n.z);
}
// transformPoint(Mat4(), p) bit for bit: each coordinate plus the translation row's +0
// (so -0 becomes +0), over w = 1. For finite p.
inline Vec3 identityTransformPoint(const Vec3& p) {
  return Vec3(p.x + 0.f, p.y + 0.f, p.z + 0.f);
}
// transformDir(Mat4(), d) and transformNormal(Mat4(), d) bit for bit: the products with the
// zeros decide a zero coordinate's sign. For finite d.
inline Vec3 identityTransformDir(const Vec3& d) {
  return Vec3(d.x + d.y * 0.f + d.z * 0.f, d.x * 0.f + d.y + d.z * 0.f,
              d.x * 0.f + d.y * 0.f + d.z);
}
// Two unit tangents completing n to an orthonormal frame (Duff et al. 2017).
inline void orthonormalBasis(const Vec3& n, Vec3& t, Vec3& b) {
  float sign = std::copysign(1.f, n.z);
  float a = -1.f / (sign + n.z);
  float c = n.x * n.y * a;
  t = Vec3(1.f + sign * n.x * n.x * a, sign * c, -sign * n.x);
  b = Vec3(c, sign + n.y * n.y * a, -n.y);
}
inline Vec3 reflect(const Vec3& i, const Vec3& n) {
  return i - 2.f * dot(i, n) * n;
}

}  // namespace pf
