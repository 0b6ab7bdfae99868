// idColor: black for "no id", a fixed colour per integer id.
#include "io/id_palette.h"

#include <gtest/gtest.h>

#include <limits>

namespace pf {
namespace {

// Component k of an id's colour from byte k of its hash.
float component(int byte) {
  return 0.25f + 0.75f * float(byte) / 255.f;
}

TEST(IdPalette, KnownIdsHaveTheirColours) {
  const std::array<float, 3> one = idColor(1.f);
  EXPECT_FLOAT_EQ(one[0], component(31));
  EXPECT_FLOAT_EQ(one[1], component(164));
  EXPECT_FLOAT_EQ(one[2], component(73));
  const std::array<float, 3> seven = idColor(7.f);
  EXPECT_FLOAT_EQ(seven[0], component(217));
  EXPECT_FLOAT_EQ(seven[1], component(106));
  EXPECT_FLOAT_EQ(seven[2], component(137));
}

TEST(IdPalette, IdsAreRoundedToIntegers) {
  EXPECT_EQ(idColor(7.f), idColor(7.2f));
  EXPECT_NE(idColor(7.f), idColor(8.f));
}

TEST(IdPalette, NoIdAndNonFiniteValuesAreBlack) {
  const std::array<float, 3> black = {0.f, 0.f, 0.f};
  EXPECT_EQ(idColor(0.f), black);
  EXPECT_EQ(idColor(std::numeric_limits<float>::quiet_NaN()), black);
  EXPECT_EQ(idColor(std::numeric_limits<float>::infinity()), black);
  for (float id : {1.f, 2.f, 3.f, 1000.f, -1.f})
    for (float c : idColor(id)) EXPECT_GE(c, 0.25f) << id;  // no id looks like "none"
}

}  // namespace
}  // namespace pf
