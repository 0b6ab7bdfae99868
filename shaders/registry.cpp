// The explicit table of built-in shader types. Adding a shader: its file in shaders/ (globbed
// by shaders/CMakeLists.txt) defining its ShaderType, its declaration and its entry here,
// its section in docs/shaders.md (its parameter rows there are checked against the table),
// then regenerate docs/shader-reference.md (passforge shaders --markdown).
#include "shaders/registry.h"

#include <stdexcept>
#include <string>

namespace pf {

// Each is defined in its own file, shaders/<name>.cpp.
const ShaderType &mibIllumLambertType(), &mibIllumPhongType(), &mibIllumWardType(),
    &mibIllumWardDerivType(), &mibIllumCookTorrType(), &mibIllumBlinnType(), &textureLookupType(),
    &mibGlossyReflectionType(), &mibGlossyRefractionType(), &passforgeEnvironmentType(),
    &mibAmbOcclusionType(), &mibFgOcclusionType(), &mibBentNormalEnvType(), &passforgeEmitterType();

const ShaderRegistry& builtinShaders() {
  static const ShaderRegistry registry({
      &mibIllumLambertType(),
      &mibIllumPhongType(),
      &mibIllumWardType(),
      &mibIllumWardDerivType(),
      &mibIllumCookTorrType(),
      &mibIllumBlinnType(),
      &textureLookupType(),
      &mibGlossyReflectionType(),
      &mibGlossyRefractionType(),
      &passforgeEnvironmentType(),
      &passforgeEmitterType(),
      &mibAmbOcclusionType(),
      &mibFgOcclusionType(),
      &mibBentNormalEnvType(),
  });
  return registry;
}

const ShaderType& builtinShader(std::string_view name) {
  if (const ShaderType* type = builtinShaders().find(std::string(name))) return *type;
  throw std::logic_error("no built-in shader '" + std::string(name) + "'");
}

SceneRegistries builtinRegistries() {
  return {builtinShaders(), builtinLights()};
}

}  // namespace pf
