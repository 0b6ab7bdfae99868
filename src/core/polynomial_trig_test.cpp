#include "core/polynomial_trig.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pf {
namespace {

// Every float turn in [0, 1] on a fine grid (all quadrants and their edges) against libm in
// double precision.
TEST(PolynomialTrig, SinCosOfTurnsWithinAFewUlpsOfLibm) {
  double worst = 0.0;
  constexpr int kSteps = 1 << 20;
  for (int i = 0; i <= kSteps; ++i) {
    const float turns = static_cast<float>(i) / static_cast<float>(kSteps);
    float s, c;
    sinCosOfTurns(turns, s, c);
    const double angle = 2.0 * M_PI * static_cast<double>(turns);
    worst = std::max({worst, std::abs(s - std::sin(angle)), std::abs(c - std::cos(angle))});
  }
  EXPECT_LT(worst, 4e-7);  // a few ulps of a unit value (1 ulp at 1 is 1.2e-7)
}

TEST(PolynomialTrig, QuarterTurnsAreExact) {
  const float quarters[][3] = {
      {0.f, 0.f, 1.f}, {0.25f, 1.f, 0.f}, {0.5f, 0.f, -1.f}, {0.75f, -1.f, 0.f}, {1.f, 0.f, 1.f}};
  for (const auto& q : quarters) {
    float s, c;
    sinCosOfTurns(q[0], s, c);
    EXPECT_EQ(s, q[1]) << q[0];
    EXPECT_EQ(c, q[2]) << q[0];
  }
}

TEST(PolynomialTrig, QuarterTurnPolynomialMatchesLibmOnItsRange) {
  double worst = 0.0;
  for (int i = -100000; i <= 100000; ++i) {
    const float x = static_cast<float>(M_PI / 4.0 * i / 100000.0);
    float s, c;
    sinCosQuarterTurn(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(static_cast<double>(x))),
                      std::abs(c - std::cos(static_cast<double>(x)))});
  }
  EXPECT_LT(worst, 2.5e-7);
}

}  // namespace
}  // namespace pf
