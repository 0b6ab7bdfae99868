// tinyobjloader's attrib and shapes into ObjData: shapes concatenated in file order.
#include "scene/obj_tinyobj_reader.h"

#include "scene/obj_materials.h"

namespace pf {

ObjData readObjWithTinyobjloader(std::istream& in, const std::filesystem::path& dir,
                                 const SourceLocation& where) {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  BesideObjMaterialReader reader(dir);
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &reader,
                                   /*triangulate=*/true);
  if (!ok || !err.empty()) throw InputError(where, "invalid OBJ: " + err);

  ObjData data;
  data.positions.swap(attrib.vertices);
  data.uvs.swap(attrib.texcoords);
  data.normals.swap(attrib.normals);
  for (const tinyobj::material_t& m : materials) data.materials.push_back(toObjMaterial(m));

  size_t corners = 0;
  for (const auto& shape : shapes) corners += shape.mesh.indices.size();
  data.corners.reserve(corners);
  data.triangleMaterials.reserve(corners / 3);
  for (const auto& shape : shapes) {
    const auto& sm = shape.mesh;
    if (sm.indices.size() != 3 * sm.num_face_vertices.size())
      throw InputError(where, "shape '" + shape.name + "' was not triangulated");
    for (const tinyobj::index_t& idx : sm.indices)
      data.corners.push_back(ObjCorner{idx.vertex_index, idx.texcoord_index, idx.normal_index});
    for (size_t f = 0; f < sm.num_face_vertices.size(); ++f)
      data.triangleMaterials.push_back(f < sm.material_ids.size() ? sm.material_ids[f] : -1);
  }
  return data;
}

}  // namespace pf
