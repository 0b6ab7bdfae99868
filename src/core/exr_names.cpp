// Checks of the names that become OpenEXR channel names.
#include "core/exr_names.h"

#include <fmt/core.h>

namespace pf {
namespace {

// The length of the UTF-8 sequence at `at`, 0 when it is not one (overlong forms,
// surrogates and code points past U+10FFFF included, as the standard forbids them).
size_t utf8SequenceAt(std::string_view s, size_t at) {
  const auto byte = [&](size_t i) { return static_cast<unsigned char>(s[i]); };
  const unsigned char lead = byte(at);
  if (lead < 0x80) return 1;
  size_t length = 0;
  unsigned min = 0;
  unsigned code = 0;
  if ((lead & 0xE0) == 0xC0) {
    length = 2, min = 0x80, code = lead & 0x1F;
  } else if ((lead & 0xF0) == 0xE0) {
    length = 3, min = 0x800, code = lead & 0x0F;
  } else if ((lead & 0xF8) == 0xF0) {
    length = 4, min = 0x10000, code = lead & 0x07;
  } else {
    return 0;
  }
  if (at + length > s.size()) return 0;
  for (size_t i = 1; i < length; ++i) {
    if ((byte(at + i) & 0xC0) != 0x80) return 0;
    code = (code << 6) | (byte(at + i) & 0x3F);
  }
  if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return length;
}

}  // namespace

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
    const size_t length = utf8SequenceAt(name, i);
    if (length == 0) return fmt::format("is not valid UTF-8 (at byte {})", i);
    i += length;
  }
  return "";
}

}  // namespace pf
