#include "core/graph_checker.h"

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <unordered_map>
#include <unordered_set>

#include "core/expects.h"
#include "core/rule_index.h"
#include "core/row_echelon.h"
#include "core/semantics.h"

namespace mtmr {
namespace internal {
namespace {

// An instance over entity numbers.
struct Key {
  int type = -1;
  std::array<int, kMaxArity> refs{-1, -1, -1, -1};
  bool operator==(const Key& o) const { return type == o.type && refs == o.refs; }
};

struct KeyHash {
  size_t operator()(const Key& k) const {
    size_t h = static_cast<size_t>(k.type) * 0x9E3779B97F4A7C15ull;
    for (int r : k.refs) h = (h ^ static_cast<size_t>(r + 1)) * 0x100000001B3ull;
    return h;
  }
};

// A set of leaf numbers as a bitset of a fixed number of 64-bit words.
using Footprint = std::vector<uint64_t>;

// One derivation of an instance: a leaf, or a rule applied to earlier
// derivations.  An instance keeps every derivation whose footprint is
// minimal (no other derivation of it uses a subset of its leaves): keeping
// only the first one would make the verdict depend on the order in which
// tasks, constraints and rules are enumerated (docs/checkers.md).
struct Node {
  Key key;
  int level = 0;
  Footprint footprint;
  int rule = -1;               // -1: leaf
  std::vector<int> premises;   // node ids, in the rule's premise order
  int leaf = -1;               // leaf number, or -1 for an environment leaf
};

bool IsSubset(const Footprint& a, const Footprint& b) {
  for (size_t w = 0; w < a.size(); ++w)
    if (a[w] & ~b[w]) return false;
  return true;
}

Footprint LeafSet(int words, int leaf) {
  Footprint f(words, 0);
  if (leaf >= 0) f[leaf / 64] |= uint64_t{1} << (leaf % 64);
  return f;
}

std::vector<int> Members(const Footprint& f) {
  std::vector<int> out;
  for (size_t w = 0; w < f.size(); ++w)
    for (int b = 0; b < 64; ++b)
      if (f[w] >> b & 1) out.push_back(static_cast<int>(w * 64 + b));
  return out;
}

// The graph over one set of leaves.  In checking mode (the main graph) a new
// derivation of an instance that is already present is tested against each
// of its minimal derivations; in closure mode (no callback) only the first
// derivation of each instance is kept.
class Graph {
 public:
  // A second derivation whose footprint is not a superset of an existing
  // one's: `existing` is that node, `footprint` the new one.  Return false
  // to stop (the footprints' intersection does not infer the instance).
  using OnDuplicate =
      std::function<bool(int existing, const Footprint& footprint, int rule,
                         const std::vector<int>& premises, int leaf)>;

  // uncontrolled[e]: entity e is fixed by the world.  Unless
  // environment_nodes, instances over uncontrolled entities alone are
  // environment facts (NOTES.md) and are not built as nodes.
  Graph(const RuleIndex& index, int types, const std::vector<bool>& uncontrolled,
        bool environment_nodes, int leaves, OnDuplicate on_duplicate, int max_nodes,
        int64_t max_matches = 0)
      : index_(index),
        words_(std::max(1, (leaves + 63) / 64)),
        uncontrolled_(uncontrolled),
        environment_nodes_(environment_nodes),
        on_duplicate_(std::move(on_duplicate)),
        max_nodes_(max_nodes),
        max_matches_(max_matches),
        by_type_(types),
        by_position_(static_cast<size_t>(types) * kMaxArity * uncontrolled.size()),
        entities_(static_cast<int>(uncontrolled.size())) {
    binding_.assign(std::max(index_.max_variables, kMaxArity), -1);
  }

  // Adds a task leaf (leaf >= 0) or an environment leaf (leaf == -1).
  // Returns false if the duplicate test stopped the graph.
  bool AddLeaf(const Key& key, int leaf) {
    path_.clear();
    return Derive(key, LeafSet(words_, leaf), -1, leaf, nullptr);
  }

