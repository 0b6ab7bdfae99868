// Builds a render light from its scene description (called by the scene builder).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "scene/scene_desc.h"
#include "shading/light_type.h"

namespace pf {

class ColorManager;
class Shader;

struct LightBuildContext {
  // Converts the light color from the scene color space to the working space;
  // null: the color is taken as written.
  const ColorManager* color = nullptr;
  // The built shader node of a name, or null when there is none (user lights).
  std::function<const Shader*(const std::string& name)> findShader;
  int group = -1;                        // light-group index of desc.group(), -1 when none
  const LightRegistry* types = nullptr;  // null: builtinLights()
};

// Throws InputError (naming the light, at the offending value or desc.where)
// for an unknown type, a value its table refuses, or a user light without a
// known shader.
std::unique_ptr<Light> createLight(const LightDesc& desc, const LightBuildContext& ctx);

}  // namespace pf
