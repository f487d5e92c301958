#include "core/rule_index.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "core/expects.h"

namespace mtmr {

// ---------------------------------------------------------------- RuleList

RuleList::RuleList() : state_(std::make_shared<internal::RuleListState>()) {}

RuleList::RuleList(std::vector<Rule> rules) : RuleList() {
  state_->rules = std::move(rules);
}

size_t RuleList::size() const { return state_->rules.size(); }
const Rule& RuleList::operator[](size_t i) const { return state_->rules[i]; }
std::vector<Rule>::const_iterator RuleList::begin() const { return state_->rules.begin(); }
std::vector<Rule>::const_iterator RuleList::end() const { return state_->rules.end(); }
const std::vector<Rule>& RuleList::rules() const { return state_->rules; }

void RuleList::push_back(Rule rule) {
  if (state_.use_count() > 1) {
    auto copy = std::make_shared<internal::RuleListState>();
    copy->rules = state_->rules;
    state_ = std::move(copy);
  }
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->index = {};  // The rules changed: the index is stale.
  state_->rules.push_back(std::move(rule));
}

bool operator==(const RuleList& a, const RuleList& b) {
  return a.state() == b.state() || a.rules() == b.rules();
}

std::ostream& operator<<(std::ostream& os, const RuleList& rules) {
  os << "{";
  for (size_t i = 0; i < rules.size(); ++i) os << (i ? "; " : "") << rules[i];
  return os << "}";
}

namespace internal {

bool PlanPattern::operator<(const PlanPattern& o) const {
  return std::tie(type, arity, vars) < std::tie(o.type, o.arity, o.vars);
}
bool PlanPattern::operator==(const PlanPattern& o) const {
  return type == o.type && arity == o.arity && vars == o.vars;
}
bool JoinStep::operator<(const JoinStep& o) const {
  return std::tie(pattern, bound_before, older_only) <
         std::tie(o.pattern, o.bound_before, o.older_only);
}
bool JoinStep::operator==(const JoinStep& o) const {
  return pattern == o.pattern && bound_before == o.bound_before && older_only == o.older_only;
}

namespace {

// A rule over its own variable numbers (first appearance order).
struct RawPattern {
  int type;
  std::vector<int> vars;
};

RawPattern Compile(const Domain& domain, const Instance& instance,
                   std::map<std::string, int>* variables) {
  RawPattern p{domain.FindType(instance.type), {}};
  Expects(p.type >= 0, "rule over an unknown type");
  Expects(instance.referents.size() <= static_cast<size_t>(kMaxArity), "arity above 4");
  for (const std::string& v : instance.referents)
    p.vars.push_back(variables->emplace(v, static_cast<int>(variables->size())).first->second);
  return p;
}

// `raw` over plan variables: rule variables already in `renaming` keep their
// plan number, the others take the next numbers in position order.
PlanPattern Rename(const RawPattern& raw, std::vector<int>* renaming, int* bound) {
  PlanPattern out;
  out.type = raw.type;
  out.arity = static_cast<int>(raw.vars.size());
  for (size_t i = 0; i < raw.vars.size(); ++i) {
    int& plan = (*renaming)[raw.vars[i]];
    if (plan < 0) plan = (*bound)++;
    out.vars[i] = plan;
  }
  return out;
}

// A plan's join order (premise numbers, `newest` first).  Greedy: the
// premise that leaves the fewest of the conclusion's variables unbound next,
// then the one with the most bound variables, ties broken by the step itself
// (deterministic, and equal prefixes merge).  Once the conclusion is bound,
// the walk can stop wherever the path's footprint holds a derivation of it
// (TrieNode::subtree_conclusions), and measured at the paper's size that
// saves more than joining on bound variables first.
std::vector<int> JoinOrder(const std::vector<RawPattern>& premises, const RawPattern& conclusion,
                           int newest, int variables) {
  const int k = static_cast<int>(premises.size());
  std::vector<int> renaming(variables, -1);
  int bound = 0;
  Rename(premises[newest], &renaming, &bound);
  std::vector<int> order{newest};
  std::vector<bool> used(k, false);
  used[newest] = true;
  for (int step = 1; step < k; ++step) {
    int best = -1;
    int best_score = -1;
    JoinStep best_step;
    std::vector<int> best_renaming;
    int best_bound = 0;
    for (int q = 0; q < k; ++q) {
      if (used[q]) continue;
      int bound_count = 0;
      for (int v : premises[q].vars) bound_count += renaming[v] >= 0;
      int unbound_after = 0;  // conclusion variables still unbound
      for (int v : conclusion.vars) {
        if (renaming[v] >= 0) continue;
        if (std::find(premises[q].vars.begin(), premises[q].vars.end(), v) ==
            premises[q].vars.end())
          ++unbound_after;
      }
      const int score = (kMaxArity + 1 - unbound_after) * (kMaxArity + 1) + bound_count;
      std::vector<int> trial = renaming;
      int trial_bound = bound;
      JoinStep candidate;
      candidate.bound_before = bound;
      candidate.pattern = Rename(premises[q], &trial, &trial_bound);
      candidate.older_only = q < newest;
      if (score > best_score || (score == best_score && candidate < best_step)) {
        best = q;
        best_score = score;
        best_step = candidate;
        best_renaming = std::move(trial);
        best_bound = trial_bound;
      }
    }
    used[best] = true;
    order.push_back(best);
    renaming = std::move(best_renaming);
    bound = best_bound;
  }
  return order;
}

// The number of variables bound when `order` has bound the conclusion's.
int VariablesBoundAtConclusion(const std::vector<RawPattern>& premises,
                               const RawPattern& conclusion, const std::vector<int>& order,
                               int variables) {
  std::vector<bool> bound(variables, false);
  int count = 0;
  for (int q : order) {
    for (int v : premises[q].vars) {
      if (!bound[v]) ++count;
      bound[v] = true;
    }
    bool all = true;
    for (int v : conclusion.vars) all = all && bound[v];
    if (all) return count;
  }
  return count;
}

// Adds rule `rule`'s plan in `order` to the trie under `roots`.  all_nodes:
// the plan matches every premise among all nodes (no newest premise).
void AddPlan(int rule, const std::vector<RawPattern>& premises, const RawPattern& conclusion,
             const std::vector<int>& order, int variables, bool all_nodes,
             std::vector<int>* roots, RuleIndex* index,
             std::vector<std::map<JoinStep, int>>* children) {
  auto new_node = [&](const JoinStep& step, int bound_after) {
    TrieNode node;
    node.step = step;
    node.bound_after = bound_after;
    for (int i = 0; i < step.pattern.arity; ++i)
      if (step.pattern.vars[i] < step.bound_before) node.bound_mask |= 1 << i;
    index->nodes.push_back(std::move(node));
    children->emplace_back();
    return static_cast<int>(index->nodes.size()) - 1;
  };
  const int k = static_cast<int>(premises.size());
  const int newest = order[0];
  std::vector<int> renaming(variables, -1);
  int bound = 0;
  const PlanPattern first = Rename(premises[newest], &renaming, &bound);
  int& root = (*roots)[first.type];
  if (root < 0) root = new_node(JoinStep{}, first.arity);
  int at = root;
  for (int step = 1; step < k; ++step) {
    const int q = order[step];
    JoinStep join;
    join.bound_before = bound;
    join.pattern = Rename(premises[q], &renaming, &bound);
    join.older_only = !all_nodes && q < newest;
    auto it = (*children)[at].find(join);
    if (it == (*children)[at].end()) {
      const int child = new_node(join, bound);
      (*children)[at].emplace(join, child);
      index->nodes[at].children.push_back(child);
      at = child;
    } else {
      at = it->second;
    }
  }
  PlanConclusion c;
  c.rule = rule;
  c.pattern = Rename(conclusion, &renaming, &bound);
  Expects(bound == variables, "conclusion variable in no premise");
  c.premise_at.assign(k, -1);
  for (int pos = 0; pos < k; ++pos) c.premise_at[order[pos]] = pos;
  index->nodes[at].conclusions.push_back(std::move(c));
  if (!all_nodes) ++index->plans;
}

std::shared_ptr<const RuleIndex> BuildIndex(const Domain& domain, bool single_constraint_deep) {
  auto index = std::make_shared<RuleIndex>();
  const int types = static_cast<int>(domain.types.size());
  for (std::vector<int>& roots : index->roots) roots.assign(types, -1);
  index->rules = static_cast<int>(domain.rules.size());
  // Children by step while building, for the merge.
  std::vector<std::map<JoinStep, int>> children;
  for (size_t r = 0; r < domain.rules.size(); ++r) {
    const Rule& rule = domain.rules[r];
    std::map<std::string, int> variables;
    std::vector<RawPattern> premises;
    for (const Instance& premise : rule.premises)
      premises.push_back(Compile(domain, premise, &variables));
    const RawPattern conclusion = Compile(domain, rule.conclusion, &variables);
    const int k = static_cast<int>(premises.size());
    const int variable_count = static_cast<int>(variables.size());
    index->max_variables = std::max(index->max_variables, variable_count);
    index->max_premises = std::max(index->max_premises, k);
    // The roots of the rule's plans by newest premise (semi-naive), and of
    // its plan over every node at once (nullptr: none): a small rule is in
    // round 0 only; a large one in round 1, with a plan over every node
    // (RuleIndex::roots[2]) from the premise whose order binds the
    // conclusion with the fewest variables bound; a deep rule over
    // single-constraint nodes the same way in roots[3] and roots[4].
    std::vector<int>* by_newest = &index->roots[0];
    std::vector<int>* over_all = nullptr;
    if (single_constraint_deep && (k > kShallowPremises || variable_count > kShallowVariables)) {
      ++index->deep_rules;
      by_newest = &index->roots[3];
      over_all = &index->roots[4];
    } else if (k + variable_count > kSmallRuleSize) {
      by_newest = &index->roots[1];
      over_all = &index->roots[2];
    }
    std::vector<int> all_node_order;
    int fewest = std::numeric_limits<int>::max();
    for (int newest = 0; newest < k; ++newest) {
      std::vector<int> order = JoinOrder(premises, conclusion, newest, variable_count);
      AddPlan(static_cast<int>(r), premises, conclusion, order, variable_count,
              /*all_nodes=*/false, by_newest, index.get(), &children);
      if (!over_all) continue;
      const int bound = VariablesBoundAtConclusion(premises, conclusion, order, variable_count);
      if (bound < fewest) {
        fewest = bound;
        all_node_order = std::move(order);
      }
    }
    if (over_all)
      AddPlan(static_cast<int>(r), premises, conclusion, all_node_order, variable_count,
              /*all_nodes=*/true, over_all, index.get(), &children);
  }
  // Subtree conclusions, children before parents (children have larger
  // numbers than their parents).
  std::vector<bool> too_many(index->nodes.size(), false);
  for (size_t n = index->nodes.size(); n-- > 0;) {
    TrieNode& node = index->nodes[n];
    std::set<PlanPattern> all;
    bool fits = true;
    for (const PlanConclusion& c : node.conclusions) all.insert(c.pattern);
    for (int child : node.children) {
      if (too_many[child]) fits = false;
      all.insert(index->nodes[child].subtree_conclusions.begin(),
                 index->nodes[child].subtree_conclusions.end());
    }
    for (const PlanPattern& p : all)
      for (int i = 0; i < p.arity; ++i)
        if (p.vars[i] >= node.bound_after) fits = false;
    if (!fits || all.size() > kMaxSubtreeConclusions) {
      too_many[n] = true;
      continue;
    }
    node.subtree_conclusions.assign(all.begin(), all.end());
    bool bound_before = true;
    for (const PlanPattern& p : all)
      for (int i = 0; i < p.arity; ++i)
        if (p.vars[i] >= node.step.bound_before) bound_before = false;
    node.conclusions_bound_before = bound_before && !node.subtree_conclusions.empty();
    if (!node.subtree_conclusions.empty() && !bound_before) {
      std::set<int> bound_here;
      for (const PlanPattern& p : all)
        for (int i = 0; i < p.arity; ++i)
          if (p.vars[i] >= node.step.bound_before) bound_here.insert(p.vars[i]);
      if (bound_here.size() == 1)
        for (int i = 0; i < node.step.pattern.arity; ++i)
          if (node.step.pattern.vars[i] == *bound_here.begin()) node.conclusion_position = i;
    }
  }
  return index;
}

}  // namespace

std::shared_ptr<const RuleIndex> IndexOf(const Domain& domain, bool single_constraint_deep_rules) {
  RuleListState& state = *domain.rules.state();
  std::lock_guard<std::mutex> lock(state.mutex);
  if (!(state.indexed_types == domain.types)) {
    state.index = {};
    state.indexed_types = domain.types;
  }
  std::shared_ptr<const RuleIndex>& index = state.index[single_constraint_deep_rules];
  if (!index) index = BuildIndex(domain, single_constraint_deep_rules);
  return index;
}

}  // namespace internal
}  // namespace mtmr
