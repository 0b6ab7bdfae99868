// The tables a scene is read and built against: the shader types and the light types.
// Passed in by whoever renders (the commands, the Python module, tests), so that the rooms
// that read and render scenes depend on no particular set of shaders.
#pragma once

#include "shading/light_type.h"
#include "shading/shader.h"

namespace pf {

struct SceneRegistries {
  const ShaderRegistry& shaders;
  const LightRegistry& lights;
};

}  // namespace pf