  // Builds level `level` from the nodes of the previous level.  Returns false
  // if the duplicate test or the node limit stopped it; *added receives the
  // number of new nodes.
  bool BuildLevel(int level, int* added) {
    const int delta_begin = level_begin_;
    const int delta_end = static_cast<int>(nodes_.size());
    level_begin_ = delta_end;
    level_ = level;
    delta_begin_ = delta_begin;
    delta_end_ = delta_end;
    bool go_on = true;
    for (int n = delta_begin; n < delta_end && go_on; ++n) {
      if (dominated_[n]) continue;
      const Key& key = nodes_[n].key;
      const int root = index_.roots[key.type];
      if (root < 0) continue;
      const TrieNode& trie = index_.nodes[root];
      for (int i = 0; i < trie.bound_after; ++i) binding_[i] = key.refs[i];
      path_.assign(1, n);
      if (unions_.empty()) unions_.resize(1);
      unions_[0] = nodes_[n].footprint;
      go_on = Walk(root);
    }
    *added = static_cast<int>(nodes_.size()) - delta_end;
    return go_on && !stopped_;
  }

  const std::vector<Node>& nodes() const { return nodes_; }
  size_t size() const { return nodes_.size(); }
  bool limit_reached() const { return limit_reached_; }
  // Live derivations of `key` (empty when it is not in the graph).
  const std::vector<int>& DerivationsOf(const Key& key) const {
    static const std::vector<int> kNone;
    auto it = live_.find(key);
    return it == live_.end() ? kNone : it->second;
  }

 private:
  // The index key of the nodes of `type` with these entities at the
  // positions in `mask` (other positions -1).
  static Key BoundKey(int type, int mask, const std::array<int, kMaxArity>& entities) {
    Key key;
    key.type = type * (1 << kMaxArity) + mask;
    key.refs = entities;
    return key;
  }

  // The position of a mask's only bit, or -1 when it has none or several.
  static int OnlyPosition(int mask) {
    if (mask == 0 || (mask & (mask - 1)) != 0) return -1;
    int position = 0;
    while (!(mask >> position & 1)) ++position;
    return position;
  }

  int PositionIndex(int type, int position, int entity) const {
    return (type * kMaxArity + position) * entities_ + entity;
  }

  // The instance `pattern` names under the current binding.
  Key Bound(const PlanPattern& pattern) const {
    Key key;
    key.type = pattern.type;
    for (int i = 0; i < pattern.arity; ++i) key.refs[i] = binding_[pattern.vars[i]];
    return key;
  }

  // Whether one of the derivations `live` uses a subset of `footprint` (then
  // a derivation with `footprint` adds nothing).
  bool HasDerivationWithin(const std::vector<int>& live, const Footprint& footprint) const {
    for (int id : live)
      if (IsSubset(nodes_[id].footprint, footprint)) return true;
    return false;
  }

  // Matches the children of trie node `at`, then concludes its rules.
  bool Walk(int at) {
    const TrieNode& trie = index_.nodes[at];
    if (!trie.subtree_conclusions.empty() && Covered(trie.subtree_conclusions)) return true;
    if (!trie.conclusions.empty() && !Conclude(trie)) return false;
    for (int child : trie.children) {
      const TrieNode& next = index_.nodes[child];
      const JoinStep& step = next.step;
      const PlanPattern& pattern = step.pattern;
      // The nodes whose referents at the bound positions are the bound
      // entities, from the index of every combination of bound positions.
      const std::vector<int>* candidates = &by_type_[pattern.type];
      int mask = 0;
      for (int i = 0; i < pattern.arity; ++i)
        if (pattern.vars[i] < step.bound_before) mask |= 1 << i;
      if (const int position = OnlyPosition(mask); position >= 0) {
        // One bound position: a dense index, no hashing.
        candidates = &by_position_[PositionIndex(pattern.type, position,
                                                 binding_[pattern.vars[position]])];
      } else if (mask != 0) {
        std::array<int, kMaxArity> entities{-1, -1, -1, -1};
        for (int i = 0; i < pattern.arity; ++i)
          if (mask >> i & 1) entities[i] = binding_[pattern.vars[i]];
        auto it = by_bound_.find(BoundKey(pattern.type, mask, entities));
        if (it == by_bound_.end()) continue;
        candidates = &it->second;
      }
      const int limit = step.older_only ? delta_begin_ : delta_end_;
      // Appending nodes may reallocate the list: index it, never iterate it.
      for (size_t c = 0; c < candidates->size(); ++c) {
        const int id = (*candidates)[c];
        if (id >= limit) break;  // Lists are in id order.
        if (dominated_[id]) continue;
        if (!Match(pattern, step.bound_before, keys_[id])) continue;
        const Node& node = nodes_[id];
        if (max_matches_ > 0 && ++matches_ > max_matches_) {
          limit_reached_ = true;
          stopped_ = true;
          return false;
        }
        path_.push_back(id);
        const size_t depth = path_.size() - 1;
        if (unions_.size() <= depth) unions_.resize(depth + 1);
        unions_[depth] = unions_[depth - 1];
        for (int w = 0; w < words_; ++w) unions_[depth][w] |= node.footprint[w];
        const bool go_on = Walk(child);
        path_.pop_back();
        if (!go_on) return false;
      }
    }
    return true;
  }

