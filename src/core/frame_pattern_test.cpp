// Frame placeholders in file names and frame ranges, as users type them.
#include "core/frame_pattern.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace pf {
namespace {

TEST(FramePattern, HashesPrintfAndHoudiniForms) {
  EXPECT_EQ(expandFramePattern("shot.####.exr", 1001), "shot.1001.exr");
  EXPECT_EQ(expandFramePattern("shot.####.exr", 7), "shot.0007.exr");
  EXPECT_EQ(expandFramePattern("shot.#.exr", 1001), "shot.1001.exr");
  EXPECT_EQ(expandFramePattern("shot.%04d.exr", 42), "shot.0042.exr");
  EXPECT_EQ(expandFramePattern("shot.%d.exr", 42), "shot.42.exr");
  EXPECT_EQ(expandFramePattern("shot.$F4.exr", 42), "shot.0042.exr");
  EXPECT_EQ(expandFramePattern("shot.$F.exr", 42), "shot.42.exr");
  EXPECT_EQ(expandFramePattern("f####/shot.####.exr", 3), "f0003/shot.0003.exr");
  EXPECT_EQ(expandFramePattern("shot.####.exr", -5), "shot.-0005.exr");
  EXPECT_TRUE(hasFramePattern("a/b.####.exr"));
  EXPECT_TRUE(hasFramePattern("b.%04d.exr"));
  EXPECT_TRUE(hasFramePattern("b.$F4.exr"));
  EXPECT_FALSE(hasFramePattern("b.exr"));
  EXPECT_FALSE(hasFramePattern("100%.exr"));
  EXPECT_EQ(expandFramePattern("100%.exr", 3), "100%.exr");
}

TEST(FramePattern, RefusesPlaceholdersThatCannotBeMeantAsWritten) {
  // '%%04d' was '%' then %04d ('%1001'); $F2147483648 was $F21 then the text '47483648'.
  for (const char* bad :
       {"a.%%04d.exr", "a.%%d.exr", "a.$F2147483648.exr", "a.$F123.exr", "a.%123d.exr", "a.%0d.exr",
        "a.$F0.exr", "a.$F11.exr", "a.###########.exr"}) {
    try {
      expandFramePattern(bad, 1001);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::string("'") + bad + "'"), std::string::npos) << what;
      EXPECT_NE(what.find("accepted: ####"), std::string::npos) << what;
    }
    EXPECT_THROW(hasFramePattern(bad), InputError) << bad;
  }
  EXPECT_EQ(expandFramePattern("a.%10d.exr", 7), "a.0000000007.exr");
  EXPECT_EQ(expandFramePattern("a.$F10.exr", 7), "a.0000000007.exr");
  EXPECT_EQ(expandFramePattern("100%%.exr", 7), "100%%.exr");  // no placeholder follows
}

TEST(FrameRange, SingleRangeAndStep) {
  EXPECT_EQ(parseFrameRange("1001", "--frames"), std::vector<int>{1001});
  EXPECT_EQ(parseFrameRange("1-4", "--frames"), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(parseFrameRange("1001-1008x3", "--frames"), (std::vector<int>{1001, 1004, 1007}));
  EXPECT_EQ(parseFrameRange("-2-1", "--frames"), (std::vector<int>{-2, -1, 0, 1}));
}

TEST(FrameRange, RejectsWhatIsNotARange) {
  for (const char* bad : {"", "a", "1-", "-", "5-1", "1-4x0", "1-4x", "1x2", "1-4y2", "1.5",
                          "1-99999999999", "0-2000000"}) {
    try {
      parseFrameRange(bad, "--frames");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--frames '"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace pf
