// An OBJ file's geometry as tinyobjloader reads it, before any index is checked, and the
// rule both OBJ readers use to store normals and uvs per vertex.
#pragma once

#include <cstddef>
#include <vector>

#include "scene/geometry.h"

namespace pf {

// One corner of a triangle: 0-based indices into the file's `v`, `vt` and `vn` lists as the
// file wrote them (not yet checked); -1 where the corner names none.
struct ObjCorner {
  int position = -1, uv = -1, normal = -1;
};

struct ObjData {
  std::vector<float> positions;        // 3 per `v` (x y z; colors and w are dropped)
  std::vector<float> uvs;              // 2 per `vt`
  std::vector<float> normals;          // 3 per `vn`
  std::vector<ObjCorner> corners;      // 3 per triangle, polygons already split
  std::vector<int> triangleMaterials;  // per triangle: index into materials, or -1
  std::vector<ObjMaterial> materials;  // from the `mtllib` files, in the order read
};

// A mesh keeps its normals and uvs one per vertex (TriangleMesh::attributesPerVertex) when
// it has either, and every corner names, for each it has, the line of its own position
// (`f 7/7/7`), with as many of those lines as positions: the per-corner values would be
// the same, at three times the memory.
struct AttributeLayout {
  bool hasUvs = false, hasNormals = false;
  bool uvsFollowPositions = true, normalsFollowPositions = true;  // over every corner
  size_t positions = 0, uvs = 0, normals = 0;                     // lines of each

  bool perVertex() const {
    return (hasUvs || hasNormals) && (!hasUvs || (uvsFollowPositions && uvs == positions)) &&
           (!hasNormals || (normalsFollowPositions && normals == positions));
  }
};

}  // namespace pf
