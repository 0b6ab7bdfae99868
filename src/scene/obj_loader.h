// Wavefront OBJ/MTL loading (tinyobjloader) into a TriangleMesh.
#pragma once

#include <cstdint>
#include <string>

#include "scene/geometry.h"

namespace pf {

// OBJ and MTL files larger than this are refused before they are read.

// Polygons are triangulated. A `mtllib` that does not resolve relative to the
// OBJ is also looked for by its file name beside the OBJ (many archives ship
// paths from another layout). Throws InputError naming the file (and the face, for an
// index outside the file's vertices, normals or uvs) for anything that is not a readable,
// consistent OBJ: a device or FIFO, a file over the obj_file limit (core/limits.h), a bad index.
TriangleMesh loadObj(const std::string& path);

}  // namespace pf
