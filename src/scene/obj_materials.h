// The MTL side of OBJ reading, shared by both OBJ readers: where a `mtllib` is looked for,
// which files may be read, and what an MTL material becomes.
#pragma once

#include <tiny_obj_loader.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "scene/geometry.h"

namespace pf {

// A regular file within the obj_file limit (core/limits.h): a device or FIFO (`mtllib
// /dev/zero`) would be read forever. Otherwise false, with `why` saying what it is.
bool isReadableObjInput(const std::filesystem::path& path, std::string& why);

// Resolves a `mtllib` name relative to the OBJ, falling back to the bare file name (many
// archives ship paths from another layout), and reads it with tinyobjloader's MTL parser.
class BesideObjMaterialReader : public tinyobj::MaterialReader {
 public:
  explicit BesideObjMaterialReader(std::filesystem::path dir) : dir_(std::move(dir)) {}

  bool operator()(const std::string& matId, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* matMap, std::string* warn, std::string* err) override;

 private:
  std::filesystem::path dir_;
};

// The materials read so far by `mtllib` statements, in file order, as tinyobjloader keeps
// them: a `usemtl` names one of them by the map.
struct MtlState {
  std::vector<tinyobj::material_t> materials;
  std::map<std::string, int> byName;
  std::set<std::string> filesRead;
};

// One `mtllib` statement, given the text after "mtllib" and its separator, with
// tinyobjloader's meaning: names split at spaces ('\' escapes); a name already read is
// passed over, and the first other name that reads ends the statement. Errors of the
// reader are appended to `err`.
void readMtllibStatement(const std::string& text, tinyobj::MaterialReader& reader, MtlState& state,
                         std::string& err);

ObjMaterial toObjMaterial(const tinyobj::material_t& m);

}  // namespace pf
