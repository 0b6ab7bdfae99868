// Escapes what a terminal would act on (see printable_text.h).
#include "core/printable_text.h"

#include <fmt/core.h>

#include "core/utf8.h"

namespace pf {
namespace {

std::string escaped(std::string_view text, bool keepLines) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const unsigned char b = static_cast<unsigned char>(text[i]);
    const size_t n = utf8SequenceLength(text, i);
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
