// Deriving rules from the linear semantics: the complete list within bounds
// (DeriveRules) and the basis computed while enumerating (DeriveRuleBasis).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "mtmr/info.h"

namespace mtmr {
namespace {

// Counts found by the first enumerator, which tried every renaming of every
// premise set and pruned nothing but dependent picks; the present one prunes
// by the order of first appearance and by variables that cannot cancel.
TEST(DeriveRules, FindsAsManyRulesAsTheUnprunedEnumeration) {
  const auto& types = BuiltinUavDomain().types;
  EXPECT_EQ(DeriveRules(types, DeriveRulesOptions{2, 4}).size(), 268u);
  EXPECT_EQ(DeriveRules(types, DeriveRulesOptions{3, 5}).size(), 22540u);
}

TEST(DeriveRules, EveryRuleIsValidAndMinimal) {
  const auto& types = BuiltinUavDomain().types;
  for (const Rule& rule : DeriveRules(types, DeriveRulesOptions{3, 4}))
    EXPECT_EQ(ValidateRule(types, rule), "") << rule;
}

TEST(DeriveRules, ThreePremisesReachNoSeventhVariable) {
  // A variable outside the conclusion must occur in two premises to cancel:
  // with three premises of arity at most 3 that allows at most 6 variables.
  const auto& types = BuiltinUavDomain().types;
  EXPECT_EQ(DeriveRules(types, DeriveRulesOptions{3, 7}).size(),
            DeriveRules(types, DeriveRulesOptions{3, 6}).size());
}

TEST(DeriveRuleBasis, EveryRuleWithinTheBoundsFollowsFromTheBasis) {
  const auto& types = BuiltinUavDomain().types;
  const DeriveRulesOptions options{3, 5};
  const std::vector<Rule> basis = DeriveRuleBasis(types, options);
  Domain domain;
  domain.types = types;
  domain.rules = basis;
  const std::vector<Rule> all = DeriveRules(types, options);
  for (const Rule& rule : all) {
    const std::vector<Instance> closure = InferenceClosure(domain, rule.premises);
    EXPECT_TRUE(std::binary_search(closure.begin(), closure.end(), rule.conclusion)) << rule;
  }
}

TEST(DeriveRuleBasis, IsABasisOfValidRulesSortedByPremiseCount) {
  const auto& types = BuiltinUavDomain().types;
  const std::vector<Rule> basis = DeriveRuleBasis(types, DeriveRulesOptions{3, 5});
  EXPECT_EQ(basis.size(), 49u);
  for (const Rule& rule : basis) EXPECT_EQ(ValidateRule(types, rule), "") << rule;
  // No rule follows from the ones before it.
  EXPECT_EQ(ReduceRules(types, basis), basis);
  EXPECT_TRUE(std::is_sorted(basis.begin(), basis.end(), [](const Rule& a, const Rule& b) {
    return a.premises.size() < b.premises.size();
  }));
}

TEST(DeriveRuleBasis, IsTheReductionOfTheCompleteListForTwoPremises) {
  const auto& types = BuiltinUavDomain().types;
  const DeriveRulesOptions options{2, 4};
  const std::vector<Rule> basis = DeriveRuleBasis(types, options);
  const std::vector<Rule> reduced = ReduceRules(types, DeriveRules(types, options));
  auto texts = [](const std::vector<Rule>& rules) {
    std::multiset<std::string> out;
    for (const Rule& r : rules) out.insert(r.ToString());
    return out;
  };
  EXPECT_EQ(texts(basis), texts(reduced));
}

// The basis DeriveRuleBasis keeps while it enumerates (its own closure, by
// ground rules) holds the same rules as ReduceRules over the complete list
// (the graph checker's closure), for three premises over four variables, and
// for types other than the uav ones.
TEST(DeriveRuleBasis, IsTheReductionOfTheCompleteListForThreePremises) {
  auto texts = [](const std::vector<Rule>& rules) {
    std::multiset<std::string> out;
    for (const Rule& r : rules) out.insert(r.ToString());
    return out;
  };
  const DeriveRulesOptions options{3, 4};
  const auto& uav = BuiltinUavDomain().types;
  EXPECT_EQ(texts(DeriveRuleBasis(uav, options)),
            texts(ReduceRules(uav, DeriveRules(uav, options))));
  std::vector<InfoType> other(2);
  other[0].name = "A";
  other[0].coefficients = {Fraction{2, 1}, Fraction{-3, 1}};
  other[1].name = "B";
  other[1].coefficients = {Fraction{1, 1}, Fraction{5, 7}, Fraction{-1, 1}};
  const std::vector<Rule> basis = DeriveRuleBasis(other, options);
  EXPECT_FALSE(basis.empty());
  EXPECT_EQ(texts(basis), texts(ReduceRules(other, DeriveRules(other, options))));
}

// DeriveRuleBasis picks one orientation of each premise whose orientations
// span the same row (C3(X, Y, Z), not C3(Y, X, Z)).  Every rule of the
// complete list, which has every orientation, still follows from the basis,
// for types whose interchangeable positions are not adjacent (P's first and
// last) or flip the row's sign (Q's).  (For the uav types,
// EveryRuleWithinTheBoundsFollowsFromTheBasis checks the same.)
TEST(DeriveRuleBasis, OneOrientationPerPremiseStillDerivesEveryRule) {
  std::vector<InfoType> types(3);
  types[0].name = "P";
  types[0].coefficients = {Fraction{1, 1}, Fraction{2, 1}, Fraction{1, 1}};
  types[1].name = "Q";
  types[1].coefficients = {Fraction{1, 1}, Fraction{-1, 1}};
  types[2].name = "S";
  types[2].coefficients = {Fraction{1, 1}, Fraction{1, 1}, Fraction{1, 1}};
  const DeriveRulesOptions options{3, 5};
  RuleBasisStatistics statistics;
  Domain domain;
  domain.types = types;
  domain.rules = DeriveRuleBasis(types, options, &statistics);
  const std::vector<Rule> all = DeriveRules(types, options);
  ASSERT_FALSE(all.empty());
  // One orientation of each premise: fewer rules examined than listed.
  EXPECT_LT(statistics.candidates, all.size());
  for (const Rule& rule : all) {
    const std::vector<Instance> closure = InferenceClosure(domain, rule.premises);
    EXPECT_TRUE(std::binary_search(closure.begin(), closure.end(), rule.conclusion)) << rule;
  }
}

}  // namespace
}  // namespace mtmr
