// The table of built-in passes.
#include "passes/pass_registry.h"

#include <stdexcept>

#include "passes/light_groups.h"

namespace pf {
namespace {

using S = PassDef::Source;
const std::vector<std::string> kRgba{"R", "G", "B", "A"};
const std::vector<std::string> kRgb{"R", "G", "B"};
const std::vector<std::string> kXyz{"X", "Y", "Z"};

// One row per term (passes/terms.h, kTermPasses), in its order.
std::vector<PassDef> termRows() {
  std::vector<PassDef> rows;
  for (const TermPass& t : kTermPasses)
    rows.push_back({.name = t.name,
                    .channels = t.passClass == PassClass::Lighting ? kRgb : kRgba,
                    .passClass = t.passClass,
                    .defaultType = PixelType::Float,
                    .source = S::Term,
                    .term = t.term,
                    .splitByLightGroup = t.splitByLightGroup,
                    .doc = t.doc});
  return rows;
}

// Beauty, then the term rows (lighting in the order beauty sums them, then utility), then
// the data rows.
std::vector<PassDef> allRows() {
  std::vector<PassDef> rows{
      {.name = "beauty",
       .channels = kRgba,
       .passClass = PassClass::Beauty,
       .defaultType = PixelType::Float,
       .source = S::Beauty,
       .doc = "sum of the lighting passes below; A = pixel coverage"},
      {.name = "depth",
       .channels = {"Z"},
       .passClass = PassClass::Data,
       .defaultType = PixelType::Float,
       .source = S::Data,
       .field = DataField::Depth,
       .doc = "camera-space distance along the view axis; 0 where no surface"},
      {.name = "N",
       .channels = kXyz,
       .passClass = PassClass::Data,
       .defaultType = PixelType::Float,
       .source = S::Data,
       .field = DataField::Normal,
       .doc = "world-space shading normal, flipped to face the camera"},
      {.name = "P",
       .channels = kXyz,
       .passClass = PassClass::Data,
       .defaultType = PixelType::Float,
       .source = S::Data,
       .field = DataField::Position,
       .doc = "world-space position; 0 where no surface"},
      {.name = "uv",
       .channels = {"U", "V", "A"},
       .passClass = PassClass::Data,
       .defaultType = PixelType::Float,
       .source = S::Data,
       .field = DataField::Uv,
       .doc = "surface uv (OBJ `vt`, primitive parameterization, else barycentrics); A = 1 where "
              "the pixel-center ray hit a surface, else 0 (Blender's `UV.U/V/A`)"},
      {.name = "instance_id",
       .channels = {"X"},
       .passClass = PassClass::Data,
       .defaultType = PixelType::Float,
       .source = S::Data,
       .field = DataField::InstanceId,
       .doc = "1 + index of the instance in the scene's `instances`; 0 = none"},
      {.name = "material_id",
       .channels = {"X"},
       .passClass = PassClass::Data,
       .defaultType = PixelType::Float,
       .source = S::Data,
       .field = DataField::MaterialId,
       .doc = "1 + index of the material (scene `materials`, then generated OBJ/default "
              "materials); 0 = none"},
      {.name = "motion",
       .channels = {"X", "Y", "Z"},
       .passClass = PassClass::Data,
       .defaultType = PixelType::Float,
       .source = S::Data,
       .field = DataField::Motion,
       .doc = "screen-space motion in pixels of the surface at the pixel center from this frame "
              "to the next, camera motion included; X right, Y up (Nuke's forward vectors), Z = 0 "
              "(a third channel, so that Blender reads the pass); 0 where no surface. Not in "
              "\"data\": name it",
       .inClassGroup = false},
      {.name = "motion_back",
       .channels = {"X", "Y", "Z"},
       .passClass = PassClass::Data,
       .defaultType = PixelType::Float,
       .source = S::Data,
       .field = DataField::MotionBack,
       .doc = "the same to the previous frame (Nuke's backward vectors). Not in \"data\": name it",
       .inClassGroup = false},
      {.name = "crypto_object",
       .channels = kRgba,
       .passClass = PassClass::Data,
       .defaultType = PixelType::Float,
       .source = S::Crypto,
       .crypto = CryptoKind::Object,
       .cryptoType = "CryptoObject",
       .doc = "Cryptomatte of the instance's `name`: layers `CryptoObject00`, `CryptoObject01`, "
              "... with two ranked (id, "
              "coverage) pairs each (`outputs.crypto_depth` ranks, default 6). Not in \"data\": "
              "name it",
       .inClassGroup = false},
      {.name = "crypto_material",
       .channels = kRgba,
       .passClass = PassClass::Data,
       .defaultType = PixelType::Float,
       .source = S::Crypto,
       .crypto = CryptoKind::Material,
       .cryptoType = "CryptoMaterial",
       .doc = "Cryptomatte of the material's name (scene `materials`, `<object>/<material>` of "
              "OBJ/MTL and glTF, `passforge_default`): layers `CryptoMaterial00`, "
              "`CryptoMaterial01`, ... with two ranked (id, "
              "coverage) pairs each (`outputs.crypto_depth` ranks, default 6). Not in \"data\": "
              "name it",
       .inClassGroup = false},
      {.name = "crypto_asset",
       .channels = kRgba,
       .passClass = PassClass::Data,
       .defaultType = PixelType::Float,
       .source = S::Crypto,
       .crypto = CryptoKind::Asset,
       .cryptoType = "CryptoAsset",
       .doc = "Cryptomatte of the instance's `asset` (default: the object it instances): layers "
              "`CryptoAsset00`, `CryptoAsset01`, ... with two ranked (id, "
              "coverage) pairs each (`outputs.crypto_depth` ranks, default 6). Not in \"data\": "
              "name it",
       .inClassGroup = false},
  };
  const std::vector<PassDef> terms = termRows();
  rows.insert(rows.begin() + 1, terms.begin(), terms.end());
  return rows;
}

}  // namespace

const std::vector<PassDef>& builtinPasses() {
  static const std::vector<PassDef> passes = allRows();
  return passes;
}

const PassDef* findBuiltinPass(const std::string& name) {
  for (const PassDef& p : builtinPasses())
    if (p.name == name) return &p;
  return nullptr;
}

const std::string& cryptoTypeName(CryptoKind kind) {
  for (const PassDef& p : builtinPasses())
    if (p.source == PassDef::Source::Crypto && p.crypto == kind) return p.cryptoType;
  throw std::logic_error("no Cryptomatte row for a kind");
}

std::vector<Term> lightingTermsInSumOrder() {
  std::vector<Term> terms;
  for (const PassDef& p : builtinPasses())
    if (p.passClass == PassClass::Lighting) terms.push_back(p.term);
  return terms;
}

std::vector<std::string> lightingPassNamesInSumOrder() {
  std::vector<std::string> names;
  for (const PassDef& p : builtinPasses())
    if (p.passClass == PassClass::Lighting) names.push_back(p.name);
  return names;
}

std::vector<PassDef> lightGroupPasses(const std::string& group, int groupIndex) {
  std::vector<PassDef> out;
  for (const PassDef& row : builtinPasses()) {
    if (!row.splitByLightGroup) continue;
    if (!hasLightGroupShare(row.term))
      throw std::logic_error("pass '" + row.name +
                             "' is split by light group, but its term is not");
    PassDef p = row;
    p.name = lightGroupPassName(row.name, group);
    p.passClass = PassClass::LightGroup;
    p.source = PassDef::Source::GroupTerm;
    p.splitByLightGroup = false;
    p.group = groupIndex;
    p.doc = "share of light group '" + group + "'";
    out.push_back(p);
  }
  return out;
}

}  // namespace pf
