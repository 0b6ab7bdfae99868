// Reference text generated from the operation rows, so the docs cannot drift from them.
#include "comp/operation_reference.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <vector>

#include "comp/comp_operation.h"
#include "core/error.h"
#include "core/json_source.h"

namespace pf {
namespace {

// "`in`, `strength` (default 1)": each key with its doc.
std::string keysMarkdown(const CompOperation& op) {
  std::vector<std::string> keys;
  for (const OperationKey& key : op.keys)
    keys.push_back(fmt::format("`{}`{}{}", key.name, *key.doc ? " " : "", key.doc));
  return fmt::format("{}", fmt::join(keys, ", "));
}

std::vector<std::string> operationNames() {
  std::vector<std::string> names;
  for (const CompOperation* op : compOperations()) names.push_back(op->name);
  return names;
}

}  // namespace

std::string operationTableMarkdown() {
  std::string out =
      "| op | keys | result |\n"
      "|---|---|---|\n";
  for (const CompOperation* op : compOperations())
    out += fmt::format("| `{}` | {} | {} |\n", op->name, keysMarkdown(*op), op->result);
  return out;
}

std::string operationListing(const std::string& name) {
  std::string out;
  if (name.empty()) {
    for (const CompOperation* op : compOperations()) {
      std::vector<std::string> keys;
      for (const OperationKey& key : op->keys) keys.push_back(key.name);
      out += fmt::format("{:<14} {}\n", op->name, fmt::join(keys, ", "));
    }
    return out + "\nevery operation also has \"op\" and \"out\" (its result's name)\n";
  }
  const CompOperation* op = findCompOperation(name);
  if (!op) {
    const std::vector<std::string> names = operationNames();
    throw InputError(fmt::format("unknown operation '{}'{} (valid: {})", name,
                                 didYouMean(name, names), fmt::join(names, ", ")));
  }
  out += fmt::format("{}: {}\n\n", op->name, op->result);
  for (const OperationKey& key : op->keys)
    out += *key.doc ? fmt::format("  {:<12} {}\n", key.name, key.doc)
                    : fmt::format("  {}\n", key.name);
  out += fmt::format("  {:<12} {}\n", "out",
                     op->outDefaultsToFirstOperand
                         ? "the result's name (default: the first operand's, in place)"
                         : "the result's name (required)");
  return out;
}

}  // namespace pf
