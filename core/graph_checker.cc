#include "core/graph_checker.h"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <unordered_map>
#include <unordered_set>

#include "core/expects.h"
#include "core/row_echelon.h"
#include "core/semantics.h"

namespace mtmr {
namespace internal {
namespace {

constexpr int kMaxArity = 4;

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

struct CompiledPattern {
  int type;
  std::vector<int> vars;
};

struct CompiledRule {
  std::vector<CompiledPattern> premises;
  CompiledPattern conclusion;
  int variables = 0;
};

// A set of leaf numbers as a bitset of a fixed number of 64-bit words.
using Footprint = std::vector<uint64_t>;

struct Node {
  Key key;
  int level = 0;
  Footprint footprint;
  int rule = -1;               // -1: leaf
  std::vector<int> premises;   // node ids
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

// The graph over one set of leaves.  In checking mode (the main graph) a
// duplicate instance is tested by the footprint intersection; in closure mode
// (deciding whether a set of leaves infers an instance) duplicates are simply
// not added.
class Graph {
 public:
  // uncontrolled[e]: entity e is fixed by the world.  Unless
  // environment_nodes, instances over uncontrolled entities alone are
  // environment facts (NOTES.md) and are not built as nodes.
  Graph(const std::vector<CompiledRule>& rules, int types, const std::vector<bool>& uncontrolled,
        bool environment_nodes, int leaves)
      : rules_(rules), types_(types), entities_(static_cast<int>(uncontrolled.size())),
        words_(std::max(1, (leaves + 63) / 64)),
        uncontrolled_(uncontrolled),
        environment_nodes_(environment_nodes),
        rules_by_type_(types),
        by_type_(types),
        by_slot_(static_cast<size_t>(types) * kMaxArity * uncontrolled.size()) {
    for (size_t r = 0; r < rules_.size(); ++r)
      for (size_t p = 0; p < rules_[r].premises.size(); ++p)
        rules_by_type_[rules_[r].premises[p].type].emplace_back(static_cast<int>(r),
                                                                static_cast<int>(p));
  }

  // Adds a leaf; returns the existing node id if the key is already present.
  int AddLeaf(const Key& key, int leaf, bool* duplicate) {
    auto it = node_of_.find(key);
    if (it != node_of_.end()) {
      *duplicate = true;
      return it->second;
    }
    *duplicate = false;
    Node node;
    node.key = key;
    node.leaf = leaf;
    node.footprint = LeafSet(words_, leaf);
    return Append(std::move(node));
  }

  // A rule application found while building a level.  Return false to stop.
  using OnDuplicate = std::function<bool(int existing, const Footprint& footprint, int rule,
                                         const std::vector<int>& premises)>;

  // Builds level `level` from the nodes of the previous level.  Returns false
  // if on_duplicate stopped it.  *added receives the number of new nodes.
  bool BuildLevel(int level, const OnDuplicate& on_duplicate, int* added,
                  const Key* stop_at, bool* found) {
    const int delta_begin = level_begin_;
    const int delta_end = static_cast<int>(nodes_.size());
    level_begin_ = delta_end;
    std::vector<int> binding;
    std::vector<int> premises;
    bool go_on = true;
    for (int n = delta_begin; n < delta_end && go_on; ++n) {
      const Key delta = nodes_[n].key;  // nodes_ grows below: copy.
      for (const auto& [r, p] : rules_by_type_[delta.type]) {
        const CompiledRule& rule = rules_[r];
        binding.assign(rule.variables, -1);
        premises.assign(rule.premises.size(), -1);
        if (!Bind(rule.premises[p], delta, &binding)) continue;
        premises[p] = n;
        go_on = Join(rule, r, p, 0, delta_begin, delta_end, level, &binding, &premises,
                     on_duplicate, stop_at, found);
        if (!go_on) break;
      }
    }
    *added = static_cast<int>(nodes_.size()) - delta_end;
    return go_on;
  }

  const std::vector<Node>& nodes() const { return nodes_; }
  int Find(const Key& key) const {
    auto it = node_of_.find(key);
    return it == node_of_.end() ? -1 : it->second;
  }
  size_t size() const { return nodes_.size(); }

 private:
  int Append(Node node) {
    const int id = static_cast<int>(nodes_.size());
    node_of_.emplace(node.key, id);
    by_type_[node.key.type].push_back(id);
    for (int pos = 0; pos < kMaxArity && node.key.refs[pos] >= 0; ++pos)
      by_slot_[Slot(node.key.type, pos, node.key.refs[pos])].push_back(id);
    nodes_.push_back(std::move(node));
    return id;
  }

  size_t Slot(int type, int pos, int entity) const {
    return (static_cast<size_t>(type) * kMaxArity + pos) * entities_ + entity;
  }

