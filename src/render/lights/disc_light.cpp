// Disc area light: centered at `position`, `radius`, facing `direction`.
#include "core/sampling.h"
#include "render/lights/light_bases.h"

namespace pf {
namespace {

class DiscLight final : public AreaLight {
 public:
  DiscLight(const LightInputs& in, const LightCommon& common)
      : AreaLight(in, common),
        normal_(normalize(in.vector("direction"))),
        radius_(in.scalar("radius")) {
    orthonormalBasis(normal_, t_, b_);
  }

 protected:
  void pointsOnLight(const Vec3&, const Vec2* s, int count, float* x, float* y,
                     float* z) const override {
    for (int k = 0; k < count; ++k) {
      const Vec2 d = concentricDisc(s[k]) * radius_;
      const Vec3 point = center() + d.x * t_ + d.y * b_;
      x[k] = point.x;
      y[k] = point.y;
      z[k] = point.z;
    }
  }
  const Vec3* emitterNormal() const override { return &normal_; }

 private:
  Vec3 normal_, t_, b_;
  float radius_;
};

}  // namespace

const LightType& discLightType() {
  static const LightType type{
      .name = "disc",
      .summary = "A one-sided disc centered at `position`, facing `direction`.",
      .params = withFalloff({
          vectorParam("position", Vec3(0.f), "the disc's center"),
          vectorParam("direction", Vec3(0.f, -1.f, 0.f), positive(), "the side the disc faces"),
          scalarParam("radius", 0.5f, positive(), "the disc's radius"),
          areaSamplesParam(),
      }),
      .create = createLightOf<DiscLight>,
  };
  return type;
}

}  // namespace pf
