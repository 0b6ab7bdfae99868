// What every light type shares: color, falloff, shadow test and the id that
// keys its sample patterns.
#pragma once

#include <cstdint>

#include "core/color.h"
#include "core/math.h"
#include "scene/scene_desc.h"
#include "shading/light.h"

namespace pf {

class ShadingContext;

// Intensity over distance: none (mental ray's default), inverse square, or a
// linear ramp from 1 at `start` to 0 at `stop`.
class Falloff {
 public:
  enum class Mode { None, InverseSquare, Linear };
  static Falloff fromDesc(const LightDesc& desc);  // throws InputError
  float at(float distance) const;
  Mode mode() const { return mode_; }

 private:
  Mode mode_ = Mode::None;
  float start_ = 0.f, stop_ = 0.f;
};

struct LightCommon {
  Color color;  // color * intensity in the working space, alpha 1
  Falloff falloff;
  bool castsShadows = true;
  uint64_t sampleId = 0;  // stable per light (hash of its name)
};

// Completes a sample toward `dir` (unit) at `distance` carrying `color`:
// fills `out` and returns true unless the light is below the surface, black,
// or blocked (when the light and the options allow shadows).
bool finishLightSample(const ShadingContext& ctx, const LightCommon& light, const Vec3& dir,
                       float distance, const Color& color, LightSample& out);

// The error every light-shape check throws.
[[noreturn]] void throwLightError(const LightDesc& desc, const std::string& what);

}  // namespace pf