  // Whether `key` matches `pattern`: bound variables agree, fresh ones take
  // entities no bound variable has (distinct variables, distinct entities).
  // Binds the fresh variables.
  bool Match(const PlanPattern& pattern, int bound_before, const Key& key) {
    for (int i = 0; i < pattern.arity; ++i) {
      const int v = pattern.vars[i];
      const int e = key.refs[i];
      if (v < bound_before) {
        if (binding_[v] != e) return false;
      } else {
        for (int b = 0; b < bound_before; ++b)
          if (binding_[b] == e) return false;
        binding_[v] = e;
      }
    }
    return true;
  }

  // Whether every one of `conclusions` (over the bound variables) already
  // has a derivation whose footprint lies within the path's: then every
  // application below derives nothing new (footprints only grow).
  bool Covered(const std::vector<PlanPattern>& conclusions) const {
    const Footprint& footprint = unions_[path_.size() - 1];
    for (const PlanPattern& pattern : conclusions) {
      auto it = live_.find(Bound(pattern));
      if (it == live_.end() || it->second.empty()) return false;
      // In closure mode the instance being present is enough.
      if (on_duplicate_ && !HasDerivationWithin(it->second, footprint)) return false;
    }
    return true;
  }

  bool Conclude(const TrieNode& trie) {
    const Footprint& footprint = unions_[path_.size() - 1];
    for (const PlanConclusion& c : trie.conclusions)
      if (!Derive(Bound(c.pattern), footprint, c.rule, -1, &c)) return false;
    return true;
  }

  // A derivation of `key` with `footprint`: by rule `rule` from the nodes on
  // the current path (c gives their order), or the leaf `leaf` (rule -1).
  bool Derive(const Key& key, const Footprint& footprint, int rule, int leaf,
              const PlanConclusion* c) {
    bool environment_fact = true;
    for (int i = 0; i < kMaxArity && key.refs[i] >= 0; ++i)
      environment_fact = environment_fact && uncontrolled_[key.refs[i]];
    std::vector<int>& live = live_[key];
    if (environment_fact) {
      // An instance over uncontrolled entities alone is an environment fact
      // (NOTES.md), whatever derivation reached it: its footprint is empty
      // and a duplicate of it is consistent.  It joins the graph as an
      // environment leaf, so later derivations through it carry no task
      // constraints it does not need.
      if ((!environment_nodes_ && rule >= 0) || !live.empty()) return true;
      Node node;
      node.key = key;
      node.level = level_;
      node.footprint.assign(words_, 0);
      return Append(std::move(node), &live);
    }
    if (!on_duplicate_ && !live.empty()) return true;  // Closure mode.
    if (HasDerivationWithin(live, footprint)) return true;  // Nothing new.
    std::vector<int> premises;
    if (c) {
      premises.resize(c->premise_at.size());
      for (size_t k = 0; k < premises.size(); ++k) premises[k] = path_[c->premise_at[k]];
    }
    if (on_duplicate_) {
      for (int id : live) {
        if (IsSubset(footprint, nodes_[id].footprint)) continue;  // The new one is smaller.
        if (!on_duplicate_(id, footprint, rule, premises, leaf)) {
          stopped_ = true;
          return false;
        }
      }
    }
    // The new derivation is minimal; it dominates every one it is a subset of.
    size_t kept = 0;
    for (int id : live) {
      if (IsSubset(footprint, nodes_[id].footprint)) {
        dominated_[id] = 1;
      } else {
        live[kept++] = id;
      }
    }
    live.resize(kept);
    Node node;
    node.key = key;
    node.level = rule < 0 ? 0 : level_;
    node.footprint = footprint;
    node.rule = rule;
    node.premises = std::move(premises);
    node.leaf = leaf;
    return Append(std::move(node), &live);
  }

