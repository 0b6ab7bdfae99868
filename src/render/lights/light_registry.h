// The built-in light types (light_registry.cpp lists them; each is defined in x_light.cpp).
#pragma once

#include "shading/light_type.h"

namespace pf {

const LightRegistry& builtinLights();

}  // namespace pf
