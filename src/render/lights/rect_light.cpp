// Rectangle area light: centered at `position`, edges `u_axis` and `v_axis`
// (full lengths), emitting on the side `direction` points to.
#include "render/lights/light_bases.h"

namespace pf {
namespace {

class RectLight final : public AreaLight {
 public:
  RectLight(const LightInputs& in, const LightCommon& common)
      : AreaLight(in, common),
        u_(in.vector("u_axis")),
        v_(in.vector("v_axis")),
        normal_(normalize(cross(u_, v_))) {
    // The plane's normal, on the side `direction` names.
    if (dot(normal_, in.vector("direction")) < 0.f) normal_ = -normal_;
  }

 protected:
  void pointsOnLight(const Vec3&, const Vec2* s, int count, float* x, float* y,
                     float* z) const override {
    // center + (s.x - 0.5) u + (s.y - 0.5) v, one coordinate at a time, in Imath's order.
    const Vec3& c = center();
    for (int k = 0; k < count; ++k) {
      const float a = s[k].x - 0.5f, b = s[k].y - 0.5f;
      x[k] = c.x + a * u_.x + b * v_.x;
      y[k] = c.y + a * u_.y + b * v_.y;
      z[k] = c.z + a * u_.z + b * v_.z;
    }
  }
  const Vec3* emitterNormal() const override { return &normal_; }

 private:
  Vec3 u_, v_, normal_;
};

void checkArea(const LightInputs& in) {
  if (cross(in.vector("u_axis"), in.vector("v_axis")).length() == 0.f)
    in.fail("v_axis", "u_axis and v_axis are parallel: the rectangle has no area");
}

}  // namespace

const LightType& rectLightType() {
  static const LightType type{
      .name = "rect",
      .summary = "A one-sided rectangle centered at `position`, emitting toward `direction`.",
      .params = withFalloff({
          vectorParam("position", Vec3(0.f), "the rectangle's center"),
          vectorParam("direction", Vec3(0.f, -1.f, 0.f), positive(),
                      "the side the rectangle emits to"),
          vectorParam("u_axis", Vec3(1.f, 0.f, 0.f), positive(), "an edge vector, full length"),
          vectorParam("v_axis", Vec3(0.f, 0.f, 1.f), positive(),
                      "the other edge vector, full length; not parallel to `u_axis`"),
          areaSamplesParam(),
      }),
      .check = checkArea,
      .create = createLightOf<RectLight>,
  };
  return type;
}

}  // namespace pf