  bool Append(Node node, std::vector<int>* live) {
    if (static_cast<int>(nodes_.size()) >= max_nodes_) {
      limit_reached_ = true;
      stopped_ = true;
      return false;
    }
    const int id = static_cast<int>(nodes_.size());
    live->push_back(id);
    by_type_[node.key.type].push_back(id);
    int arity = 0;
    while (arity < kMaxArity && node.key.refs[arity] >= 0) ++arity;
    for (int mask = 1; mask < (1 << arity); ++mask) {
      std::array<int, kMaxArity> entities{-1, -1, -1, -1};
      for (int i = 0; i < arity; ++i)
        if (mask >> i & 1) entities[i] = node.key.refs[i];
      if (const int position = OnlyPosition(mask); position >= 0) {
        by_position_[PositionIndex(node.key.type, position, node.key.refs[position])].push_back(id);
      } else {
        by_bound_[BoundKey(node.key.type, mask, entities)].push_back(id);
      }
    }
    keys_.push_back(node.key);
    dominated_.push_back(0);
    nodes_.push_back(std::move(node));
    return true;
  }

  const RuleIndex& index_;
  int words_;
  const std::vector<bool>& uncontrolled_;
  bool environment_nodes_;
  OnDuplicate on_duplicate_;
  int max_nodes_;
  int64_t max_matches_;
  int64_t matches_ = 0;
  std::vector<std::vector<int>> by_type_;
  // Nodes by type and the referents at any non-empty set of positions.
  // (two or more positions; one position is by_position_).
  std::unordered_map<Key, std::vector<int>, KeyHash> by_bound_;
  // Nodes by type and the referent at one position, densely.
  std::vector<std::vector<int>> by_position_;
  int entities_ = 0;
  std::unordered_map<Key, std::vector<int>, KeyHash> live_;
  std::vector<Node> nodes_;
  // Per node, dense for the joins' inner loop: its key (a copy of
  // nodes_[id].key), and whether a later derivation of the key uses fewer
  // leaves (then it no longer joins).
  std::vector<Key> keys_;
  std::vector<uint8_t> dominated_;
  int level_begin_ = 0;
  // The level being built.
  int level_ = 0;
  int delta_begin_ = 0;
  int delta_end_ = 0;
  std::vector<int> binding_;  // plan variable -> entity
  std::vector<int> path_;     // node ids matched so far, newest premise first
  std::vector<Footprint> unions_;  // unions_[d]: the footprints of path_[0..d]
  bool stopped_ = false;
  bool limit_reached_ = false;
};

class GraphChecker {
 public:
  GraphChecker(const Scenario& scenario, const CheckOptions& options)
      : scenario_(scenario), options_(options), robots_(scenario),
        index_(IndexOf(scenario.domain)) {
    for (const Robot& r : scenario.robots) Entity(r.id, false);
    for (const Target& t : scenario.targets) Entity(t.id, true);
    g_type_ = scenario.domain.FindType("G");
  }

  void Run(CheckResult* result) {
    const int types = static_cast<int>(scenario_.domain.types.size());
    // Leaves: the task-chosen constraints, numbered in task order; and the
    // environment facts: G(e) for every uncontrolled entity a task refers to,
    // and the instances over uncontrolled entities alone that tasks list.
    for (size_t t = 0; t < scenario_.tasks.size(); ++t) {
      const Task& task = scenario_.tasks[t];
      for (size_t c = 0; c < task.constraints.size(); ++c) {
        const Key key = ToKey(task.constraints[c].instance);
        for (int pos = 0; pos < kMaxArity && key.refs[pos] >= 0; ++pos)
          if (uncontrolled_[key.refs[pos]] && g_type_ >= 0) AddEnvironment(GKey(key.refs[pos]));
        if (IsEnvironment(key)) {
          AddEnvironment(key);
          continue;
        }
        leaves_.push_back({static_cast<int>(t), static_cast<int>(c)});
        leaf_keys_.push_back(key);
      }
    }
    int level = 0;
    Graph graph(
        *index_, types, uncontrolled_, options_.graph_environment_nodes,
        static_cast<int>(leaves_.size()),
        [&](int existing, const Footprint& footprint, int rule, const std::vector<int>& premises,
            int leaf) {
          if (Consistent(graph_->nodes()[existing].footprint, footprint,
                         graph_->nodes()[existing].key))
            return true;
          Report(*graph_, existing, footprint, rule, premises, leaf, level, result);
          return false;
        },
        options_.max_graph_nodes, options_.max_graph_matches);
    graph_ = &graph;
    // Level 0.  The environment comes first; the order of leaves does not
    // change the verdict (every minimal derivation is kept), only which
    // witness is found first.
    bool go_on = true;
    for (const Key& key : environment_) go_on = go_on && graph.AddLeaf(key, -1);
    for (size_t leaf = 0; leaf < leaves_.size() && go_on; ++leaf)
      go_on = graph.AddLeaf(leaf_keys_[leaf], static_cast<int>(leaf));
    while (go_on) {
      ++level;
      if (level > options_.max_graph_levels) {
        result->verdict = Verdict::kLimitReached;
        break;
      }
      int added = 0;
      go_on = graph.BuildLevel(level, &added);
      if (go_on && added == 0) {
        result->verdict = Verdict::kCompatible;
        break;
      }
    }
    if (graph.limit_reached()) {
      result->verdict = Verdict::kLimitReached;
      result->graph_witness.reset();
    }
    graph_ = nullptr;
    result->graph_levels = level;
    result->graph_nodes = static_cast<int>(graph.size());
  }

