// Checks of the names that become OpenEXR channel names.
#include "core/exr_names.h"

#include <fmt/core.h>

#include "core/utf8.h"

namespace pf {

std::string exrNameProblem(std::string_view name, size_t extraBytes) {
  if (name.empty()) return "is empty: EXR channel names cannot be";
  if (name.size() + extraBytes > kMaxExrNameBytes)
    return extraBytes == 0
               ? fmt::format("is {} bytes long; an EXR channel name is at most {}", name.size(),
                             kMaxExrNameBytes)
               : fmt::format(
                     "is {} bytes long; the channel names made of it take {} more, and an EXR "
                     "channel name is at most {} bytes, so it may have at most {}",
                     name.size(), extraBytes, kMaxExrNameBytes,
                     kMaxExrNameBytes > extraBytes ? kMaxExrNameBytes - extraBytes : 0);
  for (size_t i = 0; i < name.size();) {
    if (name[i] == '\0')
      return fmt::format("holds a NUL byte (at byte {}), which ends a name in an EXR header", i);
    const size_t length = utf8SequenceLength(name, i);
    if (length == 0) return fmt::format("is not valid UTF-8 (at byte {})", i);
    i += length;
  }
  return "";
}

}  // namespace pf
