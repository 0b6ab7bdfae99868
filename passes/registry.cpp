// The explicit table of built-in shader types. Adding a shader: one file in
// passes/ exporting its ShaderType, one line here, one line in CMakeLists.txt.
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
      &mibAmbOcclusionType(),
      &mibFgOcclusionType(),
      &mibBentNormalEnvType(),
  });
  return registry;
}

}  // namespace pf
