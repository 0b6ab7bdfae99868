// mib_illum_lambert: ambient plus Lambertian diffuse over the light list.
#include "shaders/illumination.h"
#include "shading/shader.h"

namespace pf {
namespace {

class MibIllumLambert final : public IlluminationShader {
 public:
  using IlluminationShader::IlluminationShader;
  Color eval(ShadingContext& ctx) const override { return illuminate(ctx, nullptr); }
};

std::unique_ptr<Shader> create(const ShaderInputs& inputs, const ShaderBuildContext& build) {
  return std::make_unique<MibIllumLambert>(inputs, build);
}

}  // namespace

const ShaderType& mibIllumLambertType() {
  static const ShaderType type{
      "mib_illum_lambert",
      "Lambert illumination: ambient and diffuse over a light list.",
      illuminationParams({}),
      create,
  };
  return type;
}

}  // namespace pf
