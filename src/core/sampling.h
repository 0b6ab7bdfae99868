// Warps from the unit square to directions and shapes.
#pragma once

#include "core/math.h"

namespace pf {

// Cosine-weighted direction around +Z (Malley's method on a concentric disc).
Vec3 cosineHemisphere(Vec2 u);
Vec2 concentricDisc(Vec2 u);
Vec3 uniformSphere(Vec2 u);
// cosineHemisphere of u[0..count), the same bits, in a loop the compiler vectorizes: for
// shaders that trace their probes in batches.
void cosineHemisphereBatch(const Vec2* u, int count, Vec3* out);
// Expresses a local direction (around +Z) in the frame (t, b, n).
inline Vec3 toWorld(const Vec3& local, const Vec3& t, const Vec3& b, const Vec3& n) {
  return local.x * t + local.y * b + local.z * n;
}

}  // namespace pf
