// mib_illum_phong: Lambert plus a Phong highlight around the mirror direction.
#include "shaders/illumination.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class PhongLobe final : public SpecularLobe {
 public:
  PhongLobe(const Color& specular, float exponent, const Vec3& mirror)
      : specular_(specular), exponent_(exponent), R_(mirror) {}
  Color eval(const LobeGeometry& g) const override {
    float c = dot(R_, g.L);
    return c > 0.f ? specular_ * std::pow(c, exponent_) : Color();
  }

 private:
  Color specular_;
  float exponent_;
  Vec3 R_;
};

class MibIllumPhong final : public IlluminationShader {
 public:
  MibIllumPhong(const ShaderInputs& inputs, const ShaderBuildContext& build)
      : IlluminationShader(inputs, build),
        specular_(inputs.get("specular")),
        exponent_(inputs.get("exponent")) {}

  Color eval(ShadingContext& ctx) const override {
    PhongLobe lobe(specular_.color(ctx), exponent_.scalar(ctx), reflect(ctx.hit.I, ctx.hit.N));
    return illuminate(ctx, &lobe);
  }

 private:
  Input specular_, exponent_;
};

std::unique_ptr<Shader> create(const ShaderInputs& inputs, const ShaderBuildContext& build) {
  return std::make_unique<MibIllumPhong>(inputs, build);
}

}  // namespace

const ShaderType& mibIllumPhongType() {
  static const ShaderType type{
      "mib_illum_phong",
      "Phong illumination: ambient, diffuse and a specular highlight over a light list.",
      illuminationParams({
          colorParam("specular", Color(0.f, 0.f, 0.f, 0.f), "Color of the highlight."),
          scalarParam("exponent", 0.f,
                      "Phong exponent on dot(R, L); larger values give a smaller highlight."),
      }),
      create,
  };
  return type;
}

}  // namespace pf
