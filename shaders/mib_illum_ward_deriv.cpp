// mib_illum_ward_deriv: mib_illum_ward with the brushing direction taken from
// the surface derivative dP/du (v = cross(N, u)).
#include "shaders/illumination.h"
#include "shaders/ward_lobe.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class MibIllumWardDeriv final : public IlluminationShader {
 public:
  MibIllumWardDeriv(const ShaderInputs& inputs, const ShaderBuildContext& build)
      : IlluminationShader(inputs, build),
        glossy_(inputs.get("glossy")),
        shinyU_(inputs.get("shiny_u")),
        shinyV_(inputs.get("shiny_v")) {}

  Color eval(ShadingContext& ctx) const override {
    const Vec3& N = ctx.hit.N;
    const Vec3 u = tangentFrameU(N, ctx.hit.dPdu, Vec3(0.f));
    WardLobe lobe(glossy_.color(ctx), shinyU_.scalar(ctx), shinyV_.scalar(ctx), u, cross(N, u));
    return illuminate(ctx, &lobe);
  }

 private:
  Input glossy_, shinyU_, shinyV_;
};

std::unique_ptr<Shader> create(const ShaderInputs& inputs, const ShaderBuildContext& build) {
  return std::make_unique<MibIllumWardDeriv>(inputs, build);
}

}  // namespace

const ShaderType& mibIllumWardDerivType() {
  static const ShaderType type{
      "mib_illum_ward_deriv",
      "Ward illumination with the brushing direction from the surface derivative dP/du.",
      illuminationParams({
          colorParam("glossy", Color(0.f, 0.f, 0.f, 0.f),
                     "Color of the glossy lobe (written to the specular pass)."),
          scalarParam("shiny_u", 0.f, "Shininess along dP/du (1 / slope); larger is narrower."),
          scalarParam("shiny_v", 0.f, "Shininess across dP/du; larger is narrower."),
      }),
      create,
  };
  return type;
}

}  // namespace pf
