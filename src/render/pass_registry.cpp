#include "render/pass_registry.h"

namespace pf {
namespace {

using S = PassDef::Source;
const std::vector<std::string> kRgba{"R", "G", "B", "A"};
const std::vector<std::string> kRgb{"R", "G", "B"};
const std::vector<std::string> kXyz{"X", "Y", "Z"};

PassDef lighting(const char* name, Term t, const char* doc) {
  return {name, kRgb, PassClass::Lighting, PixelType::Float, S::Term, t, DataField::Depth, -1, doc};
}
PassDef utility(const char* name, Term t, const char* doc) {
  return {name, kRgba, PassClass::Utility, PixelType::Float, S::Term, t, DataField::Depth, -1, doc};
}
PassDef data(const char* name, std::vector<std::string> ch, DataField f, const char* doc) {
  return {name, std::move(ch), PassClass::Data, PixelType::Float, S::Data, Term::Ambient, f, -1,
          doc};
}

}  // namespace

const std::vector<PassDef>& builtinPasses() {
  static const std::vector<PassDef> passes{
      {"beauty", kRgba, PassClass::Beauty, PixelType::Float, S::Beauty, Term::Ambient,
       DataField::Depth, -1,
       "RGB: the sum of the lighting passes in this table's order; A: pixel coverage"},
      lighting("ambient", Term::Ambient, "ambience x ambient of the illumination shaders"),
      lighting("diffuse", Term::Diffuse, "direct diffuse light, summed over lights"),
      lighting("specular", Term::Specular, "direct specular/glossy highlights, summed over lights"),
      lighting("indirect", Term::Indirect, "final-gather irradiance x diffuse"),
      lighting("glossy_reflection", Term::GlossyReflection,
               "what mib_glossy_reflection adds on top of its base material"),
      lighting("glossy_refraction", Term::GlossyRefraction,
               "what mib_glossy_refraction adds on top of its top material"),
      lighting("emission", Term::Emission,
               "results of materials that are not illumination shaders (textures, occlusion)"),
      lighting("background", Term::Background, "the environment seen directly by the camera"),
      utility("occlusion", Term::Occlusion, "mib_amb_occlusion (reflective off) at camera hits"),
      utility("reflection_occlusion", Term::ReflectionOcclusion,
              "mib_amb_occlusion (reflective on) at camera hits"),
      utility("bent_normal", Term::BentNormal,
              "bent normals encoded (b + 1) / 2, occlusion in alpha"),
      data("depth", {"Z"}, DataField::Depth,
           "camera-space distance along the view axis; 0 where no surface"),
      data("N", kXyz, DataField::Normal, "world-space shading normal, facing the camera"),
      data("P", kXyz, DataField::Position, "world-space position; 0 where no surface"),
      data("uv", {"U", "V"}, DataField::Uv, "surface uv coordinates"),
      data("instance_id", {"id"}, DataField::InstanceId,
           "1 + index of the instance in the scene file; 0 = none"),
      data("material_id", {"id"}, DataField::MaterialId,
           "1 + index of the material (scene materials, then OBJ materials); 0 = none"),
  };
  return passes;
}

const PassDef* findBuiltinPass(const std::string& name) {
  for (const PassDef& p : builtinPasses())
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<PassDef> lightGroupPasses(const std::string& group, int groupIndex) {
  std::vector<PassDef> out;
  for (Term t : {Term::Diffuse, Term::Specular}) {
    PassDef p = *findBuiltinPass(t == Term::Diffuse ? "diffuse" : "specular");
    p.name += "_" + group;
    p.passClass = PassClass::LightGroup;
    p.source = PassDef::Source::GroupTerm;
    p.group = groupIndex;
    p.doc = "share of light group '" + group + "'";
    out.push_back(p);
  }
  return out;
}

}  // namespace pf
