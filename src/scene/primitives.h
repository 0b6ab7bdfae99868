// Built-in primitives as triangle meshes (quad, box); spheres stay analytic.
#pragma once

#include "scene/geometry.h"

namespace pf {

// A quad in the XZ plane centered at the origin, facing +Y; u runs along +X and
// v along -Z, from (0,0) at the (-X, +Z) corner.
TriangleMesh makeQuad(float sizeX, float sizeZ);
// An axis-aligned box centered at the origin, faces outward, uv per face.
TriangleMesh makeBox(const Vec3& size);

}  // namespace pf
