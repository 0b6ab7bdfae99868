// Shader and light reference text and Markdown generated from the parameter tables.
#include "shading/reference_docs.h"

#include <fmt/core.h>

#include "core/error.h"
#include "core/json_source.h"

namespace pf {
namespace {

std::string defaultText(const ParamDecl& p) {
  std::string d = p.defaultValue.describe();
  return d.empty() ? "\"\"" : d;
}

// "integer", or with the table's constraint: "string, one of a, b", "integer in [0, 4]",
// "vector, not zero".
std::string typeText(const ParamDecl& p) {
  const std::string constraint = constraintText(p);
  if (constraint.empty()) return toString(p.type);
  const bool comma = !p.choices.empty() || p.type == ParamType::Vector;
  return fmt::format("{}{} {}", toString(p.type), comma ? "," : "", constraint);
}

std::string markdownTable(const std::vector<ParamDecl>& rows) {
  std::string out = "| parameter | type | default | meaning |\n|---|---|---|---|\n";
  for (const ParamDecl& p : rows)
    out += fmt::format("| `{}` | {} | {} | {} |\n", p.name, typeText(p), defaultText(p), p.doc);
  return out;
}

std::string textRows(const std::vector<ParamDecl>& rows) {
  std::string out;
  for (const ParamDecl& p : rows)
    out += fmt::format("  {:<26} {:<12} default {:<14} {}\n", p.name, typeText(p), defaultText(p),
                       p.doc);
  return out;
}

[[noreturn]] void unknownName(const std::string& what, const std::string& name,
                              const std::vector<std::string>& names) {
  std::string valid;
  for (const std::string& n : names) valid += (valid.empty() ? "" : ", ") + n;
  throw InputError("unknown " + what + " '" + name + "'" + didYouMean(name, names) +
                   " (valid: " + valid + ")");
}

}  // namespace

std::string shaderReferenceMarkdown(const ShaderRegistry& registry) {
  std::string out =
      "# Shader reference\n\n"
      "Generated from the parameter tables in `shaders/` by `passforge shaders --markdown`;\n"
      "do not edit by hand (a test compares this file with the tables). Prose, examples and\n"
      "behaviour notes are in [shaders.md](shaders.md).\n";
  for (const ShaderType* t : registry.types()) {
    out += fmt::format("\n## {}\n\n{}\n\n", t->name, t->summary);
    if (t->params.empty()) {
      out += "No parameters.\n";
      continue;
    }
    out += markdownTable(t->params);
  }
  return out;
}

std::string shaderListing(const ShaderRegistry& registry, const std::string& name) {
  std::string out;
  if (name.empty()) {
    for (const ShaderType* t : registry.types())
      out += fmt::format("{:<24} {}\n", t->name, t->summary);
    return out;
  }
  const ShaderType* t = registry.find(name);
  if (!t) unknownName("shader type", name, registry.names());
  out += fmt::format("{}: {}\n\n", t->name, t->summary);
  return out + textRows(t->params);
}

std::string lightReferenceMarkdown(const LightRegistry& registry) {
  std::string out =
      "# Light reference\n\n"
      "Generated from the light type tables in `src/render/lights/` by\n"
      "`passforge lights --markdown`; do not edit by hand (a test compares this file with\n"
      "the tables). How lights are written in a scene is in "
      "[scene-format.md](scene-format.md#lights).\n\n"
      "Each light is an object with a unique `name`, a `type` and the keys of that type.\n"
      "A key of another type is an error (for example, `cone` on a point light).\n\n"
      "## Every light\n\n";
  out += markdownTable(lightCommonParams());
  for (const LightType* t : registry.types()) {
    out += fmt::format("\n## {}\n\n{}\n\n", t->name, t->summary);
    out += t->params.empty() ? "No keys of its own.\n" : markdownTable(t->params);
  }
  return out;
}

std::string lightListing(const LightRegistry& registry, const std::string& name) {
  if (name.empty()) {
    std::string out;
    for (const LightType* t : registry.types())
      out += fmt::format("{:<24} {}\n", t->name, t->summary);
    return out;
  }
  const LightType* t = registry.find(name);
  if (!t) unknownName("light type", name, registry.names());
  return fmt::format("{}: {}\n\n", t->name, t->summary) + textRows(t->params) +
         "\n  every light also has:\n" + textRows(lightCommonParams());
}

}  // namespace pf
