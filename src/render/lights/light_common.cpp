// What every light shares: color, falloff, the shadow test and its id.
#include "render/lights/light_common.h"

#include <fmt/core.h>

#include "core/error.h"
#include "shading/shading_context.h"

namespace pf {

Falloff Falloff::fromDesc(const LightDesc& desc) {
  Falloff f;
  if (desc.falloff == "none" || desc.falloff.empty()) {
    f.mode_ = Mode::None;
  } else if (desc.falloff == "inverse_square") {
    f.mode_ = Mode::InverseSquare;
  } else if (desc.falloff == "linear") {
    f.mode_ = Mode::Linear;
    f.start_ = desc.falloffStart;
    f.stop_ = desc.falloffStop;
    if (!(f.stop_ > f.start_) || f.start_ < 0.f)
      throwLightError(desc, fmt::format("linear falloff needs 0 <= falloff_start < falloff_stop "
                                        "(got {} and {})",
                                        f.start_, f.stop_));
  } else {
    throwLightError(
        desc, fmt::format("unknown falloff '{}' (none, inverse_square, linear)", desc.falloff));
  }
  return f;
}

float Falloff::at(float distance) const {
  switch (mode_) {
    case Mode::None:
      return 1.f;
    case Mode::InverseSquare:
      return 1.f / std::max(distance * distance, 1e-12f);
    case Mode::Linear:
      if (distance <= start_) return 1.f;
      if (distance >= stop_) return 0.f;
      return (stop_ - distance) / (stop_ - start_);
  }
  return 1.f;
}

bool finishLightSample(const ShadingContext& ctx, const LightCommon& light, const Vec3& dir,
                       float distance, const Color& color, LightSample& out) {
  out.direction = dir;
  out.distance = distance;
  out.dotNL = dot(ctx.hit.N, dir);
  // Below the surface the shader skips the sample anyway: spare the shadow ray.
  if (out.dotNL <= 0.f || color.isBlack()) return false;
  const SceneServices& scene = ctx.scene();
  // The shortened distance keeps the light's own geometry (if any) from shadowing.
  if (light.castsShadows && scene.shadowsEnabled() &&
      scene.occluded(ctx.spawnOrigin(dir), dir, distance * (1.f - 1e-4f)))
    return false;
  out.color = color;
  out.color.a = 1.f;
  return true;
}

void throwLightError(const LightDesc& desc, const std::string& what) {
  throw InputError(desc.where, fmt::format("light '{}': {}", desc.name, what));
}

}  // namespace pf
