// Pass registry: its lighting rows, the Term enum and TermSink's light-group
// shares state the same facts in the same order.
#include "passes/pass_registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "passes/light_groups.h"
#include "passes/terms.h"

namespace pf {
namespace {

TEST(PassRegistry, LightingRowsListTheLightingTermsInEnumOrder) {
  // Beauty sums the terms in registry order; the enum's lighting block must
  // be the same sequence so `Term` indices and registry order never disagree.
  std::vector<Term> expected;
  for (int t = 0; t < kLightingTermCount; ++t) expected.push_back(static_cast<Term>(t));
  EXPECT_EQ(lightingTermsInSumOrder(), expected);
  // The names are the term rows' (their order and spelling are pinned by the generated
  // table in docs/passes.md, pass_table_doc_is_current).
  std::vector<std::string> names;
  for (const TermPass& row : kTermPasses)
    if (row.passClass == PassClass::Lighting) names.push_back(row.name);
  EXPECT_EQ(lightingPassNamesInSumOrder(), names);
  EXPECT_EQ(names.front(), "ambient");
  EXPECT_EQ(names.back(), "background");
}

TEST(PassRegistry, EveryTermHasExactlyOneTermRowOfTheRightClass) {
  for (int t = 0; t < kTermCount; ++t) {
    const Term term = static_cast<Term>(t);
    int rows = 0;
    for (const PassDef& p : builtinPasses()) {
      if (p.source != PassDef::Source::Term || p.term != term) continue;
      ++rows;
      EXPECT_EQ(p.passClass, isLightingTerm(term) ? PassClass::Lighting : PassClass::Utility)
          << p.name;
    }
    EXPECT_EQ(rows, 1) << "term " << t;
  }
}

TEST(PassRegistry, RowsSplitByLightGroupAreTheTermsWithAGroupShare) {
  std::vector<std::string> split;
  for (const PassDef& p : builtinPasses()) {
    if (p.source == PassDef::Source::Term)
      EXPECT_EQ(p.splitByLightGroup, hasLightGroupShare(p.term)) << p.name;
    else
      EXPECT_FALSE(p.splitByLightGroup) << p.name;
    if (p.splitByLightGroup) split.push_back(p.name);
  }
  EXPECT_EQ(split, (std::vector<std::string>{"diffuse", "specular"}));

  std::vector<PassDef> group = lightGroupPasses("key", 3);
  ASSERT_EQ(group.size(), 2u);
  EXPECT_EQ(group[0].name, "diffuse_key");
  EXPECT_EQ(group[0].term, Term::Diffuse);
  EXPECT_EQ(group[1].name, "specular_key");
  EXPECT_EQ(group[1].term, Term::Specular);
  for (const PassDef& p : group) {
    EXPECT_EQ(p.source, PassDef::Source::GroupTerm);
    EXPECT_EQ(p.passClass, PassClass::LightGroup);
    EXPECT_EQ(p.group, 3);
    EXPECT_EQ(p.channels, (std::vector<std::string>{"R", "G", "B"}));
  }
}

TEST(PassRegistry, LightGroupChannelsAddAtMostWhatTheSceneParserReserves) {
  // Light group names are checked against the EXR name limit with this reserve when read.
  size_t longest = 0;
  for (const PassDef& p : lightGroupPasses("g", 0))
    for (const std::string& c : p.channels)
      longest = std::max(longest, p.name.size() - 1 + 1 + c.size());
  EXPECT_EQ(longest, kLightGroupChannelExtraBytes);
}

TEST(PassRegistry, EveryRowIsDocumented) {
  for (const PassDef& p : builtinPasses()) EXPECT_FALSE(p.doc.empty()) << p.name;
}

TEST(TermSink, GroupSharesAreOnlyDiffuseAndSpecular) {
  TermSink sink(2);
  sink.addGroup(Term::Diffuse, 1, Color(0.25f, 0.5f, 1.f, 0.f));
  sink.addGroup(Term::Specular, 0, Color(2.f, 0.f, 0.f, 0.f));
  sink.addGroup(Term::Specular, -1, Color(9.f, 9.f, 9.f, 0.f));  // no group: dropped
  EXPECT_EQ(sink.groupTerms(Term::Diffuse)[1].g, 0.5f);
  EXPECT_EQ(sink.groupTerms(Term::Diffuse)[0].r, 0.f);
  EXPECT_EQ(sink.groupTerms(Term::Specular)[0].r, 2.f);
  for (Term t : {Term::Ambient, Term::Indirect, Term::GlossyReflection, Term::Emission,
                 Term::Background, Term::Occlusion}) {
    EXPECT_THROW(sink.addGroup(t, 0, Color(1.f, 1.f, 1.f, 0.f)), std::logic_error);
    EXPECT_THROW(sink.groupTerms(t), std::logic_error);
  }
  // Nothing leaked into the diffuse shares (the old fallback for any other term).
  EXPECT_EQ(sink.groupTerms(Term::Diffuse)[0].r, 0.f);
}

}  // namespace
}  // namespace pf
