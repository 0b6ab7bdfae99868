// Rectangle area light: centered at `position`, edges `u_axis` and `v_axis`
// (full lengths), emitting on the side `direction` points to.
#include "render/lights/area_light.h"
#include "render/lights/light_types.h"

namespace pf {
namespace {

class RectLight final : public AreaLight {
 public:
  RectLight(const LightDesc& desc, const LightCommon& common, const Vec3& normal)
      : AreaLight(common, desc.samples),
        center_(desc.position),
        u_(desc.uAxis),
        v_(desc.vAxis),
        normal_(normal) {}

 protected:
  Vec3 pointOnLight(const Vec3& P, Vec2 s, float& weight) const override {
    const Vec3 point = center_ + (s.x - 0.5f) * u_ + (s.y - 0.5f) * v_;
    weight = flatEmitterCosine(normal_, point, P);
    return point;
  }

 private:
  Vec3 center_, u_, v_, normal_;
};

}  // namespace

std::unique_ptr<Light> makeRectLight(const LightDesc& desc, const LightCommon& common) {
  Vec3 normal = normalize(cross(desc.uAxis, desc.vAxis));
  if (normal == Vec3(0.f)) throwLightError(desc, "u_axis and v_axis span no area");
  // The plane's normal, on the side `direction` names.
  if (dot(normal, desc.direction) < 0.f) normal = -normal;
  return std::make_unique<RectLight>(desc, common, normal);
}

}  // namespace pf
