// User light: the color comes from a shader evaluated at the shaded point
// (e.g. mib_amb_occlusion as an ambient "light"); it arrives along N, so
// dot(N, L) = 1, and casts no shadow rays of its own.
#include <fmt/core.h>

#include "render/lights/light_bases.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class UserLight final : public SingleSampleLight {
 public:
  UserLight(const LightCommon& common, const Shader& shader)
      : SingleSampleLight(common), shader_(shader) {}
  bool sample(const ShadingContext& ctx, int, LightSample& out) const override {
    // The light's shader must not write lighting passes; its utility passes
    // (an occlusion shader's occlusion / bent normal) reach the camera hit's.
    if (ctx.insideUserLight) return false;
    ShadingContext local = ctx;
    local.insideUserLight = true;
    TermSink* outer = ctx.termSink();
    TermSink scratch;
    const Term utility[] = {Term::Occlusion, Term::ReflectionOcclusion, Term::BentNormal};
    if (outer)
      for (Term t : utility) scratch.set(t, outer->get(t));
    local.setTermSink(outer ? &scratch : nullptr);
    const Color c = shader_.eval(local);
    if (outer)
      for (Term t : utility) outer->set(t, scratch.get(t));
    out.color = Color(c.r * common_.color.r, c.g * common_.color.g, c.b * common_.color.b, 1.f);
    out.direction = ctx.hit.N;
    out.distance = 0.f;
    out.dotNL = 1.f;
    return !out.color.isBlack();
  }

 private:
  const Shader& shader_;
};

void requireShader(const LightInputs& in) {
  if (in.string("shader").empty())
    in.fail("shader",
            "a user light needs \"shader\": the shader node that computes its light (e.g. a "
            "mib_amb_occlusion)");
}

}  // namespace

const LightType& userLightType() {
  static const LightType type{
      .name = "user",
      .summary =
          "Light computed by a shader node at the shaded point (e.g. `mib_amb_occlusion` "
          "as an ambient light); it arrives along the normal and casts no shadow rays.",
      .params = {shaderParam("shader",
                             "required: the shader node that computes the light; it must not "
                             "evaluate lights itself")},
      .check = requireShader,
      .create = [](const LightInputs& in, const LightBuild& build) -> std::unique_ptr<Light> {
        const std::string& name = in.string("shader");
        const Shader* shader = build.findShader ? build.findShader(name) : nullptr;
        if (!shader) in.fail("shader", fmt::format("unknown shader '{}'", name));
        return std::make_unique<UserLight>(build.common, *shader);
      },
  };
  return type;
}

}  // namespace pf
