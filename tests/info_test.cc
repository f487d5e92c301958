// The information model: fractions, instances, rules and their validation,
// rule derivation and the inference closure.
#include <gtest/gtest.h>

#include <algorithm>

#include "mtmr/info.h"

namespace mtmr {
namespace {

Rule MustRule(const std::string& text) {
  std::string error;
  std::optional<Rule> rule = Rule::Parse(text, &error);
  EXPECT_TRUE(rule) << error;
  return rule ? *rule : Rule{};
}

TEST(Fraction, ParsesAndNormalises) {
  EXPECT_EQ(*Fraction::Parse("2/4"), (Fraction{1, 2}));
  EXPECT_EQ(*Fraction::Parse("-1"), (Fraction{-1, 1}));
  EXPECT_EQ(*Fraction::Parse("3/-9"), (Fraction{-1, 3}));
  EXPECT_FALSE(Fraction::Parse("1/0"));
  EXPECT_FALSE(Fraction::Parse("x"));
  EXPECT_FALSE(Fraction::Parse("1.5"));
  EXPECT_EQ(Fraction::Parse("1/3")->ToString(), "1/3");
}

TEST(Instance, ParsesAndPrintsInThePapersNotation) {
  std::string error;
  std::optional<Instance> i = Instance::Parse("  R( v1 ,t1 ) ", &error);
  ASSERT_TRUE(i) << error;
  EXPECT_EQ(*i, (Instance{"R", {"v1", "t1"}}));
  EXPECT_EQ(i->ToString(), "R(v1, t1)");
}

TEST(Instance, ReportsWhereMalformedTextBreaks) {
  std::string error;
  int column = 0;
  EXPECT_FALSE(Instance::Parse("R(v1 v2)", &error, &column));
  EXPECT_EQ(column, 6);
  EXPECT_NE(error.find("expected ',' or ')'"), std::string::npos);
  EXPECT_FALSE(Instance::Parse("R(v1, v1)", &error, &column));
  EXPECT_NE(error.find("appears twice"), std::string::npos);
  EXPECT_FALSE(Instance::Parse("R()", &error));
  EXPECT_FALSE(Instance::Parse("R(v1) x", &error));
}

TEST(Rule, RoundTripsItsText) {
  const Rule rule = MustRule("G(X) + R(Y, X) => G(Y)");
  EXPECT_EQ(rule.premises.size(), 2u);
  EXPECT_EQ(rule.ToString(), "G(X) + R(Y, X) => G(Y)");
  EXPECT_EQ(MustRule(rule.ToString()), rule);
}

TEST(ValidateRule, AcceptsThePapersTableWithItsSlipCorrected) {
  const Domain& uav = BuiltinUavDomain();
  for (const char* text : {"G(X) + R(Y, X) => G(Y)", "R(Y, X) => R(X, Y)",
                           "R(X, Z) + R(Y, Z) => R(X, Y)", "G(X) + G(Y) => R(X, Y)"})
    EXPECT_EQ(ValidateRule(uav.types, MustRule(text)), "") << text;
}

TEST(ValidateRule, RejectsThePapersMisprintedConclusion) {
  // The table's text says the first row concludes the global position of X.
  EXPECT_NE(ValidateRule(BuiltinUavDomain().types, MustRule("G(X) + R(Y, X) => G(X)")).find(
                "conclusion is one of the premises"),
            std::string::npos);
}

TEST(ValidateRule, RejectsInvalidAndNonMinimalRules) {
  const auto& types = BuiltinUavDomain().types;
  EXPECT_NE(ValidateRule(types, MustRule("G(X) => R(X, Y)")).find("appears in no premise"),
            std::string::npos);
  EXPECT_NE(ValidateRule(types, MustRule("G(X) + C2(X, Y) => C3(X, Y, Z)")).find("appears in no"),
            std::string::npos);
  EXPECT_NE(ValidateRule(types, MustRule("C2(X, Y) => G(X)")).find("not a valid inference"),
            std::string::npos);
  EXPECT_NE(ValidateRule(types, MustRule("G(X) + G(Y) + G(Z) => R(X, Y)")).find("not minimal"),
            std::string::npos);
  EXPECT_NE(ValidateRule(types, MustRule("G(X) + G(X) + G(Y) => R(X, Y)")).find("listed twice"),
            std::string::npos);
  EXPECT_NE(ValidateRule(types, MustRule("Q(X) => G(X)")).find("unknown type"), std::string::npos);
  EXPECT_NE(ValidateRule(types, MustRule("R(X) => G(X)")).find("takes 2"), std::string::npos);
}

TEST(DeriveRules, FindsEveryTableRuleAndOnlyValidMinimalOnes) {
  const Domain& uav = BuiltinUavDomain();
  const std::vector<Rule> rules = DeriveRules(uav.types, DeriveRulesOptions{});
  EXPECT_EQ(rules.size(), 268u);
  for (const Rule& r : rules) EXPECT_EQ(ValidateRule(uav.types, r), "") << r;
  auto has = [&](const std::string& text) {
    return std::find(rules.begin(), rules.end(), MustRule(text)) != rules.end();
  };
  EXPECT_TRUE(has("R(X, Y) => R(Y, X)"));
  EXPECT_TRUE(has("G(X) + G(Y) => R(X, Y)"));
  EXPECT_TRUE(has("G(X) + R(Y, X) => G(Y)"));
  EXPECT_TRUE(has("R(X, Y) + R(X, Z) => R(Y, Z)"));  // the table's third row, renamed
}

TEST(DeriveRules, IsDeterministicAndFreeOfRenamedDuplicates) {
  const auto& types = BuiltinUavDomain().types;
  const std::vector<Rule> a = DeriveRules(types, DeriveRulesOptions{});
  EXPECT_EQ(a, DeriveRules(types, DeriveRulesOptions{}));
  std::vector<std::string> texts;
  for (const Rule& r : a) texts.push_back(r.ToString());
  std::sort(texts.begin(), texts.end());
  EXPECT_EQ(std::adjacent_find(texts.begin(), texts.end()), texts.end());
}

TEST(InferenceClosure, ReproducesThePapersExample) {
  // C({G(r1), G(r2)}) contains R(r1, r2) and R(r2, r1) (paper, Def. 3); the
  // uav domain also has the centroid of the two, in both orders.
  const std::vector<Instance> closure =
      InferenceClosure(BuiltinUavDomain(), {{"G", {"r1"}}, {"G", {"r2"}}});
  const std::vector<Instance> expected = {{"C2", {"r1", "r2"}}, {"C2", {"r2", "r1"}},
                                          {"G", {"r1"}},        {"G", {"r2"}},
                                          {"R", {"r1", "r2"}},  {"R", {"r2", "r1"}}};
  EXPECT_EQ(closure, expected);
}

TEST(InferenceClosure, OfACentroidAndOneMemberNamesTheOther) {
  const std::vector<Instance> closure =
      InferenceClosure(BuiltinUavDomain(), {{"C2", {"a", "b"}}, {"G", {"a"}}});
  EXPECT_NE(std::find(closure.begin(), closure.end(), Instance{"G", {"b"}}), closure.end());
  EXPECT_NE(std::find(closure.begin(), closure.end(), Instance{"R", {"b", "a"}}), closure.end());
}

}  // namespace
}  // namespace mtmr
