// The compositing operations described from their rows (comp/comp_operation.h):
// `passforge operations` and the operations table of docs/compositing.md.
#pragma once

#include <string>

namespace pf {

// Markdown: the table of docs/compositing.md (op, keys, result), one row per operation.
std::string operationTableMarkdown();
// Plain text for a terminal: one operation and its keys, or a list of all when `name` is
// empty. Throws InputError for an unknown name.
std::string operationListing(const std::string& name);

}  // namespace pf
