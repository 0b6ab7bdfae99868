// Warps from the unit square to directions, discs and spheres.
#include "core/sampling.h"

namespace pf {

Vec2 concentricDisc(Vec2 u) {
  float ox = 2.f * u.x - 1.f, oy = 2.f * u.y - 1.f;
  if (ox == 0.f && oy == 0.f) return Vec2(0.f, 0.f);
  float r, theta;
  if (std::abs(ox) > std::abs(oy)) {
    r = ox;
    theta = (kPi / 4.f) * (oy / ox);
  } else {
    r = oy;
    theta = kPi / 2.f - (kPi / 4.f) * (ox / oy);
  }
  return Vec2(r * std::cos(theta), r * std::sin(theta));
}

Vec3 cosineHemisphere(Vec2 u) {
  Vec2 d = concentricDisc(u);
  float z = std::sqrt(std::max(0.f, 1.f - d.x * d.x - d.y * d.y));
  return Vec3(d.x, d.y, z);
}

Vec3 uniformSphere(Vec2 u) {
  float z = 1.f - 2.f * u.x;
  float r = std::sqrt(std::max(0.f, 1.f - z * z));
  float phi = 2.f * kPi * u.y;
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

}  // namespace pf
