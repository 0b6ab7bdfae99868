// Shader documentation generated from the parameter tables (one source of
// truth): `passforge shaders` and docs/shader-reference.md.
#pragma once

#include <string>

#include "shading/shader.h"

namespace pf {

// Markdown: one section per shader with a table of name, type, default, doc.
std::string shaderReferenceMarkdown(const ShaderRegistry& registry);
// Plain text for a terminal: one shader, or a list of all when `name` is empty.
// Throws InputError for an unknown name.
std::string shaderListing(const ShaderRegistry& registry, const std::string& name);

}  // namespace pf
