// The graph checker's index of a domain's rules: every rule, once for each
// premise that can be the newest one (semi-naive evaluation), as a sequence of
// join steps; the sequences are merged into one trie so that rules with the
// same premises (up to variable renaming) share the work of finding them.
// A 20,000-rule domain joins in about the time of its distinct premise sets,
// not of its rules (docs/checkers.md, "Speed of the graph").
#ifndef MTMR_CORE_RULE_INDEX_H_
#define MTMR_CORE_RULE_INDEX_H_

#include <array>
#include <memory>
#include <mutex>
#include <vector>

#include "mtmr/info.h"

namespace mtmr {
namespace internal {

constexpr int kMaxArity = 4;

// A premise or conclusion pattern over a plan's variables.  Variables are
// numbered in the order a plan binds them.
struct PlanPattern {
  int type = -1;
  int arity = 0;
  std::array<int, kMaxArity> vars{-1, -1, -1, -1};
  bool operator<(const PlanPattern& o) const;
  bool operator==(const PlanPattern& o) const;
};

// One join step: find a node matching `pattern`, whose variables below
// `bound_before` are already bound.  `older_only`: the node must come from a
// level before the newest one (the step's premise precedes the newest premise
// in the rule's order, so each application is enumerated once).
struct JoinStep {
  PlanPattern pattern;
  int bound_before = 0;
  bool older_only = false;
  bool operator<(const JoinStep& o) const;
  bool operator==(const JoinStep& o) const;
};

// A rule whose premises have all been matched at a trie node.
struct PlanConclusion {
  int rule = -1;          // Index into Domain::rules.
  PlanPattern pattern;    // The conclusion over the plan's variables.
  // premise_at[k]: the position on the trie path (0 = the newest premise) of
  // the rule's k-th premise, so derivations list premises in the rule's order.
  std::vector<int> premise_at;
};

struct TrieNode {
  JoinStep step;  // Unused at the roots.
  int bound_mask = 0;  // the positions of step.pattern bound before the step
  int bound_after = 0;
  std::vector<int> children;
  std::vector<PlanConclusion> conclusions;
  // The distinct conclusions of this node and of every node below it, when
  // their variables are all bound here and there are at most
  // kMaxSubtreeConclusions of them; otherwise empty.  A walk whose footprint
  // already holds a derivation of each of them can add nothing below.
  std::vector<PlanPattern> subtree_conclusions;
  // Whether subtree_conclusions is not empty and its variables are all bound
  // before this node's step: then the parent can tell, for each candidate of
  // the step, from its footprint alone whether the walk below would be
  // covered.
  bool conclusions_bound_before = false;
  // When subtree_conclusions is not empty and the step binds exactly one of
  // their variables: its position in step.pattern; else -1.  The parent can
  // then tell, for each entity that variable may take, what a candidate's
  // footprint must hold for the walk below it to be covered.
  int conclusion_position = -1;
};

constexpr size_t kMaxSubtreeConclusions = 16;

// The rules of at most this many premises and variables together are the
// small ones (data/domains/uav-s8.yaml has only these).  The graph joins its
// nodes with the small rules until they derive nothing more, and only then
// with the large ones: a setting whose conflict the small rules reach is
// decided at about their cost (docs/checkers.md, "Speed of the graph").
constexpr int kSmallRuleSize = 8;

// Deep rules: more than kShallowPremises premises or more than
// kShallowVariables variables (CheckOptions::DeepRules).
constexpr int kShallowPremises = 4;
constexpr int kShallowVariables = 6;

struct RuleIndex {
  std::vector<TrieNode> nodes;
  // roots[round][type]: the trie node whose path starts with a newest premise
  // of that type (its variables 0 .. arity-1 in position order), among the
  // small rules (round 0) or the large ones (round 1); -1 if none.
  // roots[2][type]: the same for the plans of the large rules that match
  // every premise among all nodes, one plan per rule.
  // With deep rules over single-constraint nodes (CheckOptions::DeepRules),
  // the deep rules are in neither round 0 nor round 1 but in roots[3] (by
  // newest premise) and roots[4] (one plan per rule over all such nodes).
  std::array<std::vector<int>, 5> roots;
  int max_variables = 0;
  int max_premises = 0;
  int rules = 0;
  int deep_rules = 0;  // rules in roots[3] and roots[4]
  int plans = 0;  // (rule, newest premise) pairs
};

// The index of `domain`'s rules, built once per rule list, type list and
// `single_constraint_deep_rules` and shared by every scenario that copies
// the domain.  single_constraint_deep_rules: the deep rules go to roots[3]
// and roots[4] (CheckOptions::DeepRules::kSingleConstraint).  Thread-safe.
std::shared_ptr<const RuleIndex> IndexOf(const Domain& domain, bool single_constraint_deep_rules);

// Shared storage behind RuleList.
struct RuleListState {
  std::vector<Rule> rules;
  std::mutex mutex;                         // Guards the two fields below.
  std::vector<InfoType> indexed_types;      // The types `index` was built for.
  // By single_constraint_deep_rules (IndexOf); null until asked for.
  std::array<std::shared_ptr<const RuleIndex>, 2> index;
};

}  // namespace internal
}  // namespace mtmr

#endif  // MTMR_CORE_RULE_INDEX_H_
