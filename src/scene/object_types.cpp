// The object types: a row and a read function each (a new type is one row here, one in
// render/object_builders.cpp, and the fields it fills in ObjectDesc).
#include "scene/object_types.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/registry.h"
#include "scene/gltf_file.h"
#include "scene/scene_parse_internal.h"

namespace pf {

namespace {

std::string lowerExtension(const std::string& file) {
  std::string ext = std::filesystem::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void readMesh(JsonObjectReader& item, const std::string& directory, ObjectDesc& o) {
  JsonNode file = item.require("file");
  o.file = readExistingFile(file, directory);
  if (lowerExtension(o.file) != ".obj")
    file.fail("a mesh file must be a Wavefront OBJ (.obj): " + o.file);
}

void readGltf(JsonObjectReader& item, const std::string& directory, ObjectDesc& o) {
  JsonNode file = item.require("file");
  o.file = readExistingFile(file, directory);
  if (!isGltfPath(o.file)) file.fail("a gltf file must be glTF 2.0 (.gltf or .glb): " + o.file);
  item.read("mesh", o.gltfMesh);
}

void readSphere(JsonObjectReader& item, const std::string&, ObjectDesc& o) {
  readPositive(item, "radius", o.radius);
}

void readQuad(JsonObjectReader& item, const std::string&, ObjectDesc& o) {
  if (std::optional<JsonNode> size = item.find("size")) {
    o.size = size->vec2();
    if (!(o.size.x > 0.f && o.size.y > 0.f)) size->fail("size must be positive in X and Z");
  }
}

void readBox(JsonObjectReader& item, const std::string&, ObjectDesc& o) {
  if (std::optional<JsonNode> size = item.find("box_size")) {
    o.boxSize = size->vec3();
    if (!(o.boxSize.x > 0.f && o.boxSize.y > 0.f && o.boxSize.z > 0.f))
      size->fail("box_size must be positive in X, Y and Z");
  }
}

}  // namespace

const std::vector<ObjectType>& objectTypes() {
  static const std::vector<ObjectType> types = {
      {"mesh", {"file"}, readMesh},       {"gltf", {"file", "mesh"}, readGltf},
      {"sphere", {"radius"}, readSphere}, {"quad", {"size"}, readQuad},
      {"box", {"box_size"}, readBox},
  };
  return types;
}

const ObjectType* findObjectType(const std::string& name) {
  return findByName(objectTypes(), name);
}

std::vector<std::string> objectTypeNames() {
  std::vector<std::string> out;
  for (const ObjectType& t : objectTypes()) out.push_back(t.name);
  return out;
}

}  // namespace pf