  // C(S) for instances over the scenario's entities (no environment).
  std::vector<Instance> Closure(const std::vector<Instance>& instances) {
    const int types = static_cast<int>(scenario_.domain.types.size());
    Graph graph(*index_, types, uncontrolled_, true, static_cast<int>(instances.size()), nullptr,
                std::numeric_limits<int>::max());
    for (size_t i = 0; i < instances.size(); ++i)
      graph.AddLeaf(ToKey(instances[i]), static_cast<int>(i));
    for (int level = 1;; ++level) {
      int added = 0;
      graph.BuildLevel(level, &added);
      if (added == 0) break;
    }
    std::vector<Instance> out;
    for (const Node& n : graph.nodes()) out.push_back(ToInstance(n.key));
    return out;
  }

 private:
  void Entity(const std::string& id, bool uncontrolled) {
    entity_of_.emplace(id, static_cast<int>(entity_names_.size()));
    entity_names_.push_back(id);
    uncontrolled_.push_back(uncontrolled);
  }

  Key ToKey(const Instance& instance) const {
    Key key;
    key.type = scenario_.domain.FindType(instance.type);
    for (size_t i = 0; i < instance.referents.size(); ++i)
      key.refs[i] = entity_of_.at(instance.referents[i]);
    return key;
  }

  Key GKey(int entity) const {
    Key key;
    key.type = g_type_;
    key.refs[0] = entity;
    return key;
  }

  bool IsEnvironment(const Key& key) const {
    for (int pos = 0; pos < kMaxArity && key.refs[pos] >= 0; ++pos)
      if (!uncontrolled_[key.refs[pos]]) return false;
    return true;
  }

  void AddEnvironment(const Key& key) {
    if (std::find(environment_.begin(), environment_.end(), key) == environment_.end())
      environment_.push_back(key);
  }

  Instance ToInstance(const Key& key) const {
    Instance instance;
    instance.type = scenario_.domain.types[key.type].name;
    for (int pos = 0; pos < kMaxArity && key.refs[pos] >= 0; ++pos)
      instance.referents.push_back(entity_names_[key.refs[pos]]);
    return instance;
  }

  // The duplicate test: does the intersection of the two footprints (with the
  // environment, common to all) infer the instance?
  bool Consistent(const Footprint& a, const Footprint& b, const Key& key) {
    if (IsSubset(a, b) || IsSubset(b, a)) return true;
    Footprint common(a.size());
    for (size_t w = 0; w < a.size(); ++w) common[w] = a[w] & b[w];
    return Infers(common, key);
  }

  // Whether leaves `common` and the environment infer `key`, by the closure
  // C(S) under the domain's rules (cached per leaf set).
  bool Infers(const Footprint& common, const Key& key) {
    if (IsEnvironment(key)) return true;  // Implied by the environment alone.
    if (options_.graph_inference_test == CheckOptions::InferenceTest::kSemantic)
      return InfersSemantically(common, key);
    auto cached = closures_.find(common);
    if (cached == closures_.end()) {
      Graph closure(*index_, static_cast<int>(scenario_.domain.types.size()), uncontrolled_,
                    options_.graph_environment_nodes, static_cast<int>(leaves_.size()), nullptr,
                    options_.max_graph_nodes);
      for (const Key& e : environment_) closure.AddLeaf(e, -1);
      for (int leaf : Members(common)) closure.AddLeaf(leaf_keys_[leaf], leaf);
      for (int level = 1; level <= options_.max_graph_levels; ++level) {
        int added = 0;
        if (!closure.BuildLevel(level, &added) || added == 0) break;
      }
      std::unordered_set<Key, KeyHash> keys;
      for (const Node& n : closure.nodes()) keys.insert(n.key);
      cached = closures_.emplace(common, std::move(keys)).first;
    }
    return cached->second.count(key) > 0;
  }

