// The built-in light types, in the order `passforge lights` and
// docs/light-reference.md list them. Adding one: its file x_light.cpp (globbed by
// src/render/CMakeLists.txt), its declaration and its entry here, then regenerate
// docs/light-reference.md (passforge lights --markdown).
#include "render/lights/light_registry.h"

namespace pf {

// Each is defined in its own file, x_light.cpp.
const LightType &pointLightType(), &spotLightType(), &directionalLightType(), &rectLightType(),
    &discLightType(), &sphereLightType(), &userLightType();

const LightRegistry& builtinLights() {
  static const LightRegistry registry({&pointLightType(), &spotLightType(), &directionalLightType(),
                                       &rectLightType(), &discLightType(), &sphereLightType(),
                                       &userLightType()});
  return registry;
}

}  // namespace pf
