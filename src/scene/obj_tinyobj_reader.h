// The general OBJ reader: tinyobjloader, for every file the fast reader declines.
#pragma once

#include <filesystem>
#include <istream>

#include "core/error.h"
#include "scene/obj_data.h"

namespace pf {

// Reads the OBJ text of `in` (its `mtllib` files beside `dir`). Polygons are triangulated
// as tinyobjloader does. Throws InputError at `where` for what tinyobjloader reports as an
// error; indices are not checked here.
ObjData readObjWithTinyobjloader(std::istream& in, const std::filesystem::path& dir,
                                 const SourceLocation& where);

}  // namespace pf
