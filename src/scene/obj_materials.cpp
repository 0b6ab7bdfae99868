// MTL reading for both OBJ readers: the file checks, the lookup beside the OBJ, the
// `mtllib` statement and the MTL-to-phong mapping.
#include "scene/obj_materials.h"

#include <fmt/core.h>

#include <fstream>

#include "core/limits.h"

namespace pf {

namespace fs = std::filesystem;

bool isReadableObjInput(const fs::path& path, std::string& why) {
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

bool BesideObjMaterialReader::operator()(const std::string& matId,
                                         std::vector<tinyobj::material_t>* materials,
                                         std::map<std::string, int>* matMap, std::string* warn,
                                         std::string* err) {
  for (const fs::path& candidate : {dir_ / matId, dir_ / fs::path(matId).filename()}) {
    std::error_code ec;
    if (!fs::exists(candidate, ec)) continue;
    std::string why;
    if (!isReadableObjInput(candidate, why)) {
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

namespace {

// Splits at `delim`; `escape` makes the next character literal. Empty pieces are dropped,
// except the last, which is always kept (as tinyobjloader does).
std::vector<std::string> splitEscaped(const std::string& s, char delim, char escape) {
  std::vector<std::string> pieces;
  std::string piece;
  bool escaping = false;
  for (char ch : s) {
    if (escaping) {
      escaping = false;
    } else if (ch == escape) {
      escaping = true;
      continue;
    } else if (ch == delim) {
      if (!piece.empty()) pieces.push_back(piece);
      piece.clear();
      continue;
    }
    piece += ch;
  }
  pieces.push_back(piece);
  return pieces;
}

}  // namespace

void readMtllibStatement(const std::string& text, tinyobj::MaterialReader& reader, MtlState& state,
                         std::string& err) {
  for (const std::string& name : splitEscaped(text, ' ', '\\')) {
    if (state.filesRead.count(name)) continue;  // read before: try the next name
    std::string warn, readErr;
    const bool ok = reader(name, &state.materials, &state.byName, &warn, &readErr);
    err += readErr;
    if (ok) {
      state.filesRead.insert(name);
      return;
    }
  }
}

ObjMaterial toObjMaterial(const tinyobj::material_t& m) {
  auto color = [](const tinyobj::real_t c[3]) { return Color(c[0], c[1], c[2], 1.f); };
  ObjMaterial om;
  om.name = m.name;
  om.ambient = color(m.ambient);
  om.diffuse = color(m.diffuse);
  om.specular = color(m.specular);
  om.emission = color(m.emission);
  om.exponent = m.shininess > 0.f ? m.shininess : 1.f;
  return om;
}

}  // namespace pf
