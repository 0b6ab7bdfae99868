// Point light: all directions from one position.
#include "render/lights/light_bases.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class PointLight final : public SingleSampleLight {
 public:
  PointLight(const LightInputs& in, const LightCommon& common)
      : SingleSampleLight(common), position_(in.vector("position")) {}
  bool sample(const ShadingContext& ctx, int, LightSample& out) const override {
    const Vec3 d = position_ - ctx.hit.P;
    const float distance = length(d);
    if (distance <= 0.f) return false;
    return finishLightSample(ctx, common_, d / distance, distance,
                             common_.color * common_.falloff.at(distance), out);
  }

 private:
  Vec3 position_;
};

}  // namespace

const LightType& pointLightType() {
  static const LightType type{
      .name = "point",
      .summary = "All directions from one position.",
      .params = withFalloff({vectorParam("position", Vec3(0.f), "where the light is")}),
      .create = createLightOf<PointLight>,
  };
  return type;
}

}  // namespace pf
