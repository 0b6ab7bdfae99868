// passforge operations: the compositing operations as a listing or as the table of
// docs/compositing.md, both from the rows the recipe parser reads with.
#include <fmt/core.h>

#include "cmd/command.h"
#include "comp/operation_reference.h"

namespace pf {

CommandAction setupOperationsCommand(CLI::App& sub) {
  auto name = std::make_shared<std::string>();
  auto markdown = std::make_shared<bool>(false);
  sub.add_option("name", *name, "An operation (e.g. remix); omit to list all");
  sub.add_flag("--markdown", *markdown,
               "Print the operations table as Markdown (the generated table in "
               "docs/compositing.md)");
  sub.footer(
      "The same rows drive recipe parsing: an operation or key not listed here is an error in\n"
      "a recipe.");
  return [name, markdown] {
    fmt::print("{}", *markdown ? operationTableMarkdown() : operationListing(*name));
    return 0;
  };
}

}  // namespace pf
