// Declarations of the built-in shader types (one definition per file in passes/).
#pragma once

#include "shading/shader.h"

namespace pf {

// One declaration for all (each is defined in passes/<name>.cpp).
const ShaderType &mibIllumLambertType(), &mibIllumPhongType(), &mibIllumWardType(),
    &mibIllumWardDerivType(), &mibIllumCookTorrType(), &mibIllumBlinnType(), &textureLookupType(),
    &mibGlossyReflectionType(), &mibGlossyRefractionType(), &passforgeEnvironmentType(),
    &mibAmbOcclusionType(), &mibFgOcclusionType(), &mibBentNormalEnvType(), &passforgeEmitterType();

}  // namespace pf
