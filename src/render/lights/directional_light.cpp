// Directional light: parallel light travelling along `direction`, from infinitely far.
#include <limits>

#include "render/lights/light_types.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class DirectionalLight final : public Light {
 public:
  DirectionalLight(const LightDesc& desc, const LightCommon& common)
      : common_(common), toLight_(-normalize(desc.direction)) {}
  int sampleCount() const override { return 1; }
  // No falloff: there is no finite distance.
  bool sample(const ShadingContext& ctx, int, LightSample& out) const override {
    return finishLightSample(ctx, common_, toLight_, std::numeric_limits<float>::infinity(),
                             common_.color, out);
  }

 private:
  LightCommon common_;
  Vec3 toLight_;
};

}  // namespace

std::unique_ptr<Light> makeDirectionalLight(const LightDesc& desc, const LightCommon& common) {
  if (length(desc.direction) <= 0.f) throwLightError(desc, "direction must not be zero");
  return std::make_unique<DirectionalLight>(desc, common);
}

}  // namespace pf
