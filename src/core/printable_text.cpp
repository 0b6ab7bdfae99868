// Escapes what a terminal would act on (see printable_text.h).
#include "core/printable_text.h"

#include <fmt/core.h>

namespace pf {
namespace {

// The length of the valid UTF-8 sequence at text[i], or 0 (overlong forms, surrogates and
// code points past U+10FFFF are invalid too).
size_t utf8Length(std::string_view text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b = byte(i);
  size_t n = 0;
  unsigned lowest = 0;
  if (b < 0x80) return 1;
  if (b >= 0xC2 && b <= 0xDF)
    n = 2, lowest = 0x80;
  else if (b >= 0xE0 && b <= 0xEF)
    n = 3, lowest = 0x800;
  else if (b >= 0xF0 && b <= 0xF4)
    n = 4, lowest = 0x10000;
  else
    return 0;
  if (i + n > text.size()) return 0;
  unsigned cp = b & (0x7F >> n);
  for (size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = cp << 6 | (byte(i + k) & 0x3F);
  }
  if (cp < lowest || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

std::string escaped(std::string_view text, bool keepLines) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const unsigned char b = static_cast<unsigned char>(text[i]);
    const size_t n = utf8Length(text, i);
    if (n == 0) {  // not UTF-8: show the byte
      out += fmt::format("\\x{:02x}", b);
      ++i;
    } else if (n == 1) {
      if (keepLines && (b == '\n' || b == '\t'))
        out += char(b);
      else if (b == '\n' || b == '\t')  // as JSON and C write them: a recipe header stays readable
        out += b == '\n' ? "\\n" : "\\t";
      else if (b < 0x20 || b == 0x7F)
        out += fmt::format("\\x{:02x}", b);
      else
        out += char(b);
      ++i;
    } else {
      const unsigned char second = static_cast<unsigned char>(text[i + 1]);
      if (b == 0xC2 && second <= 0x9F)  // C1: U+0080..U+009F (CSI is U+009B)
        out += fmt::format("\\u{:04x}", unsigned(second));
      else
        out.append(text.substr(i, n));
      i += n;
    }
  }
  return out;
}

}  // namespace

std::string printableText(std::string_view text) {
  return escaped(text, false);
}

std::string printableLines(std::string_view text) {
  return escaped(text, true);
}

}  // namespace pf
