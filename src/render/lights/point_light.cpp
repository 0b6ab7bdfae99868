// Point light: all directions from one position.
#include "render/lights/light_types.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class PointLight final : public Light {
 public:
  PointLight(const LightDesc& desc, const LightCommon& common)
      : common_(common), position_(desc.position) {}
  int sampleCount() const override { return 1; }
  bool sample(const ShadingContext& ctx, int, LightSample& out) const override {
    const Vec3 d = position_ - ctx.hit.P;
    const float distance = length(d);
    if (distance <= 0.f) return false;
    return finishLightSample(ctx, common_, d / distance, distance,
                             common_.color * common_.falloff.at(distance), out);
  }

 private:
  LightCommon common_;
  Vec3 position_;
};

}  // namespace

std::unique_ptr<Light> makePointLight(const LightDesc& desc, const LightCommon& common) {
  return std::make_unique<PointLight>(desc, common);
}

}  // namespace pf
