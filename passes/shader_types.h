// Declarations of the built-in shader types (one definition per file in passes/).
#pragma once

#include "shading/shader.h"

namespace pf {

const ShaderType& mibIllumLambertType();
const ShaderType& mibIllumPhongType();
const ShaderType& mibIllumWardType();
const ShaderType& mibIllumWardDerivType();
const ShaderType& mibIllumCookTorrType();
const ShaderType& mibIllumBlinnType();
const ShaderType& textureLookupType();
const ShaderType& mibGlossyReflectionType();
const ShaderType& mibGlossyRefractionType();
const ShaderType& passforgeEnvironmentType();
const ShaderType& mibAmbOcclusionType();
const ShaderType& mibFgOcclusionType();
const ShaderType& mibBentNormalEnvType();

}  // namespace pf
