// Sphere area light: centered at `position`, `radius`, emitting in all
// directions. Samples are spread uniformly over the cone of directions the
// sphere covers, so every sample lands on the visible side (no cosine weight).
#include "core/sampling.h"
#include "render/lights/light_bases.h"

namespace pf {
namespace {

class SphereLight final : public AreaLight {
 public:
  SphereLight(const LightInputs& in, const LightCommon& common)
      : AreaLight(in, common), radius_(in.scalar("radius")) {}

 protected:
  void pointsOnLight(const Vec3& P, const Vec2* s, int count, float* x, float* y,
                     float* z) const override {
    for (int k = 0; k < count; ++k) {
      const Vec3 point = pointOnLight(P, s[k]);
      x[k] = point.x;
      y[k] = point.y;
      z[k] = point.z;
    }
  }
  const Vec3* emitterNormal() const override { return nullptr; }

 private:
  Vec3 pointOnLight(const Vec3& P, Vec2 s) const {
    const Vec3 w = center() - P;
    const float dc = length(w);
    if (dc <= radius_) return center() + radius_ * uniformSphere(s);  // inside: any point
    const float sin2Max = (radius_ * radius_) / (dc * dc);
    const float cosMax = std::sqrt(std::max(0.f, 1.f - sin2Max));
    const float cosTheta = 1.f - s.x * (1.f - cosMax);
    const float sinTheta = std::sqrt(std::max(0.f, 1.f - cosTheta * cosTheta));
    const float phi = 2.f * kPi * s.y;
    const Vec3 axis = w / dc;
    Vec3 t, b;
    orthonormalBasis(axis, t, b);
    const Vec3 dir =
        toWorld(Vec3(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta), t, b, axis);
    // Nearest intersection of the ray P + x dir with the sphere.
    const float along = dc * cosTheta;
    const float x =
        along - std::sqrt(std::max(0.f, radius_ * radius_ - dc * dc * sinTheta * sinTheta));
    return P + dir * x;
  }

  float radius_;
};

}  // namespace

const LightType& sphereLightType() {
  static const LightType type{
      .name = "sphere",
      .summary = "A sphere centered at `position`, emitting in all directions.",
      .params = withFalloff({
          vectorParam("position", Vec3(0.f), "the sphere's center"),
          scalarParam("radius", 0.5f, positive(), "the sphere's radius"),
          areaSamplesParam(),
      }),
      .create = createLightOf<SphereLight>,
  };
  return type;
}

}  // namespace pf
