// Helpers shared by the core tests: building scenarios and verifying
// witnesses independently of the checkers that produced them.
#ifndef MTMR_TESTS_TEST_UTIL_H_
#define MTMR_TESTS_TEST_UTIL_H_

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "mtmr/check.h"
#include "mtmr/scenario.h"

namespace mtmr {
namespace testing {

// Parses YAML text that the test expects to be valid.
inline Scenario MustParse(const std::string& yaml) {
  Error error;
  std::optional<Scenario> s = ParseScenario(yaml, "test.yaml", &error);
  EXPECT_TRUE(s.has_value()) << error;
  return s ? *s : Scenario{};
}

// A scenario of raw tasks (one line of tests/data/symbolic.jsonl).
inline Scenario RawScenario(const std::vector<std::string>& robots,
                            const std::vector<std::string>& targets,
                            const std::vector<std::vector<std::string>>& tasks) {
  std::string yaml = "robots: [";
  for (size_t i = 0; i < robots.size(); ++i) yaml += (i ? ", " : "") + robots[i];
  yaml += "]\ntargets: [";
  for (size_t i = 0; i < targets.size(); ++i) yaml += (i ? ", " : "") + targets[i];
  yaml += "]\ntasks:\n";
  for (const auto& task : tasks) {
    yaml += "  - constraints: [";
    for (size_t i = 0; i < task.size(); ++i) yaml += (i ? ", " : "") + ("\"" + task[i] + "\"");
    yaml += "]\n";
  }
  return MustParse(yaml);
}

// The robot-coefficient row of an instance, computed here from the domain's
// types (independently of core/semantics.cc).
inline std::map<std::string, mpq_class> Row(const Scenario& s, const Instance& instance) {
  std::map<std::string, mpq_class> row;
  const InfoType& type = s.domain.types[s.domain.FindType(instance.type)];
  for (int i = 0; i < type.arity(); ++i) {
    if (s.FindRobot(instance.referents[i]) < 0) continue;
    mpq_class c(static_cast<long>(type.coefficients[i].num),
                static_cast<long>(type.coefficients[i].den));
    c.canonicalize();
    row[instance.referents[i]] += c;
  }
  return row;
}

inline bool IsZero(const std::map<std::string, mpq_class>& row) {
  for (const auto& [k, v] : row)
    if (sgn(v) != 0) return false;
  return true;
}

// Rank of rows (as maps) by elimination.
inline int RankOf(std::vector<std::map<std::string, mpq_class>> rows) {
  int rank = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    // Find a non-zero entry.
    auto& r = rows[i];
    std::string pivot;
    for (const auto& [k, v] : r)
      if (sgn(v) != 0) { pivot = k; break; }
    if (pivot.empty()) continue;
    ++rank;
    for (size_t j = i + 1; j < rows.size(); ++j) {
      auto it = rows[j].find(pivot);
      if (it == rows[j].end() || sgn(it->second) == 0) continue;
      const mpq_class f = it->second / r[pivot];
      for (const auto& [k, v] : r) rows[j][k] -= f * v;
    }
  }
  return rank;
}

// The exact witness's relation holds, every coefficient is non-zero, and the
// set is minimal (every proper subset is independent).
inline ::testing::AssertionResult ExactWitnessHolds(const Scenario& s, const ExactWitness& w) {
  if (w.constraints.size() != w.coefficients.size() || w.constraints.empty())
    return ::testing::AssertionFailure() << "malformed witness";
  std::map<std::string, mpq_class> sum;
  std::vector<std::map<std::string, mpq_class>> rows;
  for (size_t i = 0; i < w.constraints.size(); ++i) {
    const ConstraintRef& ref = w.constraints[i];
    const Instance& instance = s.tasks[ref.task].constraints[ref.constraint].instance;
    mpq_class c(w.coefficients[i]);
    c.canonicalize();
    if (sgn(c) == 0) return ::testing::AssertionFailure() << "zero coefficient";
    rows.push_back(Row(s, instance));
    for (const auto& [k, v] : rows.back()) sum[k] += c * v;
  }
  if (!IsZero(sum)) return ::testing::AssertionFailure() << "relation does not vanish";
  // Dependent with all coefficients non-zero; minimal iff rank == size - 1.
  if (RankOf(rows) != static_cast<int>(rows.size()) - 1)
    return ::testing::AssertionFailure() << "dependent set is not minimal";
  return ::testing::AssertionSuccess();
}

// Every node of a derivation is a leaf of the scenario (or an environment
// fact) or a valid application of the named rule to its children.
inline ::testing::AssertionResult DerivationValid(const Scenario& s, const Derivation& d,
                                                  std::vector<ConstraintRef>* leaves) {
  if (d.rule < 0) {
    if (d.environment) {
      for (const std::string& r : d.instance.referents)
        if (s.FindTarget(r) < 0)
          return ::testing::AssertionFailure() << d.instance << " is not an environment fact";
      return ::testing::AssertionSuccess();
    }
    const Instance& leaf = s.tasks[d.leaf.task].constraints[d.leaf.constraint].instance;
    if (leaf != d.instance)
      return ::testing::AssertionFailure() << "leaf " << d.instance << " is not " << leaf;
    leaves->push_back(d.leaf);
    return ::testing::AssertionSuccess();
  }
  if (d.rule >= static_cast<int>(s.domain.rules.size()))
    return ::testing::AssertionFailure() << "rule " << d.rule << " is not in the domain";
  const Rule& rule = s.domain.rules[d.rule];
  // The rule itself, against the linear semantics (not trusting the loader).
  const std::string invalid = ValidateRule(s.domain.types, rule);
  if (!invalid.empty()) return ::testing::AssertionFailure() << invalid;
  if (rule.premises.size() != d.premises.size())
    return ::testing::AssertionFailure() << "premise count differs for " << rule;
  std::map<std::string, std::string> binding;
  auto bind = [&](const Instance& pattern, const Instance& actual) {
    if (pattern.type != actual.type || pattern.referents.size() != actual.referents.size())
      return false;
    for (size_t i = 0; i < pattern.referents.size(); ++i) {
      auto [it, fresh] = binding.emplace(pattern.referents[i], actual.referents[i]);
      if (!fresh && it->second != actual.referents[i]) return false;
    }
    return true;
  };
  for (size_t i = 0; i < d.premises.size(); ++i) {
    if (!bind(rule.premises[i], d.premises[i].instance))
      return ::testing::AssertionFailure() << d.premises[i].instance << " does not match " << rule;
    auto sub = DerivationValid(s, d.premises[i], leaves);
    if (!sub) return sub;
  }
  if (!bind(rule.conclusion, d.instance))
    return ::testing::AssertionFailure() << d.instance << " is not the conclusion of " << rule;
  std::set<std::string> entities;
  for (const auto& [var, entity] : binding)
    if (!entities.insert(entity).second)
      return ::testing::AssertionFailure() << "two variables bound to " << entity;
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult GraphWitnessHolds(const Scenario& s, const GraphWitness& w) {
  if (w.first.instance != w.instance || w.second.instance != w.instance)
    return ::testing::AssertionFailure() << "derivations do not end in " << w.instance;
  std::vector<ConstraintRef> first, second;
  auto a = DerivationValid(s, w.first, &first);
  if (!a) return a;
  auto b = DerivationValid(s, w.second, &second);
  if (!b) return b;
  auto normal = [](std::vector<ConstraintRef> v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
  };
  if (normal(first) != w.first_footprint || normal(second) != w.second_footprint)
    return ::testing::AssertionFailure() << "footprints are not the derivations' leaves";
  // The duplicate shows a conflict: the footprints' intersection does not
  // infer the instance (its robot row is outside their span; environment
  // facts have zero rows), and so the union of the footprints is dependent.
  auto rows_of = [&](const std::vector<ConstraintRef>& refs) {
    std::vector<std::map<std::string, mpq_class>> rows;
    for (const ConstraintRef& r : refs)
      rows.push_back(Row(s, s.tasks[r.task].constraints[r.constraint].instance));
    return rows;
  };
  std::vector<ConstraintRef> common, all;
  std::set_intersection(w.first_footprint.begin(), w.first_footprint.end(),
                        w.second_footprint.begin(), w.second_footprint.end(),
                        std::back_inserter(common));
  std::set_union(w.first_footprint.begin(), w.first_footprint.end(),
                 w.second_footprint.begin(), w.second_footprint.end(), std::back_inserter(all));
  std::vector<std::map<std::string, mpq_class>> with = rows_of(common);
  const int base = RankOf(with);
  with.push_back(Row(s, w.instance));
  if (RankOf(with) == base)
    return ::testing::AssertionFailure() << "the footprints' intersection infers " << w.instance;
  if (RankOf(rows_of(all)) == static_cast<int>(all.size()))
    return ::testing::AssertionFailure() << "the union of the footprints is independent";
  return ::testing::AssertionSuccess();
}

}  // namespace testing
}  // namespace mtmr

#endif  // MTMR_TESTS_TEST_UTIL_H_
