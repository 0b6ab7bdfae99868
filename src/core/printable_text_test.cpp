// printableText: what a terminal would act on becomes visible, the rest stays as it is.
#include "core/printable_text.h"

#include <gtest/gtest.h>

namespace pf {
namespace {

TEST(PrintableText, ControlCharactersAndInvalidUtf8BecomeEscapes) {
  EXPECT_EQ(printableText("diffuse"), "diffuse");
  EXPECT_EQ(printableText("caf\xC3\xA9 \xE6\xBC\xA2"), "caf\xC3\xA9 \xE6\xBC\xA2");  // é, 漢
  EXPECT_EQ(printableText("a\x1b[2Jb"), "a\\x1b[2Jb");                               // clear screen
  EXPECT_EQ(printableText("\x1b]0;pwned\x07"), "\\x1b]0;pwned\\x07");  // window title, BEL
  EXPECT_EQ(printableText("x\ry\nz\t"), "x\\x0dy\\nz\\t");
  EXPECT_EQ(printableText(std::string("n\0ul", 4)), "n\\x00ul");
  EXPECT_EQ(printableText("del\x7f"), "del\\x7f");
  EXPECT_EQ(printableText("c1\xC2\x9B"
                          "31m"),
            "c1\\u009b31m");                                             // CSI as one code point
  EXPECT_EQ(printableText("\xC2\xA0"), "\xC2\xA0");                      // U+00A0 is not C1
  EXPECT_EQ(printableText("caf\xE9"), "caf\\xe9");                       // Latin-1
  EXPECT_EQ(printableText("\xE6\xBC"), "\\xe6\\xbc");                    // cut sequence
  EXPECT_EQ(printableText("\xC0\x80"), "\\xc0\\x80");                    // overlong NUL
  EXPECT_EQ(printableText("\xED\xA0\x80"), "\\xed\\xa0\\x80");           // a surrogate
  EXPECT_EQ(printableText("\xF4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // past U+10FFFF
}

TEST(PrintableText, LinesKeepNewlinesAndTabsOnly) {
  EXPECT_EQ(printableLines("one\n\ttwo\x1b[H\r\n"), "one\n\ttwo\\x1b[H\\x0d\n");
}

}  // namespace
}  // namespace pf
