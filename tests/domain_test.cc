// Domain files: the shipped uav domain and rule validation on load.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "mtmr/info.h"

namespace mtmr {
namespace {

const std::string kUav = std::string(MTMR_SOURCE_DIR) + "/data/domains/uav.yaml";

TEST(Domain, ShippedUavFileDeclaresThePapersTypes) {
  Error error;
  std::optional<Domain> uav = LoadDomain(kUav, &error);
  ASSERT_TRUE(uav) << error;
  std::vector<std::string> names;
  for (const InfoType& t : uav->types) names.push_back(t.name);
  EXPECT_EQ(names, (std::vector<std::string>{"G", "R", "C2", "C3", "M"}));
  EXPECT_EQ(uav->types[4].coefficients,
            (std::vector<Fraction>{{1, 2}, {1, 2}, {-1, 1}}));  // M(a, b, c)
}

TEST(Domain, ShippedTwoPremiseRulesAreExactlyTheDerivedBasis) {
  // Reproducibility: `mtmr rules derive --reduce` regenerates the rule list
  // of data/domains/uav-p2.yaml.  (tests/cli_test.sh checks the same for
  // the other shipped files but the builtin data/domains/uav.yaml, which is
  // derived_builtin_basis_test.)
  Error error;
  std::optional<Domain> two = LoadDomain(MTMR_SOURCE_DIR "/data/domains/uav-p2.yaml", &error);
  ASSERT_TRUE(two) << error;
  const std::vector<Rule> all = DeriveRules(two->types, DeriveRulesOptions{});
  EXPECT_EQ(all.size(), 268u);
  EXPECT_EQ(two->rules, ReduceRules(two->types, all));
  EXPECT_EQ(two->rules.size(), 30u);
}

// The builtin basis: every valid minimal rule of at most 5 premises over at
// most 7 variables, reduced.  Its 267 shallow rules (at most 4 premises over
// at most 6 variables) are the whole 267-rule basis of that bound
// (data/domains/uav-p4v6.yaml), and 1,487 are deep (CheckOptions::DeepRules).
TEST(Domain, BuiltinRuleBasisHasRulesOfUpToFivePremisesOverSevenVariables) {
  const Domain& uav = BuiltinUavDomain();
  EXPECT_EQ(uav.rules.size(), 1754u);
  std::vector<size_t> by_premises(6, 0);
  std::vector<size_t> by_variables(8, 0);
  std::vector<Rule> shallow;
  for (const Rule& r : uav.rules) {
    ASSERT_LE(r.premises.size(), 5u) << r;
    ++by_premises[r.premises.size()];
    std::set<std::string> variables;
    for (const Instance& p : r.premises) variables.insert(p.referents.begin(), p.referents.end());
    ASSERT_LE(variables.size(), 7u) << r;
    ++by_variables[variables.size()];
    if (r.premises.size() <= 4 && variables.size() <= 6) shallow.push_back(r);
  }
  EXPECT_EQ(by_premises, (std::vector<size_t>{0, 5, 25, 21, 246, 1457}));
  EXPECT_EQ(by_variables, (std::vector<size_t>{0, 0, 7, 17, 21, 179, 675, 855}));
  Error error;
  std::optional<Domain> p4v6 = LoadDomain(MTMR_SOURCE_DIR "/data/domains/uav-p4v6.yaml", &error);
  ASSERT_TRUE(p4v6) << error;
  EXPECT_EQ(shallow, p4v6->rules.rules());
  // A basis: no rule follows from the ones before it.
  EXPECT_EQ(ReduceRules(p4v6->types, p4v6->rules.rules()), p4v6->rules.rules());
}

// The same for all 1,754 rules: about a minute in a release build, so it is
// in the long runs (label `long`, tests/core_tests.cmake), with
// derived_builtin_basis_test, which re-derives the whole file.
TEST(DomainLong, BuiltinRuleBasisIsReduced) {
  const Domain& uav = BuiltinUavDomain();
  EXPECT_EQ(ReduceRules(uav.types, uav.rules.rules()), uav.rules.rules());
}

TEST(ReduceRules, DropsARuleTheKeptOnesDeriveAndKeepsOneTheyDoNot) {
  const auto& types = BuiltinUavDomain().types;
  const std::vector<Rule> rules = {Rule::Parse("R(X, Y) => R(Y, X)", nullptr).value(),
                                   Rule::Parse("G(X) + R(X, Y) => G(Y)", nullptr).value(),
                                   Rule::Parse("G(X) + R(Y, X) => G(Y)", nullptr).value(),
                                   Rule::Parse("G(X) + G(Y) => R(X, Y)", nullptr).value()};
  // G(X) + R(Y, X) => G(Y) follows from the first two; the last one does not.
  EXPECT_EQ(ReduceRules(types, rules),
            (std::vector<Rule>{rules[0], rules[1], rules[3]}));
}

TEST(Domain, BuiltinDomainIsTheShippedFile) {
  Error error;
  std::optional<Domain> uav = LoadDomain(kUav, &error);
  ASSERT_TRUE(uav) << error;
  EXPECT_EQ(BuiltinUavDomain().types, uav->types);
  EXPECT_EQ(BuiltinUavDomain().rules, uav->rules);
}

TEST(Domain, InvalidRuleIsAnErrorNamingTheRuleAndItsLine) {
  Error error;
  std::optional<Domain> d = ParseDomain(
      "name: d\ntypes:\n  - {name: G, coefficients: [1]}\n  - {name: R, coefficients: [1, -1]}\n"
      "rules:\n  - \"G(X) + R(Y, X) => G(Y)\"\n  - \"G(X) + R(X, Y) + G(Y) => G(Y)\"\n",
      "d.yaml", &error);
  ASSERT_FALSE(d);
  EXPECT_EQ(error.location.line, 7);
  EXPECT_NE(error.message.find("rule 'G(X) + R(X, Y) + G(Y) => G(Y)'"), std::string::npos) << error;
}

TEST(Domain, NonMinimalRuleIsRejected) {
  Error error;
  EXPECT_FALSE(ParseDomain(
      "types:\n  - {name: G, coefficients: [1]}\n  - {name: R, coefficients: [1, -1]}\n"
      "rules: [\"G(X) + G(Y) + G(Z) => R(X, Y)\"]\n",
      "d.yaml", &error));
  EXPECT_NE(error.message.find("not minimal"), std::string::npos) << error;
}

TEST(Domain, BadTypesAreLocated) {
  Error error;
  EXPECT_FALSE(ParseDomain("types:\n  - {name: G, coefficients: [0]}\n", "d.yaml", &error));
  EXPECT_EQ(error.location.line, 2);
  EXPECT_FALSE(ParseDomain("types:\n  - {name: G, coefficients: [x]}\n", "d.yaml", &error));
  EXPECT_NE(error.message.find("fraction"), std::string::npos);
  EXPECT_FALSE(ParseDomain("types:\n  - {name: G, coefficients: [1]}\n  - {name: G, coefficients: [1]}\n",
                           "d.yaml", &error));
  EXPECT_NE(error.message.find("declared twice"), std::string::npos);
  EXPECT_FALSE(ParseDomain("types: []\n", "d.yaml", &error));
}

TEST(Domain, DeriveRulesKeyBuildsTheCompleteSet) {
  Error error;
  std::optional<Domain> d = ParseDomain(
      "types:\n  - {name: G, coefficients: [1]}\n  - {name: R, coefficients: [1, -1]}\n"
      "derive_rules: {max_premises: 2, max_variables: 3}\n",
      "d.yaml", &error);
  ASSERT_TRUE(d) << error;
  EXPECT_EQ(d->rules, DeriveRules(d->types, DeriveRulesOptions{2, 3}));
  EXPECT_FALSE(d->rules.empty());
}

TEST(Domain, DeriveRulesKeyBoundsPremisesAndVariablesTogether) {
  Error error;
  std::optional<Domain> d = ParseDomain(
      "types:\n  - {name: G, coefficients: [1]}\n  - {name: R, coefficients: [1, -1]}\n"
      "derive_rules: {max_premises: 3, max_variables: 3, max_size: 5}\n",
      "d.yaml", &error);
  ASSERT_TRUE(d) << error;
  DeriveRulesOptions options{3, 3};
  options.max_size = 5;
  EXPECT_EQ(d->rules, DeriveRules(d->types, options));
  for (const Rule& r : d->rules) {
    std::set<std::string> variables;
    for (const Instance& p : r.premises)
      variables.insert(p.referents.begin(), p.referents.end());
    EXPECT_LE(r.premises.size() + variables.size(), 5u) << r;
  }
  EXPECT_FALSE(ParseDomain("types:\n  - {name: G, coefficients: [1]}\n"
                           "derive_rules: {max_size: -1}\n",
                           "d.yaml", &error));
  EXPECT_NE(error.message.find("max_size"), std::string::npos) << error;
}

}  // namespace
}  // namespace mtmr
