// The built-in light types, in the order `passforge lights` and
// docs/light-reference.md list them. Each is declared in its own file.
#include "shading/light_type.h"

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
