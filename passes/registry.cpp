// The explicit table of built-in shader types. Adding a shader: one file in
// passes/ exporting its ShaderType, its declaration in passes/shader_types.h,
// one line here, one line in passes/CMakeLists.txt, then regenerate
// docs/shader-reference.md (passforge shaders --markdown) and describe it in
// docs/shaders.md (its parameter rows there are checked against the table).
#include "passes/shader_types.h"
#include "shading/shader.h"

namespace pf {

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

}  // namespace pf
