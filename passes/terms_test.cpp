#include "passes/terms.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>

#include "support/float_bits.h"

namespace pf {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kMax = std::numeric_limits<float>::max();

using pf::testing::bitsOf;

TEST(TermSink, AddFiniteReplacesEveryNonFiniteChannelByZeroAndCountsIt) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  TermSink sum, sample;
  sample.add(Term::Diffuse, Color(nan, 1.f, -kInf, kInf));
  sample.add(Term::Specular, Color(kMax, -kMax, 1e-45f, -0.f));
  EXPECT_EQ(sum.addFinite(sample), 3u);
  EXPECT_EQ(sum.get(Term::Diffuse).r, 0.f);
  EXPECT_EQ(sum.get(Term::Diffuse).g, 1.f);
  EXPECT_EQ(sum.get(Term::Diffuse).b, 0.f);
  EXPECT_EQ(sum.get(Term::Diffuse).a, 0.f);
  EXPECT_EQ(sum.get(Term::Specular).r, kMax);  // the largest finite value stays
  EXPECT_EQ(sum.get(Term::Specular).g, -kMax);
  EXPECT_EQ(sum.get(Term::Specular).b, 1e-45f);               // denormals stay
  EXPECT_EQ(bitsOf(sum.get(Term::Specular).a), bitsOf(0.f));  // +0 + -0 = +0
  // Twice: the sum keeps adding.
  EXPECT_EQ(sum.addFinite(sample), 3u);
  EXPECT_EQ(sum.get(Term::Diffuse).g, 2.f);
  EXPECT_EQ(sum.get(Term::Specular).b, 2.f * 1e-45f);  // two of the smallest denormal
}

TEST(TermSink, ClearAfterAnyWritesLeavesEveryTermZero) {
  TermSink sink;
  sink.add(Term::Ambient, Color(1.f, 2.f, 3.f, 4.f));
  sink.set(Term::Occlusion, Color(0.5f, 0.5f, 0.5f, 1.f));
  sink.add(Term::Background, Color(-1.f, 0.f, 0.f, 0.f));
  sink.clear();
  for (int t = 0; t < kTermCount; ++t) {
    const Color& c = sink.get(static_cast<Term>(t));
    EXPECT_EQ(bitsOf(c.r) | bitsOf(c.g) | bitsOf(c.b) | bitsOf(c.a), 0u) << "term " << t;
  }
  // A cleared sample adds nothing, and what it adds next is exactly its new terms.
  TermSink sum;
  EXPECT_EQ(sum.addFinite(sink), 0u);
  sink.add(Term::Emission, Color(0.25f, 0.f, 0.f, 1.f));
  EXPECT_EQ(sum.addFinite(sink), 0u);
  EXPECT_EQ(sum.get(Term::Emission).r, 0.25f);
  EXPECT_EQ(sum.get(Term::Ambient).r, 0.f);
  EXPECT_EQ(sum.get(Term::Occlusion).r, 0.f);
}

TEST(TermSink, SumOfSamplesEqualsTermByTermAddition) {
  // Samples that write different terms: each term of the sum is the plain sum of the
  // samples' values of it, in order, and untouched terms stay +0.
  TermSink sum, sample;
  Color expectAmbient, expectSpecular;
  for (int s = 0; s < 5; ++s) {
    sample.clear();
    const Color a(0.1f * static_cast<float>(s), 0.3f, -0.7f, 0.f);
    sample.add(Term::Ambient, a);
    expectAmbient += a;
    if (s % 2 == 0) {
      const Color sp(1.f / static_cast<float>(s + 3), 0.f, 2.f, 0.f);
      sample.add(Term::Specular, sp);
      expectSpecular += sp;
    }
    EXPECT_EQ(sum.addFinite(sample), 0u);
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(bitsOf(sum.get(Term::Ambient)[i]), bitsOf(0.f + expectAmbient[i])) << i;
    EXPECT_EQ(bitsOf(sum.get(Term::Specular)[i]), bitsOf(0.f + expectSpecular[i])) << i;
    EXPECT_EQ(bitsOf(sum.get(Term::Diffuse)[i]), bitsOf(0.f)) << i;
  }
  sum.scale(0.2f);
  EXPECT_FLOAT_EQ(sum.get(Term::Ambient).g, 0.3f);
}

TEST(TermSink, GroupTermsAddFiniteToo) {
  TermSink sum(2), sample(2);
  sample.addGroup(Term::Diffuse, 1, Color(kInf, 0.5f, 0.f, 0.f));
  sample.addGroup(Term::Specular, 0, Color(0.25f, 0.f, 0.f, 0.f));
  EXPECT_EQ(sum.addFinite(sample), 1u);
  EXPECT_EQ(sum.groupTerms(Term::Diffuse)[1].r, 0.f);
  EXPECT_EQ(sum.groupTerms(Term::Diffuse)[1].g, 0.5f);
  EXPECT_EQ(sum.groupTerms(Term::Specular)[0].r, 0.25f);
  EXPECT_THROW(sample.addGroup(Term::Ambient, 0, Color()), std::logic_error);
}

}  // namespace
}  // namespace pf
