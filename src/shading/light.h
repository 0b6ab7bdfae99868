// Light seam: what an illumination shader needs from a light, and what every
// light type shares (color, falloff, the shadow test, the id of its patterns).
#pragma once

#include <cstdint>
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
  // Samples first .. first + count - 1 (count <= kSampleBatch) into out[k], lit[k] being
  // what sample() returns for each. Default: one by one; area lights trace the batch's
  // shadow rays as one packet.
  static constexpr int kSampleBatch = 16;
  virtual void sampleBatch(const ShadingContext& ctx, int first, int count, LightSample* out,
                           bool* lit) const;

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

class LightInputs;

// Intensity over distance: none (mental ray's default), inverse square, or a
// linear ramp from 1 at `start` to 0 at `stop`.
class Falloff {
 public:
  enum class Mode { None, InverseSquare, Linear };
  // From the `falloff` rows (falloffParams()); None for a type without them.
  static Falloff fromInputs(const LightInputs& inputs);
  float at(float distance) const;
  // at(distance[k]) into out[k] for k < count, the same bits, in one loop per mode.
  void atEach(const float* distance, int count, float* out) const;
  Mode mode() const { return mode_; }

 private:
  Mode mode_ = Mode::None;
  float start_ = 0.f, stop_ = 0.f;
};

struct LightCommon {
  Color color;  // color * intensity in the working space, alpha 1
  Falloff falloff;
  bool castsShadows = true;
  uint64_t sampleId = 0;  // stable per light (a fixed hash of its name)
};

// Completes a sample toward `dir` (unit) at `distance` carrying `color`:
// fills `out` and returns true unless the light is below the surface, black,
// or blocked (when the light and the options allow shadows).
bool finishLightSample(const ShadingContext& ctx, const LightCommon& light, const Vec3& dir,
                       float distance, const Color& color, LightSample& out);
// Whether a light's samples at ctx test for shadows (the light and the options allow them),
// and how far a shadow ray toward a sample at `distance` reaches.
bool castsShadowRays(const ShadingContext& ctx, const LightCommon& light);
// Shortened, so the light's own geometry (if any) does not shadow it.
inline float shadowRayLength(float distance) {
  return distance * (1.f - 1e-4f);
}

}  // namespace pf
