// Warps from the unit square to directions, discs and spheres.
#include "core/sampling.h"

namespace pf {

namespace {

// The concentric map's polar form of u: radius and angle (Shirley and Chiu), without
// branches. Both are garbage at the centre, where concentricDisc returns (0, 0).
inline void concentricPolar(Vec2 u, float& r, float& theta) {
  const float ox = 2.f * u.x - 1.f, oy = 2.f * u.y - 1.f;
  const bool xMajor = std::abs(ox) > std::abs(oy);
  r = xMajor ? ox : oy;
  const float q = (xMajor ? oy : ox) / r;
  theta = xMajor ? (kPi / 4.f) * q : kPi / 2.f - (kPi / 4.f) * q;
}

inline bool atCentre(Vec2 u) {
  return 2.f * u.x - 1.f == 0.f && 2.f * u.y - 1.f == 0.f;
}

inline Vec3 hemisphereAbove(Vec2 d) {
  const float z = std::sqrt(std::max(0.f, 1.f - d.x * d.x - d.y * d.y));
  return Vec3(d.x, d.y, z);
}

}  // namespace

Vec2 concentricDisc(Vec2 u) {
  if (atCentre(u)) return Vec2(0.f, 0.f);
  float r, theta;
  concentricPolar(u, r, theta);
  return Vec2(r * std::cos(theta), r * std::sin(theta));
}

Vec3 cosineHemisphere(Vec2 u) {
  return hemisphereAbove(concentricDisc(u));
}

void cosineHemisphereBatch(const Vec2* u, int count, Vec3* out) {
  constexpr int kMax = 16;
  for (int first = 0; first < count; first += kMax) {
    const int n = std::min(kMax, count - first);
    float r[kMax], theta[kMax], c[kMax], s[kMax];
    for (int k = 0; k < n; ++k) concentricPolar(u[first + k], r[k], theta[k]);
    for (int k = 0; k < n; ++k) {
      c[k] = std::cos(theta[k]);
      s[k] = std::sin(theta[k]);
    }
    for (int k = 0; k < n; ++k) {
      const Vec2 d = atCentre(u[first + k]) ? Vec2(0.f, 0.f) : Vec2(r[k] * c[k], r[k] * s[k]);
      out[first + k] = hemisphereAbove(d);
    }
  }
}

Vec3 uniformSphere(Vec2 u) {
  float z = 1.f - 2.f * u.x;
  float r = std::sqrt(std::max(0.f, 1.f - z * z));
  float phi = 2.f * kPi * u.y;
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

}  // namespace pf
