// Reads a scene file (JSON, comments allowed) into a SceneDesc, validated: every
// key, type, range and cross-reference is checked here, against the shader
// parameter tables of `shaders` and `lights`. The format is documented in docs/scene-format.md.
// Every error is an InputError whose SourceLocation names the file (or the `--set`
// override), the JSON path and, when known, line:column.
#pragma once

#include <string>
#include <vector>

#include "scene/scene_desc.h"
#include "shading/light_type.h"
#include "shading/shader.h"

namespace pf {

// `overrides` are `KEY=VALUE` assignments (from `--set`), applied in order before parsing.
SceneDesc loadSceneFile(const std::string& path, const std::vector<std::string>& overrides,
                        const ShaderRegistry& shaders, const LightRegistry& lights);

// `fileName` names the text in messages; relative paths in the scene resolve against
// `directory`. File paths in the result are absolute.
SceneDesc parseSceneText(const std::string& text, const std::string& fileName,
                         const std::string& directory, const std::vector<std::string>& overrides,
                         const ShaderRegistry& shaders, const LightRegistry& lights);

}  // namespace pf
