// Wavefront OBJ/MTL loading (tinyobjloader) into a TriangleMesh.
#pragma once

#include <string>

#include "scene/geometry.h"

namespace pf {

// Polygons are triangulated. A `mtllib` that does not resolve relative to the
// OBJ is also looked for by its file name beside the OBJ (many archives ship
// paths from another layout). Throws InputError naming the file and line.
TriangleMesh loadObj(const std::string& path);

}  // namespace pf
