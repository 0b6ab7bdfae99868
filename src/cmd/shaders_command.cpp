// passforge shaders: the shader library's parameter tables.
#include <fmt/core.h>

#include "cmd/command.h"
#include "shading/shader_docs.h"

namespace pf {

CommandAction setupShadersCommand(CLI::App& sub) {
  auto name = std::make_shared<std::string>();
  auto markdown = std::make_shared<bool>(false);
  sub.add_option("name", *name, "A shader type (e.g. mib_illum_phong); omit to list all");
  sub.add_flag("--markdown", *markdown,
               "Print the full reference as Markdown (this is docs/shader-reference.md)");
  sub.footer(
      "The same tables drive scene parsing and validation: a parameter not listed\n"
      "here is an error in a scene file.");
  return [name, markdown] {
    fmt::print("{}", *markdown ? shaderReferenceMarkdown(builtinShaders())
                               : shaderListing(builtinShaders(), *name));
    return 0;
  };
}

}  // namespace pf
