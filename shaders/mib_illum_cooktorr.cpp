// mib_illum_cooktorr: Lambert plus a Cook-Torrance microfacet highlight with a
// Fresnel factor per color channel (one ior each), so the highlight color
// shifts with the angle.
#include "shaders/illumination.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class CookTorranceLobe final : public SpecularLobe {
 public:
  CookTorranceLobe(const Color& specular, float roughness, const Color& ior)
      : specular_(specular), roughness_(roughness) {
    for (int c = 0; c < 3; ++c) ior_[c] = std::max(ior[c], 1.f);  // below 1 clamps to 1
  }
  Color eval(const LobeGeometry& g) const override {
    float dotVH;
    const float term = microfacetTerm(g, roughness_, dotVH);
    if (term <= 0.f) return Color();
    return Color(specular_.r * term * dielectricFresnel(dotVH, ior_[0]),
                 specular_.g * term * dielectricFresnel(dotVH, ior_[1]),
                 specular_.b * term * dielectricFresnel(dotVH, ior_[2]), 0.f);
  }

 private:
  Color specular_;
  float roughness_;
  float ior_[3];
};

class MibIllumCookTorr final : public IlluminationShader {
 public:
  MibIllumCookTorr(const ShaderInputs& inputs, const ShaderBuildContext& build)
      : IlluminationShader(inputs, build),
        specular_(inputs.get("specular")),
        roughness_(inputs.get("roughness")),
        ior_(inputs.get("ior")) {}

  Color eval(ShadingContext& ctx) const override {
    CookTorranceLobe lobe(specular_.color(ctx), roughness_.scalar(ctx), ior_.color(ctx));
    return illuminate(ctx, &lobe);
  }

 private:
  Input specular_, roughness_, ior_;
};

std::unique_ptr<Shader> create(const ShaderInputs& inputs, const ShaderBuildContext& build) {
  return std::make_unique<MibIllumCookTorr>(inputs, build);
}

}  // namespace

const ShaderType& mibIllumCookTorrType() {
  static const ShaderType type{
      "mib_illum_cooktorr",
      "Cook-Torrance illumination: a microfacet highlight whose color shifts with angle.",
      illuminationParams({
          colorParam("specular", Color(0.f, 0.f, 0.f, 0.f), "Multiplier of the highlight."),
          scalarParam("roughness", 0.f,
                      "Mean microfacet slope (Beckmann m); larger is wider. 0 = no highlight."),
          colorParam("ior", Color(0.f, 0.f, 0.f, 0.f),
                     "Index of refraction for red, green and blue; values below 1 act as 1 "
                     "(which reflects nothing)."),
      }),
      create,
  };
  return type;
}

}  // namespace pf
