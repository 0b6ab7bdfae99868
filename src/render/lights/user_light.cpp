// User light: the color comes from a shader evaluated at the shaded point
// (e.g. mib_amb_occlusion as an ambient "light"); it arrives along N, so
// dot(N, L) = 1, and casts no shadow rays of its own.
#include "render/lights/light_types.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class UserLight final : public Light {
 public:
  UserLight(const LightCommon& common, const Shader& shader) : common_(common), shader_(shader) {}
  int sampleCount() const override { return 1; }
  bool sample(const ShadingContext& ctx, int, LightSample& out) const override {
    // The light's shader must not write lighting passes; its utility passes
    // (an occlusion shader's occlusion / bent normal) reach the camera hit's.
    ShadingContext local = ctx;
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
  LightCommon common_;
  const Shader& shader_;
};

}  // namespace

std::unique_ptr<Light> makeUserLight(const LightDesc&, const LightCommon& common,
                                     const Shader& shader) {
  return std::make_unique<UserLight>(common, shader);
}

}  // namespace pf
