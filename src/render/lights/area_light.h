// Shared by the area lights: `samples` points per shaded point from the
// deterministic sampler, each a point light of the full intensity (the
// illumination shader averages them), weighted by the emitter's cosine for
// flat one-sided emitters.
#pragma once

#include "render/lights/light_common.h"

namespace pf {

class AreaLight : public Light {
 public:
  AreaLight(const LightCommon& common, int samples) : common_(common), samples_(samples) {}
  int sampleCount() const override { return samples_; }
  bool sample(const ShadingContext& ctx, int index, LightSample& out) const override;

 protected:
  // A point on the light for the unit-square sample `u`, seen from `P`, with
  // the emitter's weight toward P (cosine for flat lights; 0 = faces away).
  virtual Vec3 pointOnLight(const Vec3& P, Vec2 u, float& weight) const = 0;

 private:
  LightCommon common_;
  int samples_;
};

// The emitter cosine of a one-sided flat light with unit normal `n` at `point`, seen from P.
inline float flatEmitterCosine(const Vec3& n, const Vec3& point, const Vec3& P) {
  return std::max(0.f, dot(n, normalize(P - point)));
}

}  // namespace pf
