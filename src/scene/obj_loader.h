// Wavefront OBJ/MTL loading into a TriangleMesh: the fast reader (obj_fast_reader.h) where it
// applies, tinyobjloader otherwise.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "scene/geometry.h"

namespace pf {

// Polygons are triangulated. A `mtllib` that does not resolve relative to the
// OBJ is also looked for by its file name beside the OBJ (many archives ship
// paths from another layout). Throws InputError naming the file (and the face, for an
// index outside the file's vertices, normals or uvs) for anything that is not a readable,
// consistent OBJ: a device or FIFO, a file over the obj_file limit (core/limits.h), a bad index.
TriangleMesh loadObj(const std::string& path);

// OBJ text read by tinyobjloader alone, as loadObj reads what the fast reader declines;
// `path` places its mtllib files and names it in errors. For the readers' agreement test.
TriangleMesh loadObjWithTinyobjloader(std::string_view text, const std::string& path);

}  // namespace pf
