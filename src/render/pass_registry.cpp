// The table of built-in passes.
#include "render/pass_registry.h"

#include <stdexcept>

namespace pf {
namespace {

using S = PassDef::Source;
const std::vector<std::string> kRgba{"R", "G", "B", "A"};
const std::vector<std::string> kRgb{"R", "G", "B"};
const std::vector<std::string> kXyz{"X", "Y", "Z"};

}  // namespace

const std::vector<PassDef>& builtinPasses() {
  // Lighting rows are in the order beauty sums them; the Term enum lists the
  // lighting terms in the same order (pass_registry_test checks the tie).
  static const std::vector<PassDef> passes{
      {.name = "beauty",
       .channels = kRgba,
       .passClass = PassClass::Beauty,
       .defaultType = PixelType::Float,
       .source = S::Beauty,
       .doc = "sum of the lighting passes below; A = pixel coverage"},
      {.name = "ambient",
       .channels = kRgb,
       .passClass = PassClass::Lighting,
       .defaultType = PixelType::Float,
       .source = S::Term,
       .term = Term::Ambient,
       .doc = "`ambience × ambient` of the illumination shaders"},
      {.name = "diffuse",
       .channels = kRgb,
       .passClass = PassClass::Lighting,
       .defaultType = PixelType::Float,
       .source = S::Term,
       .term = Term::Diffuse,
       .splitByLightGroup = true,
       .doc = "direct diffuse light, summed over lights"},
      {.name = "specular",
       .channels = kRgb,
       .passClass = PassClass::Lighting,
       .defaultType = PixelType::Float,
       .source = S::Term,
       .term = Term::Specular,
       .splitByLightGroup = true,
       .doc = "direct specular / glossy (Ward) highlights"},
      {.name = "indirect",
       .channels = kRgb,
       .passClass = PassClass::Lighting,
       .defaultType = PixelType::Float,
       .source = S::Term,
       .term = Term::Indirect,
       .doc = "final-gather irradiance × diffuse"},
      {.name = "glossy_reflection",
       .channels = kRgb,
       .passClass = PassClass::Lighting,
       .defaultType = PixelType::Float,
       .source = S::Term,
       .term = Term::GlossyReflection,
       .doc = "what `mib_glossy_reflection` adds on its base material"},
      {.name = "glossy_refraction",
       .channels = kRgb,
       .passClass = PassClass::Lighting,
       .defaultType = PixelType::Float,
       .source = S::Term,
       .term = Term::GlossyRefraction,
       .doc = "what `mib_glossy_refraction` adds on its top material (deep material included)"},
      {.name = "emission",
       .channels = kRgb,
       .passClass = PassClass::Lighting,
       .defaultType = PixelType::Float,
       .source = S::Term,
       .term = Term::Emission,
       .doc = "what glows: `passforge_emitter` (MTL `Ke`), and the result of a material that is "
              "not an illumination/glossy shader (a texture or `mib_amb_occlusion` used as the "
              "material)"},
      {.name = "background",
       .channels = kRgb,
       .passClass = PassClass::Lighting,
       .defaultType = PixelType::Float,
       .source = S::Term,
       .term = Term::Background,
       .doc = "the environment seen directly by camera rays (alpha 0 there)"},
      {.name = "occlusion",
       .channels = kRgba,
       .passClass = PassClass::Utility,
       .defaultType = PixelType::Float,
       .source = S::Term,
       .term = Term::Occlusion,
       .doc = "`mib_amb_occlusion` with `reflective` off, at camera hits, however it is wired"},
      {.name = "reflection_occlusion",
       .channels = kRgba,
       .passClass = PassClass::Utility,
       .defaultType = PixelType::Float,
       .source = S::Term,
       .term = Term::ReflectionOcclusion,
       .doc = "the same with `reflective` on"},
      {.name = "bent_normal",
       .channels = kRgba,
       .passClass = PassClass::Utility,
       .defaultType = PixelType::Float,
       .source = S::Term,
       .term = Term::BentNormal,
       .doc = "world-space bent normal of a `mib_amb_occlusion` with `reflective` off, in any "
              "`output_mode` (it has the probe directions anyway), encoded `(b + 1) / 2` like "
              "output mode 2, occlusion in A"},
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
    p.name += "_" + group;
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
