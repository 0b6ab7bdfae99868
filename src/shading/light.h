// Light seam: what an illumination shader needs from a light.
#pragma once

#include <string>

#include "core/color.h"
#include "core/math.h"

namespace pf {

class ShadingContext;

struct LightSample {
  Color color;     // color * intensity * falloff * shadow transmission
  Vec3 direction;  // unit, from the shaded point toward the light
  float distance = 0.f;
  float dotNL = 0.f;  // dot(N, direction)
};

class Light {
 public:
  virtual ~Light() = default;
  // Samples per shaded point (1 for point/spot/directional, n for area lights).
  virtual int sampleCount() const = 0;
  // Sample `index` of sampleCount() at the context's point, shadows included.
  // Returns false when the light cannot reach the point (behind it, outside
  // the cone, fully shadowed ...).
  virtual bool sample(const ShadingContext& ctx, int index, LightSample& out) const = 0;

  const std::string& name() const { return name_; }
  int group() const { return group_; }  // light-group index, -1 when none
  void setIdentity(std::string name, int group) {
    name_ = std::move(name);
    group_ = group;
  }

 private:
  std::string name_;
  int group_ = -1;
};

}  // namespace pf
