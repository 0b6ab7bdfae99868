// Text from files (layer and channel names, header strings) made safe to print on a
// terminal: a file must not clear the screen, set the window title or hide what follows.
// Control characters (C0, DEL, C1) and bytes that are not UTF-8 become visible escapes;
// everything else, any script included, prints as it is.
#pragma once

#include <string>
#include <string_view>

namespace pf {

// C0 and DEL as \xHH (ESC -> \x1b, BEL -> \x07, CR -> \x0d) but LF and TAB as \n and \t,
// C1 as \u0080..\u009f,
// each byte of an invalid or truncated UTF-8 sequence as \xHH. For one name or value.
std::string printableText(std::string_view text);

// The same for text of several lines (a report, an error message): '\n' and '\t' stay.
std::string printableLines(std::string_view text);

}  // namespace pf
