// The built-in shaders, and with the built-in lights the registries a render is given.
#pragma once

#include <string_view>

#include "render/lights/light_registry.h"
#include "shading/registries.h"
#include "shading/shader.h"

namespace pf {

// The explicit table of built-in shader types (shaders/registry.cpp).
const ShaderRegistry& builtinShaders();
// The built-in shader type named `name`; std::logic_error when there is none (for tests
// and tools that name a shader in code).
const ShaderType& builtinShader(std::string_view name);
// The built-in shaders and lights: what `passforge` and the Python module render with.
SceneRegistries builtinRegistries();

}  // namespace pf
