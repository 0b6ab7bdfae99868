// One constructor per light type (one file each); createLight picks by type.
#pragma once

#include <memory>

#include "render/lights/light_common.h"

namespace pf {

class Shader;

std::unique_ptr<Light> makePointLight(const LightDesc& desc, const LightCommon& common);
std::unique_ptr<Light> makeSpotLight(const LightDesc& desc, const LightCommon& common);
std::unique_ptr<Light> makeDirectionalLight(const LightDesc& desc, const LightCommon& common);
std::unique_ptr<Light> makeRectLight(const LightDesc& desc, const LightCommon& common);
std::unique_ptr<Light> makeDiscLight(const LightDesc& desc, const LightCommon& common);
std::unique_ptr<Light> makeSphereLight(const LightDesc& desc, const LightCommon& common);
std::unique_ptr<Light> makeUserLight(const LightDesc& desc, const LightCommon& common,
                                     const Shader& shader);

}  // namespace pf
