// passforge shaders, lights and operations: the reference tables that also drive scene and
// recipe parsing and validation.
#include <fmt/core.h>

#include "cmd/command.h"
#include "comp/operation_reference.h"
#include "shaders/registry.h"
#include "shading/reference_docs.h"

namespace pf {
namespace {

struct Reference {
  const char* nameHelp;  // the positional NAME
  const char* doc;       // the generated Markdown file
  const char* keys;      // "parameter" / "key", for the footer
  const char* input;     // what the tables parse: "a scene file" / "a recipe"
  std::function<std::string()> markdown;
  std::function<std::string(const std::string& name)> listing;
};

CommandAction setupReferenceCommand(CLI::App& sub, Reference ref) {
  auto name = std::make_shared<std::string>();
  auto markdown = std::make_shared<bool>(false);
  sub.add_option("name", *name, ref.nameHelp);
  sub.add_flag("--markdown", *markdown,
               fmt::format("Print the full reference as Markdown (this is {})", ref.doc));
  sub.footer(
      fmt::format("The same tables drive parsing and validation: a {} not listed\nhere is an "
                  "error in {}.",
                  ref.keys, ref.input));
  return [name, markdown, ref] {
    fmt::print("{}", *markdown ? ref.markdown() : ref.listing(*name));
    return 0;
  };
}

}  // namespace

CommandAction setupShadersCommand(CLI::App& sub) {
  return setupReferenceCommand(
      sub, {"A shader type (e.g. mib_illum_phong); omit to list all", "docs/shader-reference.md",
            "parameter", "a scene file", [] { return shaderReferenceMarkdown(builtinShaders()); },
            [](const std::string& name) { return shaderListing(builtinShaders(), name); }});
}

CommandAction setupLightsCommand(CLI::App& sub) {
  return setupReferenceCommand(
      sub, {"A light type (e.g. spot); omit to list all", "docs/light-reference.md",
            "key for a light's type", "a scene file",
            [] { return lightReferenceMarkdown(builtinLights()); },
            [](const std::string& name) { return lightListing(builtinLights(), name); }});
}

CommandAction setupOperationsCommand(CLI::App& sub) {
  return setupReferenceCommand(
      sub, {"An operation (e.g. remix); omit to list all", "the table in docs/compositing.md",
            "operation or key", "a recipe", operationTableMarkdown, operationListing});
}

}  // namespace pf
