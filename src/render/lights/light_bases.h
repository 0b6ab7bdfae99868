// The two bases the light types build on: a light of one sample per shaded
// point, and an area light of `samples` points, each a point light of the
// full intensity (the illumination shader averages them), weighted by the
// emitter's cosine for flat one-sided emitters.
#pragma once

#include "shading/light.h"
#include "shading/light_type.h"

namespace pf {

// Point, spot, directional and user lights.
class SingleSampleLight : public Light {
 public:
  explicit SingleSampleLight(const LightCommon& common) : common_(common) {}
  int sampleCount() const final { return 1; }

 protected:
  LightCommon common_;
};

// Rect, disc and sphere lights: the `samples` and `position` keys are read here.
class AreaLight : public Light {
 public:
  AreaLight(const LightInputs& in, const LightCommon& common)
      : common_(common), samples_(in.integer("samples")), center_(in.vector("position")) {}
  int sampleCount() const final { return samples_; }
  bool sample(const ShadingContext& ctx, int index, LightSample& out) const final;
  void sampleBatch(const ShadingContext& ctx, int first, int count, LightSample* out,
                   bool* lit) const final;

 protected:
  // A point on the light for the unit-square sample `u`, seen from `P`, with
  // the emitter's weight toward P (cosine for flat lights; 0 = faces away).
  virtual Vec3 pointOnLight(const Vec3& P, Vec2 u, float& weight) const = 0;
  const Vec3& center() const { return center_; }

 private:
  // The sample for the unit-square point `u` before its shadow test (unshadowedLightSample).
  bool unshadowedSample(const ShadingContext& ctx, Vec2 u, LightSample& out) const;

  LightCommon common_;
  int samples_;
  Vec3 center_;
};

// The `samples` row every area light has.
inline ParamDecl areaSamplesParam() {
  return integerParam("samples", 1, {1, 4096}, "shadow/area samples per shaded point");
}

// The emitter cosine of a one-sided flat light with unit normal `n` at `point`, seen from P.
inline float flatEmitterCosine(const Vec3& n, const Vec3& point, const Vec3& P) {
  return std::max(0.f, dot(n, normalize(P - point)));
}

}  // namespace pf
