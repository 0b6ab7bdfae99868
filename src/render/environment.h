// The scene ("camera") environment: what rays that leave the scene see. The
// same implementation backs the `passforge_environment` shader node.
#pragma once

#include <memory>
#include <string>

#include "scene/scene_desc.h"
#include "shading/shader.h"

namespace pf {

class ColorManager;
class TextureCache;

// A shader evaluated with ctx.hit.I as the lookup direction. "none" is black
// with alpha 0; "constant" is the color (converted from the scene color space)
// times intensity; "latlong" is the lat-long image `desc.file` (relative paths
// against `sceneDirectory`) read through `textures` with the OCIO input
// conversion of textures, times intensity, rotated about +Y (orientation in
// render/latlong_environment.h). A latlong environment needs `textures`.
std::unique_ptr<Shader> makeEnvironmentShader(const EnvironmentDesc& desc,
                                              const ColorManager& color,
                                              const std::string& sceneDirectory,
                                              TextureCache* textures = nullptr);

// As makeEnvironmentShader, for a `desc.color` already in the working space
// (shader-node parameters, which the scene builder has converted).
std::unique_ptr<Shader> makeWorkingSpaceEnvironment(const EnvironmentDesc& desc,
                                                    const std::string& sceneDirectory,
                                                    TextureCache* textures);

}  // namespace pf
