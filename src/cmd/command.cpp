// Helpers the subcommands share.
#include "cmd/command.h"

#include <fmt/core.h>

#include "core/printable_text.h"

namespace pf {

void printFastPathNotes(const std::vector<std::string>& notes) {
  for (const std::string& note : notes) fmt::print(stderr, "note: {}\n", printableLines(note));
}

}  // namespace pf
