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
  // The points on the light from one sampler call; distances, directions and weights in
  // vectorized loops; the lit samples' shadow rays as one packet.
  void sampleBatch(const ShadingContext& ctx, int first, int count, LightSample* out,
                   bool* lit) const final;

 protected:
  // The points on the light for the unit-square samples u[0..count), seen from P, one
  // coordinate per array (so the batch's loops vectorize).
  virtual void pointsOnLight(const Vec3& P, const Vec2* u, int count, float* x, float* y,
                             float* z) const = 0;
  // A one-sided flat emitter's unit normal: its samples are weighted by the cosine of
  // the normal toward the shaded point (0 = faces away). nullptr: no weight (spheres).
  virtual const Vec3* emitterNormal() const = 0;
  const Vec3& center() const { return center_; }

 private:
  LightCommon common_;
  int samples_;
  Vec3 center_;
};

// The `samples` row every area light has.
inline ParamDecl areaSamplesParam() {
  return integerParam("samples", 1, {1, 4096}, "shadow/area samples per shaded point");
}

}  // namespace pf
