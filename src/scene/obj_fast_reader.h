// The fast OBJ reader: the geometry statements that large meshes are written with, read in
// parallel, with the same result as tinyobjloader to the bit. Anything else it declines, and
// tinyobjloader reads the file (obj_tinyobj_reader.h).
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

#include "core/error.h"
#include "scene/geometry.h"

namespace pf {

// Reads the OBJ text (its `mtllib` files beside `dir`) into a mesh, or returns nullopt when
// it holds anything outside what this reader knows to read exactly as tinyobjloader would:
//   v/vn/vt lines of numbers of the form [+-]d[.d][e[+-]d], with 3/3/2 of them at least;
//   f lines of 3 or 4 corners v, v/t, v//n or v/t/n, each index of at most 9 digits, not 0,
//   and of a vertex, uv or normal that a line above the face declares;
//   usemtl and mtllib; g, o, s, comments and unknown statements (all ignored by both).
// Lines, points, tags, skin weights, polygons of 5 or more corners, files without faces,
// NUL bytes and numbers such as ".5" or "1e" are declined. The mesh is the one the
// tinyobjloader reader's data makes (obj_loader.cpp), to the bit. Throws InputError at
// `where` when a material library cannot be read, as that reader does.
std::optional<TriangleMesh> readObjFast(std::string_view text, const std::filesystem::path& dir,
                                        const SourceLocation& where);

}  // namespace pf
