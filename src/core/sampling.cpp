// Warps from the unit square to directions, discs and spheres.
#include "core/sampling.h"

#include "core/polynomial_trig.h"

namespace pf {

namespace {

// The concentric map (Shirley and Chiu) of u, away from its centre, without branches: the
// radius is the major coordinate and the angle is phi = (pi/4) (minor / major) from the
// major axis (from +x, or pi/2 - phi from +y).
inline Vec2 concentricAwayFromCentre(Vec2 u) {
  const float ox = 2.f * u.x - 1.f, oy = 2.f * u.y - 1.f;
  const bool xMajor = std::abs(ox) > std::abs(oy);
  const float r = xMajor ? ox : oy;
  const float phi = (kPi / 4.f) * ((xMajor ? oy : ox) / r);
  float s, c;
  sinCosQuarterTurn(phi, s, c);
  return xMajor ? Vec2(r * c, r * s) : Vec2(r * s, r * c);
}

inline bool atCentre(Vec2 u) {
  return (2.f * u.x - 1.f == 0.f) & (2.f * u.y - 1.f == 0.f);
}

inline Vec3 hemisphereAbove(Vec2 d) {
  const float z = std::sqrt(std::max(0.f, 1.f - d.x * d.x - d.y * d.y));
  return Vec3(d.x, d.y, z);
}

inline Vec2 concentric(Vec2 u) {
  return atCentre(u) ? Vec2(0.f, 0.f) : concentricAwayFromCentre(u);
}

}  // namespace

Vec2 concentricDisc(Vec2 u) {
  return concentric(u);
}

Vec3 cosineHemisphere(Vec2 u) {
  return hemisphereAbove(concentric(u));
}

void cosineHemisphereBatch(const Vec2* u, int count, Vec3* out) {
  for (int k = 0; k < count; ++k) out[k] = hemisphereAbove(concentric(u[k]));
}

Vec3 uniformSphere(Vec2 u) {
  float z = 1.f - 2.f * u.x;
  float r = std::sqrt(std::max(0.f, 1.f - z * z));
  float phi = 2.f * kPi * u.y;
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

}  // namespace pf
