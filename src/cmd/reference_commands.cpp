// passforge shaders and passforge lights: the reference tables that also drive
// scene parsing and validation.
#include <fmt/core.h>

#include "cmd/command.h"
#include "shading/reference_docs.h"
#include "shaders/registry.h"

namespace pf {
namespace {

struct Reference {
  const char* nameHelp;  // the positional NAME
  const char* doc;       // the generated Markdown file
  const char* keys;      // "parameter" / "key", for the footer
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
      fmt::format("The same tables drive scene parsing and validation: a {} not listed\nhere is an "
                  "error in a scene file.",
                  ref.keys));
  return [name, markdown, ref] {
    fmt::print("{}", *markdown ? ref.markdown() : ref.listing(*name));
    return 0;
  };
}

}  // namespace

CommandAction setupShadersCommand(CLI::App& sub) {
  return setupReferenceCommand(
      sub, {"A shader type (e.g. mib_illum_phong); omit to list all", "docs/shader-reference.md",
            "parameter", [] { return shaderReferenceMarkdown(builtinShaders()); },
            [](const std::string& name) { return shaderListing(builtinShaders(), name); }});
}

CommandAction setupLightsCommand(CLI::App& sub) {
  return setupReferenceCommand(
      sub, {"A light type (e.g. spot); omit to list all", "docs/light-reference.md",
            "key for a light's type", [] { return lightReferenceMarkdown(builtinLights()); },
            [](const std::string& name) { return lightListing(builtinLights(), name); }});
}

}  // namespace pf
