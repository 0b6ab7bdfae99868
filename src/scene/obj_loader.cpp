// Wavefront OBJ/MTL into triangle meshes and phong materials: the fast reader where it
// applies, tinyobjloader otherwise, with every index checked against what the file declares.
#include "scene/obj_loader.h"

#include <algorithm>
#include <istream>
#include <streambuf>

#include "core/error.h"
#include "core/input_file.h"
#include "scene/obj_data.h"
#include "scene/obj_fast_reader.h"
#include "scene/obj_materials.h"
#include "scene/obj_tinyobj_reader.h"

namespace pf {
namespace {

namespace fs = std::filesystem;

// The mapped text as an istream for tinyobjloader, without a copy.
class TextStreamBuf : public std::streambuf {
 public:
  explicit TextStreamBuf(std::string_view text) {
    char* begin = const_cast<char*>(text.data());  // only read: a get area needs char*
    setg(begin, begin, begin + text.size());
  }
};

// The mesh of tinyobjloader's data, each corner's indices checked (it passes them on
// unchecked). Normals and uvs are kept only when every corner names one, per vertex where
// AttributeLayout allows it: the mesh the fast reader makes of the same file.
TriangleMesh meshFromObjData(ObjData& data, const SourceLocation& where) {
  TriangleMesh mesh;
  const std::vector<float>& p = data.positions;
  mesh.positions.reserve(p.size() / 3);
  for (size_t i = 0; i + 2 < p.size(); i += 3)
    mesh.positions.emplace_back(p[i], p[i + 1], p[i + 2]);
  for (ObjMaterial& m : data.materials) mesh.materials.push_back(std::move(m));

  const size_t normalCount = data.normals.size() / 3, uvCount = data.uvs.size() / 2;
  AttributeLayout layout;
  layout.hasUvs = uvCount > 0;
  layout.hasNormals = normalCount > 0;
  for (const ObjCorner& c : data.corners) {
    layout.hasNormals = layout.hasNormals && c.normal >= 0;
    layout.hasUvs = layout.hasUvs && c.uv >= 0;
    layout.uvsFollowPositions = layout.uvsFollowPositions && c.uv == c.position;
    layout.normalsFollowPositions = layout.normalsFollowPositions && c.normal == c.position;
  }
  layout.positions = mesh.positions.size();
  layout.uvs = uvCount;
  layout.normals = normalCount;
  mesh.attributesPerVertex = layout.perVertex();

  // Sized up front: growing by doubling would leave up to half of each array unused.
  const size_t corners = data.corners.size();
  mesh.indices.reserve(corners);
  mesh.materialSlots.reserve(corners / 3);
  const size_t perAttribute = mesh.attributesPerVertex ? 0 : corners;
  if (layout.hasNormals) mesh.normals.reserve(perAttribute);
  if (layout.hasUvs) mesh.uvs.reserve(perAttribute);

  auto checkIndex = [&](int index, size_t count, const char* what, size_t face) {
    if (index < 0 || static_cast<size_t>(index) >= count)
      throw InputError(where, "face " + std::to_string(face + 1) + " refers to " + what + " " +
                                  std::to_string(int64_t(index) + 1) + " of " +
                                  std::to_string(count));
  };
  for (size_t face = 0; 3 * face + 2 < corners; ++face) {
    for (size_t k = 0; k < 3; ++k) {
      const ObjCorner& c = data.corners[3 * face + k];
      checkIndex(c.position, mesh.positions.size(), "vertex", face);
      mesh.indices.push_back(static_cast<uint32_t>(c.position));
      if (layout.hasNormals) {
        checkIndex(c.normal, normalCount, "normal", face);
        const float* n = &data.normals[3 * static_cast<size_t>(c.normal)];
        if (!mesh.attributesPerVertex) mesh.normals.emplace_back(n[0], n[1], n[2]);
      }
      if (layout.hasUvs) {
        checkIndex(c.uv, uvCount, "uv", face);
        const float* t = &data.uvs[2 * static_cast<size_t>(c.uv)];
        if (!mesh.attributesPerVertex) mesh.uvs.emplace_back(t[0], t[1]);
      }
    }
    const int slot = face < data.triangleMaterials.size() ? data.triangleMaterials[face] : -1;
    mesh.materialSlots.push_back(slot >= 0 && slot < static_cast<int>(mesh.materials.size()) ? slot
                                                                                             : -1);
  }
  if (mesh.attributesPerVertex) {  // one per position, in the file's order
    if (layout.hasNormals)
      for (size_t i = 0; i < normalCount; ++i)
        mesh.normals.emplace_back(data.normals[3 * i], data.normals[3 * i + 1],
                                  data.normals[3 * i + 2]);
    if (layout.hasUvs)
      for (size_t i = 0; i < uvCount; ++i)
        mesh.uvs.emplace_back(data.uvs[2 * i], data.uvs[2 * i + 1]);
  }
  if (mesh.indices.empty()) throw InputError(where, "OBJ file has no faces");
  if (std::all_of(mesh.materialSlots.begin(), mesh.materialSlots.end(),
                  [](int slot) { return slot < 0; }))
    std::vector<int>().swap(mesh.materialSlots);  // no triangle has one: 4 bytes each saved
  return mesh;
}

}  // namespace

TriangleMesh loadObjWithTinyobjloader(std::string_view text, const std::string& path) {
  const SourceLocation where{path, "", 0, 0};
  TextStreamBuf buffer(text);
  std::istream in(&buffer);
  ObjData data = readObjWithTinyobjloader(in, fs::path(path).parent_path(), where);
  return meshFromObjData(data, where);
}

TriangleMesh loadObj(const std::string& path) {
  const SourceLocation where{path, "", 0, 0};
  std::string why;
  if (!isReadableObjInput(path, why)) throw InputError(where, "cannot read OBJ file: " + why);
  const MappedInputFile file(path, "OBJ file", Limit::ObjFile);
  std::optional<TriangleMesh> mesh = readObjFast(file.text(), fs::path(path).parent_path(), where);
  return mesh ? std::move(*mesh) : loadObjWithTinyobjloader(file.text(), path);
}

}  // namespace pf
