// Box2i: half-open pixel rectangles.
#include "core/box2i.h"

#include <gtest/gtest.h>

namespace pf {
namespace {

TEST(Box2i, WidthAndHeightCountPixels) {
  const Box2i box = Box2i::fromOriginSize(3, 2, 10, 7);
  EXPECT_EQ(box.minX, 3);
  EXPECT_EQ(box.minY, 2);
  EXPECT_EQ(box.maxX, 13);
  EXPECT_EQ(box.maxY, 9);
  EXPECT_EQ(box.width(), 10);
  EXPECT_EQ(box.height(), 7);
  EXPECT_EQ(box.area(), 70);
  EXPECT_FALSE(box.empty());
  EXPECT_EQ(box, (Box2i{3, 2, 13, 9}));
  EXPECT_NE(box, (Box2i{3, 2, 13, 10}));
}

TEST(Box2i, ContainsIncludesMinExcludesMax) {
  const Box2i box{-2, 3, 4, 8};
  EXPECT_TRUE(box.contains(-2, 3));
  EXPECT_TRUE(box.contains(3, 7));
  EXPECT_FALSE(box.contains(4, 7));
  EXPECT_FALSE(box.contains(3, 8));
  EXPECT_FALSE(box.contains(-3, 5));
  EXPECT_FALSE(Box2i{}.contains(0, 0));
}

TEST(Box2i, EmptyWhenEitherSideIsNotPositive) {
  EXPECT_TRUE(Box2i{}.empty());
  EXPECT_TRUE((Box2i{0, 0, 5, 0}).empty());
  EXPECT_TRUE((Box2i{5, 0, 2, 4}).empty());  // max before min
  EXPECT_EQ((Box2i{5, 0, 2, 4}).area(), 0);
  EXPECT_FALSE((Box2i{0, 0, 1, 1}).empty());
}

TEST(Box2i, IntersectKeepsTheOverlap) {
  const Box2i a{0, 0, 10, 8}, b{4, -3, 20, 5};
  EXPECT_EQ(intersect(a, b), (Box2i{4, 0, 10, 5}));
  EXPECT_EQ(intersect(b, a), intersect(a, b));
  EXPECT_EQ(intersect(a, a), a);
  const Box2i touching{10, 0, 12, 8};  // shares only the edge x = 10: no pixel
  EXPECT_TRUE(intersect(a, touching).empty());
  EXPECT_TRUE(intersect(a, Box2i{20, 20, 30, 30}).empty());
}

}  // namespace
}  // namespace pf
