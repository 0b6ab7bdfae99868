// passforge_emitter: a surface that glows. `emission` × `intensity` goes to the emission
// pass (and so into beauty) over an optional `base` material, e.g. the phong of an OBJ
// material with a non-black MTL `Ke`, which is how the Cornell box's lamp lights up.
// Camera, reflection and refraction rays see the glow. Final-gather rays do not: it is not
// a light, the scene's lights light the scene (examples/cornell.json has a rect light at
// the lamp), and a small bright patch seen by gather rays would count the lamp twice and
// scatter fireflies over every wall.
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class Emitter final : public Shader {
 public:
  explicit Emitter(const ShaderInputs& in)
      : emission_(in.get("emission")),
        intensity_(in.get("intensity")),
        base_(in.get("base").link) {}

  Color eval(ShadingContext& ctx) const override {
    if (ctx.insideFinalGather) return base_ ? base_->eval(ctx) : Color(0.f, 0.f, 0.f, 1.f);
    Color glow = emission_.color(ctx) * intensity_.scalar(ctx);
    glow.a = 1.f;
    ctx.addTerm(Term::Emission, glow);
    if (!base_) return glow;
    const Color base = base_->eval(ctx);
    // A base that reports no terms of its own (a texture) lands in emission, as it would
    // as a material.
    if (!base_->writesLightingTerms())
      ctx.addTerm(Term::Emission, Color(base.r, base.g, base.b, 0.f));
    return Color(base.r + glow.r, base.g + glow.g, base.b + glow.b, 1.f);
  }
  bool writesLightingTerms() const override { return true; }

 private:
  Input emission_, intensity_;
  const Shader* base_;
};

std::unique_ptr<Shader> create(const ShaderInputs& inputs, const ShaderBuildContext&) {
  return std::make_unique<Emitter>(inputs);
}

}  // namespace

const ShaderType& passforgeEmitterType() {
  static const ShaderType type{
      "passforge_emitter",
      "A glowing surface: emission x intensity into the emission pass, over an optional base "
      "material.",
      {
          colorParam("emission", Color(0.f, 0.f, 0.f, 1.f),
                     "Emitted radiance (scene color space; MTL `Ke` for OBJ materials)."),
          scalarParam("intensity", 1.f, nonNegative(), "Multiplier of `emission`."),
          shaderParam("base", "The material under the glow (its passes as usual); none: black."),
      },
      create,
  };
  return type;
}

}  // namespace pf