  // Binds the pattern's variables to the key's referents; distinct variables
  // must take distinct entities.
  static bool Bind(const CompiledPattern& pattern, const Key& key, std::vector<int>* binding) {
    if (pattern.type != key.type) return false;
    for (size_t i = 0; i < pattern.vars.size(); ++i) {
      const int v = pattern.vars[i];
      const int e = key.refs[i];
      if ((*binding)[v] >= 0) {
        if ((*binding)[v] != e) return false;
      } else {
        for (int b : *binding)
          if (b == e) return false;
        (*binding)[v] = e;
      }
    }
    return true;
  }

  bool Join(const CompiledRule& rule, int r, int delta_premise, size_t q, int delta_begin,
            int delta_end, int level, std::vector<int>* binding, std::vector<int>* premises,
            const OnDuplicate& on_duplicate, const Key* stop_at, bool* found) {
    if (q == rule.premises.size()) return Conclude(rule, r, level, *binding, *premises,
                                                   on_duplicate, stop_at, found);
    if (static_cast<int>(q) == delta_premise)
      return Join(rule, r, delta_premise, q + 1, delta_begin, delta_end, level, binding,
                  premises, on_duplicate, stop_at, found);
    const CompiledPattern& pattern = rule.premises[q];
    // Premises before the delta premise come from older levels only, so each
    // application is enumerated once.
    const int limit = static_cast<int>(q) < delta_premise ? delta_begin : delta_end;
    const std::vector<int>* candidates = &by_type_[pattern.type];
    // The most selective index among the already bound positions.
    for (size_t i = 0; i < pattern.vars.size(); ++i) {
      const int e = (*binding)[pattern.vars[i]];
      if (e < 0) continue;
      const std::vector<int>* slot = &by_slot_[Slot(pattern.type, static_cast<int>(i), e)];
      if (slot->size() < candidates->size()) candidates = slot;
    }
    // Variables this premise binds afresh, to unbind after each candidate.
    std::array<int, kMaxArity> fresh{};
    int fresh_count = 0;
    for (int v : pattern.vars)
      if ((*binding)[v] < 0) fresh[fresh_count++] = v;
    // Appending nodes may reallocate the list: index it, never iterate it.
    for (size_t i = 0; i < candidates->size(); ++i) {
      const int c = (*candidates)[i];
      if (c >= limit) break;  // Lists are in id order.
      const bool bound = Bind(pattern, nodes_[c].key, binding);
      bool go_on = true;
      if (bound) {
        (*premises)[q] = c;
        go_on = Join(rule, r, delta_premise, q + 1, delta_begin, delta_end, level, binding,
                     premises, on_duplicate, stop_at, found);
      }
      for (int k = 0; k < fresh_count; ++k) (*binding)[fresh[k]] = -1;
      if (!go_on) return false;
    }
    return true;
  }

  bool Conclude(const CompiledRule& rule, int r, int level, const std::vector<int>& binding,
                const std::vector<int>& premises, const OnDuplicate& on_duplicate,
                const Key* stop_at, bool* found) {
    Key key;
    key.type = rule.conclusion.type;
    for (size_t i = 0; i < rule.conclusion.vars.size(); ++i)
      key.refs[i] = binding[rule.conclusion.vars[i]];
    Footprint& footprint = scratch_;  // Reused: most applications add no node.
    footprint.assign(words_, 0);
    for (int p : premises)
      for (int w = 0; w < words_; ++w) footprint[w] |= nodes_[p].footprint[w];
    bool environment_fact = true;
    for (size_t i = 0; i < rule.conclusion.vars.size(); ++i)
      environment_fact = environment_fact && uncontrolled_[key.refs[i]];
    if (environment_fact) {
      // An instance over uncontrolled entities alone is an environment fact
      // (NOTES.md), whatever derivation reached it: its footprint is empty
      // and a duplicate of it is consistent.  It joins the graph as an
      // environment leaf, so later derivations through it carry no task
      // constraints it does not need.
      if (!environment_nodes_ || node_of_.count(key)) return true;
      Node node;
      node.key = key;
      node.level = level;
      node.footprint.assign(words_, 0);
      Append(std::move(node));
      return true;
    }
    if (stop_at && key == *stop_at) {
      *found = true;
      return false;
    }
    auto it = node_of_.find(key);
    if (it != node_of_.end()) {
      if (!on_duplicate) return true;
      return on_duplicate(it->second, footprint, r, premises);
    }
    Node node;
    node.key = key;
    node.level = level;
    node.footprint = footprint;
    node.rule = r;
    node.premises = premises;
    Append(std::move(node));
    return true;
  }

