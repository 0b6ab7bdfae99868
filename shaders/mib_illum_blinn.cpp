// mib_illum_blinn: the Cook-Torrance highlight with one scalar ior, so the
// highlight keeps the specular color at every angle.
#include "shaders/illumination.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class BlinnLobe final : public SpecularLobe {
 public:
  BlinnLobe(const Color& specular, float roughness, float ior)
      : specular_(specular), roughness_(roughness), ior_(std::max(ior, 1.f)) {}
  Color eval(const LobeGeometry& g) const override {
    float dotVH;
    const float term = microfacetTerm(g, roughness_, dotVH);
    if (term <= 0.f) return Color();
    return specular_ * (term * dielectricFresnel(dotVH, ior_));
  }

 private:
  Color specular_;
  float roughness_;
  float ior_;
};

class MibIllumBlinn final : public IlluminationShader {
 public:
  MibIllumBlinn(const ShaderInputs& inputs, const ShaderBuildContext& build)
      : IlluminationShader(inputs, build),
        specular_(inputs.get("specular")),
        roughness_(inputs.get("roughness")),
        ior_(inputs.get("ior")) {}

  Color eval(ShadingContext& ctx) const override {
    BlinnLobe lobe(specular_.color(ctx), roughness_.scalar(ctx), ior_.scalar(ctx));
    return illuminate(ctx, &lobe);
  }

 private:
  Input specular_, roughness_, ior_;
};

std::unique_ptr<Shader> create(const ShaderInputs& inputs, const ShaderBuildContext& build) {
  return std::make_unique<MibIllumBlinn>(inputs, build);
}

}  // namespace

const ShaderType& mibIllumBlinnType() {
  static const ShaderType type{
      "mib_illum_blinn",
      "Blinn illumination: the Cook-Torrance highlight with one ior (no color shift).",
      illuminationParams({
          colorParam("specular", Color(0.f, 0.f, 0.f, 0.f), "Color of the highlight."),
          scalarParam("roughness", 0.f,
                      "Mean microfacet slope (Beckmann m); larger is wider. 0 = no highlight."),
          scalarParam("ior", 0.f,
                      "Index of refraction; values below 1 act as 1 (which reflects nothing)."),
      }),
      create,
  };
  return type;
}

}  // namespace pf
