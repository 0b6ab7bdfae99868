// Wavefront OBJ/MTL into triangle meshes and phong materials (tinyobjloader), every index
// checked against what the file declares.
#include "scene/obj_loader.h"

#include <fmt/core.h>
#include <tiny_obj_loader.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/limits.h"

namespace pf {
namespace {

namespace fs = std::filesystem;

// A regular file within the obj_file limit (4 GiB by default): a device or FIFO (`mtllib
// /dev/zero`) would be read forever.
bool isReadableInput(const fs::path& path, std::string& why) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    why = "not a regular file";
    return false;
  }
  const uintmax_t size = fs::file_size(path, ec);
  if (ec || size > limitAmount(Limit::ObjFile)) {
    why = ec ? "cannot read its size"
             : fmt::format("{} bytes, larger than the {} MiB limit for OBJ and MTL files; {}", size,
                           limitAmount(Limit::ObjFile) >> 20, limitHint(Limit::ObjFile));
    return false;
  }
  return true;
}

// Resolves mtllib relative to the OBJ, falling back to the bare file name.
class BesideObjMaterialReader : public tinyobj::MaterialReader {
 public:
  explicit BesideObjMaterialReader(fs::path dir) : dir_(std::move(dir)) {}

  bool operator()(const std::string& matId, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* matMap, std::string* warn,
                  std::string* err) override {
    for (const fs::path& candidate : {dir_ / matId, dir_ / fs::path(matId).filename()}) {
      std::error_code ec;
      if (!fs::exists(candidate, ec)) continue;
      std::string why;
      if (!isReadableInput(candidate, why)) {
        if (err) *err += "material library '" + candidate.string() + "': " + why + "\n";
        return false;
      }
      std::ifstream in(candidate);
      if (!in) continue;
      tinyobj::LoadMtl(matMap, materials, &in, warn, err);
      return true;
    }
    if (warn) *warn += "material library '" + matId + "' not found beside the OBJ\n";
    return false;
  }

 private:
  fs::path dir_;
};

Color toColor(const tinyobj::real_t c[3]) {
  return Color(c[0], c[1], c[2], 1.f);
}

}  // namespace

TriangleMesh loadObj(const std::string& path) {
  const SourceLocation where{path, "", 0, 0};
  std::string why;
  if (!isReadableInput(path, why)) throw InputError(where, "cannot read OBJ file: " + why);
  std::ifstream in(path);
  if (!in) throw InputError(where, "cannot open OBJ file");

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  BesideObjMaterialReader reader(fs::path(path).parent_path());
  bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &reader,
                             /*triangulate=*/true);
  if (!ok || !err.empty()) throw InputError(where, "invalid OBJ: " + err);

  TriangleMesh mesh;
  mesh.positions.reserve(attrib.vertices.size() / 3);
  for (size_t i = 0; i + 2 < attrib.vertices.size(); i += 3)
    mesh.positions.emplace_back(attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]);

  for (const tinyobj::material_t& m : materials) {
    ObjMaterial om;
    om.name = m.name;
    om.ambient = toColor(m.ambient);
    om.diffuse = toColor(m.diffuse);
    om.specular = toColor(m.specular);
    om.emission = toColor(m.emission);
    om.exponent = m.shininess > 0.f ? m.shininess : 1.f;
    mesh.materials.push_back(om);
  }

  bool allNormals = !attrib.normals.empty(), allUvs = !attrib.texcoords.empty();
  for (const auto& shape : shapes)
    for (const auto& idx : shape.mesh.indices) {
      allNormals = allNormals && idx.normal_index >= 0;
      allUvs = allUvs && idx.texcoord_index >= 0;
    }

  // Sized up front: growing by doubling would leave up to half of each array unused.
  size_t corners = 0;
  for (const auto& shape : shapes) corners += shape.mesh.indices.size();
  mesh.indices.reserve(corners);
  mesh.materialSlots.reserve(corners / 3);
  if (allNormals) mesh.cornerNormals.reserve(corners);
  if (allUvs) mesh.cornerUvs.reserve(corners);

  const size_t normalCount = attrib.normals.size() / 3, uvCount = attrib.texcoords.size() / 2;
  size_t face = 0;  // counted over all shapes, as the file numbers them
  // An index outside what the file declares: tinyobjloader passes it on unchecked.
  auto checkIndex = [&](int index, size_t count, const char* what) {
    if (index < 0 || static_cast<size_t>(index) >= count)
      throw InputError(where, "face " + std::to_string(face + 1) + " refers to " + what + " " +
                                  std::to_string(int64_t(index) + 1) + " of " +
                                  std::to_string(count));
  };
  for (const auto& shape : shapes) {
    const auto& sm = shape.mesh;
    if (sm.indices.size() != 3 * sm.num_face_vertices.size())
      throw InputError(where, "shape '" + shape.name + "' was not triangulated");
    for (size_t f = 0; f < sm.num_face_vertices.size(); ++f, ++face) {
      for (int k = 0; k < 3; ++k) {
        const tinyobj::index_t& idx = sm.indices[3 * f + k];
        checkIndex(idx.vertex_index, mesh.positions.size(), "vertex");
        mesh.indices.push_back(static_cast<uint32_t>(idx.vertex_index));
        if (allNormals) {
          checkIndex(idx.normal_index, normalCount, "normal");
          const float* n = &attrib.normals[3 * static_cast<size_t>(idx.normal_index)];
          mesh.cornerNormals.emplace_back(n[0], n[1], n[2]);
        }
        if (allUvs) {
          checkIndex(idx.texcoord_index, uvCount, "uv");
          const float* t = &attrib.texcoords[2 * static_cast<size_t>(idx.texcoord_index)];
          mesh.cornerUvs.emplace_back(t[0], t[1]);
        }
      }
      int slot = f < sm.material_ids.size() ? sm.material_ids[f] : -1;
      mesh.materialSlots.push_back(slot >= 0 && slot < static_cast<int>(materials.size()) ? slot
                                                                                          : -1);
    }
  }
  if (mesh.indices.empty())
    throw InputError(where, "OBJ file has no faces");
  return mesh;
}

}  // namespace pf
