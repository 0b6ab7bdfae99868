// UTF-8 as the standard defines it, for the checks and escapes of names read from files.
#pragma once

#include <cstddef>
#include <string_view>

namespace pf {

// The length (1-4) of the valid UTF-8 sequence starting at text[at], or 0 when there is
// none: a stray continuation byte, a truncated sequence, an overlong form, a surrogate or
// a code point past U+10FFFF. `at` must be < text.size().
size_t utf8SequenceLength(std::string_view text, size_t at);

}  // namespace pf
