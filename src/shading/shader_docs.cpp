// Shader reference text and Markdown generated from the parameter tables.
#include "shading/shader_docs.h"

#include <fmt/core.h>

#include "core/error.h"
#include "core/json_source.h"

namespace pf {
namespace {

std::string defaultText(const ParamDecl& p) {
  std::string d = p.defaultValue.describe();
  return d.empty() ? "\"\"" : d;
}

// "integer", or with the table's constraint: "string, one of a, b", "integer in [0, 4]".
std::string typeText(const ParamDecl& p) {
  const std::string constraint = constraintText(p);
  if (constraint.empty()) return toString(p.type);
  return fmt::format("{}{} {}", toString(p.type), p.choices.empty() ? "" : ",", constraint);
}

}  // namespace

std::string shaderReferenceMarkdown(const ShaderRegistry& registry) {
  std::string out =
      "# Shader reference\n\n"
      "Generated from the parameter tables in `passes/` by `passforge shaders --markdown`;\n"
      "do not edit by hand (a test compares this file with the tables). Prose, examples and\n"
      "behaviour notes are in [shaders.md](shaders.md).\n";
  for (const ShaderType* t : registry.types()) {
    out += fmt::format("\n## {}\n\n{}\n\n", t->name, t->summary);
    if (t->params.empty()) {
      out += "No parameters.\n";
      continue;
    }
    out += "| parameter | type | default | meaning |\n|---|---|---|---|\n";
    for (const ParamDecl& p : t->params)
      out += fmt::format("| `{}` | {} | {} | {} |\n", p.name, typeText(p), defaultText(p), p.doc);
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
  if (!t) {
    std::string valid;
    std::vector<std::string> names;
    for (const ShaderType* s : registry.types()) {
      valid += (valid.empty() ? "" : ", ") + s->name;
      names.push_back(s->name);
    }
    throw InputError("unknown shader type '" + name + "'" + didYouMean(name, names) +
                     " (valid: " + valid + ")");
  }
  out += fmt::format("{}: {}\n\n", t->name, t->summary);
  for (const ParamDecl& p : t->params)
    out += fmt::format("  {:<26} {:<12} default {:<14} {}\n", p.name, typeText(p), defaultText(p),
                       p.doc);
  return out;
}

}  // namespace pf
