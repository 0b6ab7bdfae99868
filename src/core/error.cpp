// Source locations in error messages, and the located InputError.
#include "core/error.h"

namespace pf {

std::string SourceLocation::describe() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  if (!jsonPath.empty()) s += ": at " + jsonPath;
  return s;
}

InputError::InputError(const SourceLocation& where, const std::string& what)
    : std::runtime_error(where.describe() + ": " + what), where_(where), message_(what) {}

}  // namespace pf