  const std::vector<CompiledRule>& rules_;
  int types_;
  int entities_;
  int words_;
  Footprint scratch_;
  const std::vector<bool>& uncontrolled_;
  bool environment_nodes_;
  std::vector<std::vector<std::pair<int, int>>> rules_by_type_;  // (rule, premise)
  std::vector<std::vector<int>> by_type_;
  std::vector<std::vector<int>> by_slot_;
  std::unordered_map<Key, int, KeyHash> node_of_;
  std::vector<Node> nodes_;
  int level_begin_ = 0;
};

class GraphChecker {
 public:
  GraphChecker(const Scenario& scenario, const CheckOptions& options)
      : scenario_(scenario), options_(options), robots_(scenario) {
    const Domain& domain = scenario.domain;
    for (const Robot& r : scenario.robots) Entity(r.id, false);
    for (const Target& t : scenario.targets) Entity(t.id, true);
    for (const Rule& rule : domain.rules) {
      CompiledRule compiled;
      std::map<std::string, int> vars;
      auto compile = [&](const Instance& instance) {
        CompiledPattern p{domain.FindType(instance.type), {}};
        Expects(p.type >= 0, "rule over an unknown type");
        for (const std::string& v : instance.referents)
          p.vars.push_back(vars.emplace(v, static_cast<int>(vars.size())).first->second);
        return p;
      };
      for (const Instance& premise : rule.premises) compiled.premises.push_back(compile(premise));
      compiled.conclusion = compile(rule.conclusion);
      compiled.variables = static_cast<int>(vars.size());
      rules_.push_back(std::move(compiled));
    }
    g_type_ = domain.FindType("G");
  }

  void Run(CheckResult* result) {
    const int types = static_cast<int>(scenario_.domain.types.size());
    int task_leaves = 0;
    for (const Task& task : scenario_.tasks)
      for (const Constraint& c : task.constraints)
        if (!IsEnvironment(ToKey(c.instance))) ++task_leaves;
    words_ = std::max(1, (task_leaves + 63) / 64);
    Graph graph(rules_, types, uncontrolled_, options_.graph_environment_nodes, task_leaves);
    // Level 0: the task constraints, and the environment facts.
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
        const int leaf = static_cast<int>(leaves_.size());
        leaves_.push_back({static_cast<int>(t), static_cast<int>(c)});
        leaf_keys_.push_back(key);
        bool duplicate = false;
        const int existing = graph.AddLeaf(key, leaf, &duplicate);
        const Footprint mine = LeafSet(words_, leaf);
        if (duplicate && !Consistent(graph.nodes()[existing].footprint, mine, key)) {
          Report(graph, existing, mine, -1, {}, leaf, 0, result);
          return;
        }
      }
    }
    for (const Key& key : environment_) {
      bool duplicate = false;
      graph.AddLeaf(key, -1, &duplicate);
    }
    int level = 0;
    bool stopped = false;
    while (true) {
      ++level;
      if (level > options_.max_graph_levels ||
          static_cast<int>(graph.size()) > options_.max_graph_nodes) {
        result->verdict = Verdict::kLimitReached;
        break;
      }
      int added = 0;
      bool found = false;
      const bool go_on = graph.BuildLevel(
          level,
          [&](int existing, const Footprint& footprint, int rule, const std::vector<int>& premises) {
            const Footprint& old = graph.nodes()[existing].footprint;
            if (Consistent(old, footprint, graph.nodes()[existing].key)) return true;
            Report(graph, existing, footprint, rule, premises, -1, level, result);
            stopped = true;
            return false;
          },
          &added, nullptr, &found);
      if (!go_on || stopped) break;
      if (added == 0) {
        result->verdict = Verdict::kCompatible;
        break;
      }
    }
    result->graph_levels = level;
    result->graph_nodes = static_cast<int>(graph.size());
  }

 public:
  // C(S) for instances over the scenario's entities (no environment).
  std::vector<Instance> Closure(const std::vector<Instance>& instances) {
    const int types = static_cast<int>(scenario_.domain.types.size());
    Graph graph(rules_, types, uncontrolled_, true, static_cast<int>(instances.size()));
    bool duplicate = false;
    for (size_t i = 0; i < instances.size(); ++i)
      graph.AddLeaf(ToKey(instances[i]), static_cast<int>(i), &duplicate);
    for (int level = 1;; ++level) {
      int added = 0;
      bool found = false;
      graph.BuildLevel(level, nullptr, &added, nullptr, &found);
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
      Graph closure(rules_, static_cast<int>(scenario_.domain.types.size()), uncontrolled_,
                    options_.graph_environment_nodes, static_cast<int>(leaves_.size()));
      bool duplicate = false;
      for (int leaf : Members(common)) closure.AddLeaf(leaf_keys_[leaf], leaf, &duplicate);
      for (const Key& e : environment_) closure.AddLeaf(e, -1, &duplicate);
      for (int level = 1; level <= options_.max_graph_levels; ++level) {
        int added = 0;
        bool found = false;
        closure.BuildLevel(level, nullptr, &added, nullptr, &found);
        if (added == 0) break;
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
  std::vector<CompiledRule> rules_;
  int g_type_ = -1;
  std::unordered_map<std::string, int> entity_of_;
  std::vector<std::string> entity_names_;
  std::vector<bool> uncontrolled_;
  std::vector<ConstraintRef> leaves_;
  std::vector<Key> leaf_keys_;
  std::vector<Key> environment_;
  int words_ = 1;
  RobotColumns robots_;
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
