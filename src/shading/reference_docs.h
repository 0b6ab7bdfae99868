// Reference documentation generated from the parameter tables (one source of
// truth): `passforge shaders` / docs/shader-reference.md and `passforge lights`
// / docs/light-reference.md.
#pragma once

#include <string>

#include "shading/light_type.h"
#include "shading/shader.h"

namespace pf {

// Markdown: one section per shader with a table of name, type, default, doc.
std::string shaderReferenceMarkdown(const ShaderRegistry& registry);
// Plain text for a terminal: one shader, or a list of all when `name` is empty.
// Throws InputError for an unknown name.
std::string shaderListing(const ShaderRegistry& registry, const std::string& name);

// Markdown: the keys every light has, then one section per light type.
std::string lightReferenceMarkdown(const LightRegistry& registry);
// Plain text for a terminal: one light type (with the common keys), or a list
// of all when `name` is empty. Throws InputError for an unknown name.
std::string lightListing(const LightRegistry& registry, const std::string& name);

}  // namespace pf
