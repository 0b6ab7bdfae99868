// The checks of names that become EXR channel names.
#include "core/exr_names.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace pf {
namespace {

using ::testing::HasSubstr;

TEST(ExrNames, AcceptsWhatOpenExrWritesAndSaysWhyNot) {
  EXPECT_EQ(exrNameProblem("key"), "");
  EXPECT_EQ(exrNameProblem("caf\xC3\xA9"), "");
  EXPECT_EQ(exrNameProblem(std::string(255, 'a')), "");
  EXPECT_EQ(exrNameProblem(std::string(244, 'a'), 11), "");

  EXPECT_THAT(exrNameProblem(""), HasSubstr("is empty"));
  EXPECT_THAT(exrNameProblem(std::string(256, 'a')),
              HasSubstr("is 256 bytes long; an EXR channel name is at most 255"));
  EXPECT_THAT(exrNameProblem(std::string(300, 'a'), 11),
              HasSubstr("is 300 bytes long; the channel names made of it take 11 more, and an "
                        "EXR channel name is at most 255 bytes, so it may have at most 244"));
  EXPECT_THAT(exrNameProblem(std::string("a\0b", 3)), HasSubstr("holds a NUL byte (at byte 1)"));
  for (const char* bad : {"caf\xE9", "\xC3", "\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80"})
    EXPECT_THAT(exrNameProblem(bad), HasSubstr("is not valid UTF-8")) << bad;
}

}  // namespace
}  // namespace pf
