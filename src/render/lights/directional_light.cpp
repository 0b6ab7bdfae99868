// Directional light: parallel light travelling along `direction`, from infinitely far.
#include <limits>

#include "render/lights/light_bases.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class DirectionalLight final : public SingleSampleLight {
 public:
  DirectionalLight(const LightInputs& in, const LightCommon& common)
      : SingleSampleLight(common), toLight_(-normalize(in.vector("direction"))) {}
  // No falloff: there is no finite distance.
  bool sample(const ShadingContext& ctx, int, LightSample& out) const override {
    return finishLightSample(ctx, common_, toLight_, std::numeric_limits<float>::infinity(),
                             common_.color, out);
  }

 private:
  Vec3 toLight_;
};

}  // namespace

const LightType& directionalLightType() {
  static const LightType type{
      .name = "directional",
      .summary = "Parallel light along `direction`, from infinitely far (no falloff).",
      .params = {vectorParam("direction", Vec3(0.f, -1.f, 0.f), positive(),
                             "the direction the light travels")},
      .create = createLightOf<DirectionalLight>,
  };
  return type;
}

}  // namespace pf