  // The row of `key` over the robots lies in the span of the rows of the
  // leaves in `common` (environment facts have zero rows).  The leaves' basis
  // is kept per leaf set: many duplicates share one intersection.
  bool InfersSemantically(const Footprint& common, const Key& key) {
    std::unique_ptr<RowEchelon>& basis = semantic_bases_[common];
    if (!basis) {
      basis = std::make_unique<RowEchelon>(robots_.size());
      for (int leaf : Members(common)) {
        const SparseRow row = RobotRow(scenario_.domain, robots_, ToInstance(leaf_keys_[leaf]));
        if (!row.empty()) basis->Insert(row, leaf, nullptr, nullptr);
      }
    }
    const SparseRow target = RobotRow(scenario_.domain, robots_, ToInstance(key));
    if (target.empty()) return true;
    if (!basis->Insert(target, -1, nullptr, nullptr)) return true;  // dependent: inferred
    basis->PopBack();
    return false;
  }

  Derivation Tree(const Graph& graph, int id) const {
    const Node& node = graph.nodes()[id];
    Derivation d;
    d.instance = ToInstance(node.key);
    d.rule = node.rule;
    if (node.rule < 0) {
      d.environment = node.leaf < 0;
      if (node.leaf >= 0) d.leaf = leaves_[node.leaf];
      return d;
    }
    for (int p : node.premises) d.premises.push_back(Tree(graph, p));
    return d;
  }

  std::vector<ConstraintRef> Refs(const Footprint& footprint) const {
    std::vector<ConstraintRef> refs;
    for (int leaf : Members(footprint)) refs.push_back(leaves_[leaf]);
    return refs;
  }

  void Report(const Graph& graph, int existing, const Footprint& footprint, int rule,
              const std::vector<int>& premises, int new_leaf, int level, CheckResult* result) {
    GraphWitness w;
    const Node& old = graph.nodes()[existing];
    w.instance = ToInstance(old.key);
    w.first_footprint = Refs(old.footprint);
    w.second_footprint = Refs(footprint);
    w.first = Tree(graph, existing);
    if (rule < 0) {
      w.second.instance = w.instance;
      w.second.leaf = leaves_[new_leaf];
    } else {
      w.second.instance = w.instance;
      w.second.rule = rule;
      for (int p : premises) w.second.premises.push_back(Tree(graph, p));
    }
    w.level = level;
    result->verdict = Verdict::kIncompatible;
    result->graph_witness = std::move(w);
  }

  const Scenario& scenario_;
  const CheckOptions& options_;
  RobotColumns robots_;
  std::shared_ptr<const RuleIndex> index_;
  Graph* graph_ = nullptr;  // The main graph, while Run builds it.
  int g_type_ = -1;
  std::unordered_map<std::string, int> entity_of_;
  std::vector<std::string> entity_names_;
  std::vector<bool> uncontrolled_;
  std::vector<ConstraintRef> leaves_;
  std::vector<Key> leaf_keys_;
  std::vector<Key> environment_;
  std::map<Footprint, std::unordered_set<Key, KeyHash>> closures_;
  std::map<Footprint, std::unique_ptr<RowEchelon>> semantic_bases_;
};

}  // namespace

void GraphCheck(const Scenario& scenario, const CheckOptions& options, CheckResult* result) {
  GraphChecker checker(scenario, options);
  checker.Run(result);
}

std::vector<Instance> ClosureOf(const Scenario& scenario, const std::vector<Instance>& instances) {
  CheckOptions options;
  GraphChecker checker(scenario, options);
  return checker.Closure(instances);
}

}  // namespace internal

std::vector<Instance> InferenceClosure(const Domain& domain,
                                       const std::vector<Instance>& instances) {
  // Every entity S mentions, as a robot: the closure ignores the environment.
  Scenario scenario;
  scenario.domain = domain;
  std::vector<std::string> ids;
  for (const Instance& instance : instances) {
    internal::Expects(domain.FindType(instance.type) >= 0, "closure of an unknown type");
    for (const std::string& r : instance.referents)
      if (std::find(ids.begin(), ids.end(), r) == ids.end()) ids.push_back(r);
  }
  for (const std::string& id : ids) {
    Robot robot;
    robot.id = id;
    scenario.robots.push_back(robot);
  }
  std::vector<Instance> closure = internal::ClosureOf(scenario, instances);
  std::sort(closure.begin(), closure.end());
  return closure;
}

}  // namespace mtmr
