// mib_illum_ward: Lambert plus Ward's anisotropic glossy lobe, brushing
// directions given explicitly in world space.
#include "shaders/illumination.h"
#include "shaders/ward_lobe.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class MibIllumWard final : public IlluminationShader {
 public:
  MibIllumWard(const ShaderInputs& inputs, const ShaderBuildContext& build)
      : IlluminationShader(inputs, build),
        glossy_(inputs.get("glossy")),
        shinyU_(inputs.get("shiny_u")),
        shinyV_(inputs.get("shiny_v")),
        u_(inputs.get("u")),
        v_(inputs.get("v")) {}

  Color eval(ShadingContext& ctx) const override {
    const Vec3& N = ctx.hit.N;
    // The given axes, made tangent and orthonormal; a missing u falls back to
    // dP/du, a missing v to cross(N, u).
    const Vec3 u = tangentFrameU(N, u_.vector(ctx), ctx.hit.dPdu);
    Vec3 v = v_.vector(ctx);
    v = v - N * dot(N, v) - u * dot(u, v);
    v = length(v) > 1e-4f ? normalize(v) : cross(N, u);
    WardLobe lobe(glossy_.color(ctx), shinyU_.scalar(ctx), shinyV_.scalar(ctx), u, v);
    return illuminate(ctx, &lobe);
  }

 private:
  Input glossy_, shinyU_, shinyV_, u_, v_;
};

std::unique_ptr<Shader> create(const ShaderInputs& inputs, const ShaderBuildContext& build) {
  return std::make_unique<MibIllumWard>(inputs, build);
}

}  // namespace

const ShaderType& mibIllumWardType() {
  static const ShaderType type{
      "mib_illum_ward",
      "Ward illumination: ambient, diffuse and an anisotropic glossy lobe along given axes.",
      illuminationParams({
          colorParam("glossy", Color(0.f, 0.f, 0.f, 0.f),
                     "Color of the glossy lobe (written to the specular pass)."),
          scalarParam("shiny_u", 0.f, "Shininess along u (1 / slope); larger is narrower."),
          scalarParam("shiny_v", 0.f, "Shininess along v (1 / slope); larger is narrower."),
          vectorParam("u", Vec3(0.f), "Brushing direction (world space, unit, tangent)."),
          vectorParam("v", Vec3(0.f), "Second tangent, perpendicular to u; 0 = cross(N, u)."),
      }),
      create,
  };
  return type;
}

}  // namespace pf
