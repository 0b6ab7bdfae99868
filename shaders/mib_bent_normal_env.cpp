// mib_bent_normal_env: environment lighting along a (usually baked) bent
// normal, scaled by its occlusion. No rays are traced: the environment is
// looked up along the decoded direction.
#include <fmt/core.h>

#include "core/error.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

enum class Space : int { None = 0, Matrix = 1, World = 2, Camera = 3, Object = 4 };

class MibBentNormalEnv final : public Shader {
 public:
  explicit MibBentNormalEnv(const ShaderInputs& in)
      : bentNormals_(in.get("bent_normals")),
        occlusionInAlpha_(in.get("occlusion_in_alpha").boolean()),
        occlusion_(in.get("occlusion")),
        strength_(in.get("strength")),
        environment_(in.get("environment").link),
        space_(static_cast<Space>(in.get("coordinate_space").integer())),
        envSamples_(in.get("env_samples").integer()),
        spread_(in.get("samples_spread")),
        matrix_(in.get("matrix").value.matrix) {}

  Color eval(ShadingContext& ctx) const override {
    float strength = strength_.scalar(ctx);
    if (strength == 0.f) return Color(0.f, 0.f, 0.f, 1.f);
    const Color encoded = bentNormals_.color(ctx);
    if (occlusionInAlpha_) strength *= encoded.a;
    const Vec3 n(encoded.r * 2.f - 1.f, encoded.g * 2.f - 1.f, encoded.b * 2.f - 1.f);
    Vec3 b = toWorld(ctx, normalize(n));
    if (b == Vec3(0.f)) b = ctx.hit.N;  // no direction encoded (0.5 gray): the normal

    Color env;
    if (envSamples_ <= 1) {
      env = lookup(ctx, b);
    } else {
      const float spread = spread_.scalar(ctx);
      const uint32_t n = static_cast<uint32_t>(envSamples_);
      for (uint32_t i = 0; i < n; ++i) {
        // A 3D point: two stratified dimensions and a decorrelated third.
        const Vec2 xy = ctx.sample2D(nodeId(), SamplePurpose::Environment, i, n);
        const float z = ctx.sample1D(nodeId() ^ 0x7a7a7a7aull, SamplePurpose::Environment, i, n);
        const Vec3 u(xy.x - 0.5f, xy.y - 0.5f, z - 0.5f);
        Vec3 d = normalize(b + u * spread);
        env += lookup(ctx, d == Vec3(0.f) ? b : d);
      }
      env = env / static_cast<float>(n);
    }
    const Color occlusion = occlusion_.color(ctx);
    return Color(env.r * occlusion.r * strength, env.g * occlusion.g * strength,
                 env.b * occlusion.b * strength, 1.f);
  }

 private:
  Color lookup(ShadingContext& ctx, const Vec3& dir) const {
    return ctx.scene().environment(ctx, dir, environment_);
  }

  // The decoded direction from coordinate_space to world space.
  Vec3 toWorld(const ShadingContext& ctx, const Vec3& n) const {
    switch (space_) {
      case Space::None:
      case Space::World:
        return n;
      case Space::Matrix:
        return normalize(transformDir(matrix_, n));
      case Space::Camera:
        // cameraToWorld for a normal is the inverse transpose, i.e. worldToCamera's transpose.
        return normalize(transformNormal(ctx.scene().worldToCamera(), n));
      case Space::Object:
        return normalize(transformNormal(ctx.hit.worldToObject, n));
    }
    return n;
  }

  Input bentNormals_;
  bool occlusionInAlpha_;
  Input occlusion_, strength_;
  const Shader* environment_;
  Space space_;
  int envSamples_;
  Input spread_;
  Mat4 matrix_;
};

std::unique_ptr<Shader> create(const ShaderInputs& inputs, const ShaderBuildContext&) {
  // coordinate_space and env_samples are in their table ranges (ShaderInputs checks them).
  return std::make_unique<MibBentNormalEnv>(inputs);
}

}  // namespace

const ShaderType& mibBentNormalEnvType() {
  static const ShaderType type{
      "mib_bent_normal_env",
      "Environment light along a baked bent normal, times its occlusion and a strength.",
      {
          colorParam("bent_normals", Color(0.f, 0.f, 0.f, 1.f),
                     "Bent normal encoded (b + 1) / 2, usually a texture_lookup of a bake "
                     "(data, raw) or a mib_amb_occlusion in output mode 2-4."),
          booleanParam("occlusion_in_alpha", true,
                       "The occlusion is in the alpha of bent_normals (strength is multiplied "
                       "by it)."),
          colorParam("occlusion", Color(1.f, 1.f, 1.f, 1.f),
                     "A separate occlusion multiplier, for bakes without occlusion in alpha."),
          scalarParam("strength", 0.2f, "Multiplier of the effect; 0 returns black."),
          shaderParam("environment",
                      "Environment node to look up; none: the material's environment, else the "
                      "scene environment."),
          integerParam("coordinate_space", 2, {0, 4},
                       "Space of the bent normal: 0 none (taken as world), 1 by `matrix`, "
                       "2 world, 3 camera, 4 object (as output_mode of mib_amb_occlusion)."),
          integerParam("env_samples", 1, {0, 65536},
                       "Environment lookups; <= 1 one lookup along the bent normal."),
          scalarParam("samples_spread", 0.f,
                      "Spread of the lookups around the bent normal: 0 a single direction, 1 "
                      "the whole hemisphere."),
          transformParam("matrix",
                         "Applied to the decoded direction when coordinate_space is 1 "
                         "(row-vector convention)."),
      },
      create,
  };
  return type;
}

}  // namespace pf
