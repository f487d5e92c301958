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
  bool operator==(const Key& o) const {
    return type == o.type && refs[0] == o.refs[0] && refs[1] == o.refs[1] &&
           refs[2] == o.refs[2] && refs[3] == o.refs[3];
  }
};

struct KeyHash {
  size_t operator()(const Key& k) const {
    size_t h = static_cast<size_t>(k.type) * 0x9E3779B97F4A7C15ull;
    for (int r : k.refs) h = (h ^ static_cast<size_t>(r + 1)) * 0x100000001B3ull;
    return h;
  }
};

// Lists of node ids by instance (or index key): open addressing with linear
// probing, which the joins' lookups need to be cheap.  References returned
// stay valid until the next insertion of a new key.
template <typename T>
class KeyLists {
 public:
  KeyLists() : slots_(16), mask_(15) {}

  // The list of `key`, or nullptr when it has none.
  const std::vector<T>* Find(const Key& key) const {
    for (size_t i = Hash(key) & mask_;; i = (i + 1) & mask_) {
      const Slot& slot = slots_[i];
      if (slot.list < 0) return nullptr;
      if (slot.key == key) return &lists_[slot.list];
    }
  }

  // The list of `key`, made empty if it had none.
  std::vector<T>& operator[](const Key& key) {
    for (size_t i = Hash(key) & mask_;; i = (i + 1) & mask_) {
      Slot& slot = slots_[i];
      if (slot.list >= 0) {
        if (slot.key == key) return lists_[slot.list];
        continue;
      }
      if (2 * (lists_.size() + 1) > slots_.size()) {
        Grow();
        return (*this)[key];
      }
      slot.key = key;
      slot.list = static_cast<int>(lists_.size());
      lists_.emplace_back();
      return lists_.back();
    }
  }

 private:
  struct Slot {
    Key key;
    int list = -1;  // Index into lists_, or -1 for an empty slot.
  };

  // The fields packed into one word (exact while types and entities stay
  // below 4,096; beyond, keys merely collide more), then mixed.
  static size_t Hash(const Key& key) {
    uint64_t h = static_cast<uint64_t>(key.type) & 0xFFF;
    for (int r : key.refs) h = h << 12 | (static_cast<uint64_t>(r + 1) & 0xFFF);
    h ^= h >> 33;
    h *= 0xFF51AFD7ED558CCDull;
    h ^= h >> 33;
    return static_cast<size_t>(h);
  }

  void Grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.size() * 2, Slot{});
    mask_ = slots_.size() - 1;
    for (const Slot& slot : old) {
      if (slot.list < 0) continue;
      size_t i = Hash(slot.key) & mask_;
      while (slots_[i].list >= 0) i = (i + 1) & mask_;
      slots_[i] = slot;
    }
  }

  std::vector<Slot> slots_;
  size_t mask_;
  std::vector<std::vector<T>> lists_;
};

// Lists of node ids by instance (or index key): for a type whose entity
// tuples are few (entities^arity up to kMaxDenseSlots over all types), a
// dense table indexed by the tuple, since the joins look instances up in
// their inner loop; for the others, KeyLists.  A key of a type of arity k has
// its entities at positions 0 .. k-1.  References returned stay valid until
// the next insertion of a new key.
template <typename T>
class InstanceLists {
 public:
  InstanceLists() = default;
  // arities[type]: the number of entities of a key of that type, or -1 for
  // a type that has no keys.
  InstanceLists(const std::vector<int>& arities, int entities)
      : arities_(arities), offsets_(arities.size(), -1), entities_(entities) {
    size_t total = 0;
    for (size_t type = 0; type < arities.size(); ++type) {
      if (arities[type] < 0) continue;
      size_t size = 1;
      for (int i = 0; i < arities[type] && size <= kMaxDenseSlots; ++i)
        size *= static_cast<size_t>(entities);
      if (total + size > kMaxDenseSlots) continue;
      offsets_[type] = static_cast<int64_t>(total);
      total += size;
    }
    slots_.assign(total, -1);
  }

  // The list of `key`, or nullptr when it has none.
  const std::vector<T>* Find(const Key& key) const {
    const int64_t offset = offsets_[key.type];
    if (offset < 0) return hashed_.Find(key);
    const int list = slots_[offset + Tuple(key)];
    return list < 0 ? nullptr : &lists_[list];
  }

  // The list of the instance `pattern` names when its variables take the
  // entities in `binding`, or nullptr when it has none.
  const std::vector<T>* Find(const PlanPattern& pattern, const std::vector<int>& binding) const {
    const int64_t offset = offsets_[pattern.type];
    if (offset < 0) {
      Key key;
      key.type = pattern.type;
      for (int i = 0; i < pattern.arity; ++i) key.refs[i] = binding[pattern.vars[i]];
      return hashed_.Find(key);
    }
    int64_t tuple = 0;
    for (int i = pattern.arity; i-- > 0;) tuple = tuple * entities_ + binding[pattern.vars[i]];
    const int list = slots_[offset + tuple];
    return list < 0 ? nullptr : &lists_[list];
  }

  // The list of `key`, made empty if it had none.
  std::vector<T>& operator[](const Key& key) {
    const int64_t offset = offsets_[key.type];
    if (offset < 0) return hashed_[key];
    int& list = slots_[offset + Tuple(key)];
    if (list < 0) {
      list = static_cast<int>(lists_.size());
      lists_.emplace_back();
    }
    return lists_[list];
  }

 private:
  static constexpr size_t kMaxDenseSlots = size_t{1} << 20;

  int64_t Tuple(const Key& key) const {
    int64_t tuple = 0;
    for (int i = arities_[key.type]; i-- > 0;) tuple = tuple * entities_ + key.refs[i];
    return tuple;
  }

  std::vector<int> arities_;
  std::vector<int64_t> offsets_;  // per type: its first slot, or -1 (hashed)
  int64_t entities_ = 0;
  std::vector<int> slots_;        // list number, or -1
  std::vector<std::vector<T>> lists_;
  KeyLists<T> hashed_;
};

// A node in a round's index: its id, and the set of its entities (bit e for
// entity e, when there are at most 64 entities; else 0), which rejects most
// candidates of a join step without reading the node.
struct Candidate {
  int id;
  uint64_t entities;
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

// The graph over one set of leaves, built smallest footprint first.
//
// Every derivation of an instance whose footprint is minimal (no other
// derivation of it uses a subset of its leaves) becomes a node; its level is
// one more than its premises' highest (leaves: level 0), as in the paper.
// New derivations wait in an agenda ordered by footprint size and join the
// graph in that order, first with the small rules (round 0) until these
// derive nothing more, then with the large rules (round 1): the first time,
// all nodes at once, each large rule joined over them by one plan; after
// that, each new node as the newest premise.  With deep rules over
// single-constraint nodes (CheckOptions::DeepRules), round 2 joins the nodes
// whose footprint holds at most one leaf with the deep rules, in the same
// way, before round 1.  Within a round a derivation that uses fewer leaves
// than another joins first, so little join work is spent on a derivation
// that a smaller one later makes redundant.  The set of nodes (instance and
// footprint) is the same as a level-by-level construction with the same
// rule scopes reaches, whatever the order of tasks, constraints and rules
// (docs/checkers.md, "Why the method is complete").
//
// In checking mode (the main graph) each derivation is tested, when it is
// made, against every other derivation of its instance; in closure mode (no
// callback) only the first derivation of each instance is kept.
class Graph {
 public:
  // Node `added` has the instance of node `existing`, with a footprint
  // neither contains.  Return false to stop (the footprints' intersection
  // does not infer the instance).
  using OnDuplicate = std::function<bool(int existing, int added)>;

  // uncontrolled[e]: entity e is fixed by the world.  Unless
  // environment_nodes, instances over uncontrolled entities alone are
  // environment facts (NOTES.md) and are not built as nodes.
  // arities[type]: the number of referents of each type.
  Graph(const RuleIndex& index, const std::vector<int>& arities,
        const std::vector<bool>& uncontrolled,
        bool environment_nodes, int leaves, OnDuplicate on_duplicate, int max_nodes,
        int max_levels, int64_t max_matches = 0)
      : index_(index),
        words_(std::max(1, (leaves + 63) / 64)),
        uncontrolled_(uncontrolled),
        environment_nodes_(environment_nodes),
        on_duplicate_(std::move(on_duplicate)),
        max_nodes_(max_nodes),
        max_levels_(max_levels),
        max_matches_(max_matches),
        entities_(static_cast<int>(uncontrolled.size())),
        live_(arities, entities_) {
    const int types = static_cast<int>(arities.size());
    // The index keys' arities: the bound positions of masks of two or more.
    std::vector<int> bound_arities(static_cast<size_t>(types) << kMaxArity, -1);
    for (int type = 0; type < types; ++type)
      for (int mask = 0; mask < (1 << arities[type]); ++mask)
        if (__builtin_popcount(mask) >= 2)
          bound_arities[(type << kMaxArity) + mask] = __builtin_popcount(mask);
    for (Round& round : rounds_) {
      round.by_bound = InstanceLists<Candidate>(bound_arities, entities_);
      round.by_type.resize(types);
      round.by_position.resize(static_cast<size_t>(types) * kMaxArity * uncontrolled.size());
    }
    binding_.assign(std::max(index_.max_variables, kMaxArity), -1);
    unions_.assign(static_cast<size_t>(index_.max_premises + 1) * words_, 0);
    // Per walk depth; Walk holds pointers into them while it recurses.
    residuals_.resize(index_.max_premises + 1);
    by_entity_.resize(index_.max_premises + 1);
    used_.assign(uncontrolled.size(), 0);
  }

  // Adds a task leaf (leaf >= 0) or an environment leaf (leaf == -1) to the
  // agenda.  Returns false if a limit stopped the graph.
  bool AddLeaf(const Key& key, int leaf) {
    path_.clear();
    return Derive(key, LeafSet(words_, leaf).data(), -1, leaf, nullptr, 0);
  }

  // Joins the agenda's derivations to the graph until none waits: in round
  // 0 with the small rules, smallest footprint first; when round 0 has
  // nothing left, round 2 joins the deep rules (single-constraint nodes
  // only) and then round 1 the large rules: the first time every waiting
  // node at once (RuleIndex::roots[4] and roots[2], one plan per rule, no
  // newest premise), later the smallest waiting node as the newest premise.
  // Returns false if the duplicate test or a limit stopped it.
  bool Build() {
    for (;;) {
      int id = Pop(&rounds_[0]);
      if (id >= 0) {
        if (!Join(0, id)) return false;
        continue;
      }
      if (!batch_done_) {
        // The first time round 0 is done: every waiting single-constraint
        // node joins round 2 at once, and the deep rules' all-node plans
        // join them; then every waiting node joins round 1 at once, and the
        // large rules' all-node plans join them.  The deep rules first:
        // fewer nodes, and a conflict found there ends the graph before the
        // large batch.
        batch_done_ = true;
        if (!JoinBatch(&rounds_[2], index_.roots[4])) return false;
        if (!JoinBatch(&rounds_[1], index_.roots[2])) return false;
        continue;
      }
      id = Pop(&rounds_[2]);
      if (id >= 0) {
        if (!Join(2, id)) return false;
        continue;
      }
      id = Pop(&rounds_[1]);
      if (id < 0) break;
      if (!Join(1, id)) return false;
    }
    return !stopped_;
  }

  const std::vector<Node>& nodes() const { return nodes_; }
  // The nodes in the graph: derivations that joined it and that no smaller
  // derivation superseded since.
  int size() const {
    int count = 0;
    for (size_t id = 0; id < nodes_.size(); ++id) count += InGraph(static_cast<int>(id));
    return count;
  }
  // The highest level of a node in the graph.
  int levels() const {
    int levels = 0;
    for (size_t id = 0; id < nodes_.size(); ++id)
      if (InGraph(static_cast<int>(id))) levels = std::max(levels, nodes_[id].level);
    return levels;
  }
  bool limit_reached() const { return limit_reached_; }
  // Whether node `id` is in the graph.
  bool InGraph(int id) const { return rounds_[0].joined[id] && !dominated_[id]; }

 private:
  struct Bucket {
    std::vector<int> ids;
    size_t head = 0;  // ids before it have left the agenda
  };
  // Round 0 joins nodes with the small rules, round 1 with the large ones,
  // round 2 the single-constraint nodes with the deep rules
  // (RuleIndex::roots).
  struct Round {
    // agenda[k]: derivations with k leaves waiting to join the round, in
    // the order made; no bucket before next_size holds any.
    std::vector<Bucket> agenda;
    size_t next_size = 0;
    std::vector<uint8_t> joined;  // per derivation
    // The nodes that joined the round by type, and by type and the
    // referents at two or more positions, in the order they joined.
    std::vector<std::vector<Candidate>> by_type;
    InstanceLists<Candidate> by_bound;
    // The same by type and the referent at one position, densely.
    std::vector<std::vector<Candidate>> by_position;
  };

  // The index key of the nodes of `type` with these entities at the
  // positions in `mask` (other positions ignored): of type type * 2^kMaxArity
  // + mask, with the entities in position order.
  static Key BoundKey(int type, int mask, const std::array<int, kMaxArity>& entities) {
    Key key;
    key.type = type * (1 << kMaxArity) + mask;
    int k = 0;
    for (int i = 0; i < kMaxArity; ++i)
      if (mask >> i & 1) key.refs[k++] = entities[i];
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

  const uint64_t* FootprintOf(int id) const {
    return footprints_.data() + static_cast<size_t>(id) * words_;
  }

  // Whether the leaves in `a` are all in `b` (words_ words each).
  bool Within(const uint64_t* a, const uint64_t* b) const {
    if (words_ == 1) return (a[0] & ~b[0]) == 0;
    for (int w = 0; w < words_; ++w)
      if (a[w] & ~b[w]) return false;
    return true;
  }

  // Whether one of the derivations `live` uses a subset of `footprint` (then
  // a derivation with `footprint` adds nothing).
  bool HasDerivationWithin(const std::vector<int>& live, const uint64_t* footprint) const {
    for (int id : live)
      if (Within(FootprintOf(id), footprint)) return true;
    return false;
  }

  // The next derivation waiting for `round`, smallest footprint first and in
  // the order made among equals; -1 when none waits.
  int Pop(Round* round) {
    for (; round->next_size < round->agenda.size(); ++round->next_size) {
      Bucket& bucket = round->agenda[round->next_size];
      while (bucket.head < bucket.ids.size()) {
        const int id = bucket.ids[bucket.head++];
        if (!dominated_[id]) return id;
      }
      bucket = Bucket{};
    }
    return -1;
  }

  void Push(Round* round, int id, size_t size) {
    if (round->agenda.size() <= size) round->agenda.resize(size + 1);
    round->agenda[size].ids.push_back(id);
    round->next_size = std::min(round->next_size, size);
  }

  // Node `id` joins round `r`: every application of the round's rules in
  // which it is the newest premise.  Joining round 0 is joining the graph.
  bool Join(int r, int id) {
    Round& round = rounds_[r];
    if (r == 0) {
      const size_t size = Size(FootprintOf(id));
      Push(&rounds_[1], id, size);
      if (size <= 1 && index_.deep_rules > 0) Push(&rounds_[2], id, size);
    }
    round.joined[id] = 1;
    Index(&round, id);
    round_ = &round;
    return WalkFrom(index_.roots[r == 2 ? 3 : r], id);
  }

  // Every node waiting for `round` joins it at once, then each of them is
  // the first premise of the all-node plans under `roots`: one application
  // of each rule per set of premises, none missed.  Returns false if the
  // duplicate test or a limit stopped it.
  bool JoinBatch(Round* round, const std::vector<int>& roots) {
    std::vector<int> batch;
    for (int id; (id = Pop(round)) >= 0;) {
      round->joined[id] = 1;
      Index(round, id);
      batch.push_back(id);
    }
    round_ = round;
    for (int member : batch)
      if (!dominated_[member] && !WalkFrom(roots, member)) return false;
    return true;
  }

  // Every application of the plans under `roots` whose first premise is
  // node `id`, among the nodes that joined round_.
  bool WalkFrom(const std::vector<int>& roots, int id) {
    const Key key = nodes_[id].key;
    const int root = roots[key.type];
    if (root < 0) return true;
    const TrieNode& trie = index_.nodes[root];
    for (int i = 0; i < trie.bound_after; ++i) {
      binding_[i] = key.refs[i];
      ++used_[key.refs[i]];
      used_entities_ ^= EntityBit(key.refs[i]);
    }
    newest_ = id;
    path_.assign(1, id);
    std::copy(FootprintOf(id), FootprintOf(id) + words_, unions_.begin());
    const bool go_on = (!trie.subtree_conclusions.empty() &&
                        Covered(trie.subtree_conclusions, unions_.data())) ||
                       Walk(root);
    for (int i = 0; i < trie.bound_after; ++i) {
      --used_[key.refs[i]];
      used_entities_ ^= EntityBit(key.refs[i]);
    }
    return go_on;
  }

  // The union of the footprints of path_[0 .. depth].
  uint64_t* UnionAt(size_t depth) { return unions_.data() + depth * words_; }
  const uint64_t* UnionAt(size_t depth) const { return unions_.data() + depth * words_; }

  // Concludes the rules of trie node `at`, then matches its children.  The
  // caller has found that the path's footprint does not cover the node's
  // subtree conclusions (TrieNode::subtree_conclusions).
  bool Walk(int at) {
    const TrieNode& trie = index_.nodes[at];
    if (!trie.conclusions.empty() && !Conclude(trie)) return false;
    const size_t depth = path_.size();
    for (int child : trie.children) {
      const TrieNode& next = index_.nodes[child];
      const JoinStep& step = next.step;
      const PlanPattern& pattern = step.pattern;
      Step here;
      here.child = child;
      here.depth = depth;
      std::array<int, kMaxArity> entities{-1, -1, -1, -1};
      here.mask = next.bound_mask;
      for (int i = 0; i < pattern.arity; ++i) {
        if (!(here.mask >> i & 1)) continue;
        entities[i] = binding_[pattern.vars[i]];
        here.bound_entities |= EntityBit(entities[i]);
      }
      const std::vector<Candidate>* candidates = Lookup(pattern.type, here.mask, entities);
      if (!candidates) continue;
      // When the conclusions below are bound already, a candidate's
      // footprint alone tells whether the walk below it would be covered;
      // when the step binds them, the test follows the match.
      if (next.conclusions_bound_before) {
        here.groups = Residuals(next.subtree_conclusions, depth);
        if (here.groups < 0) continue;  // Covered whatever the candidate.
        here.residuals = residuals_[depth].data();
      }
      // A step over many candidates that binds one variable of the
      // conclusions below: what covers them, per entity that variable takes,
      // and then only the candidates with an entity whose conclusions the
      // path's footprint does not cover yet.
      const int position = next.conclusion_position;
      if (position >= 0 && candidates->size() > 2 * static_cast<size_t>(entities_)) {
        ResidualsByEntity(next.subtree_conclusions, pattern.vars[position], depth);
        const EntityResiduals& table = by_entity_[depth];
        for (int e = 0; e < entities_; ++e) {
          if (table.groups[e] < 0) continue;  // covered, or a bound variable has e
          here.groups = table.groups[e];
          here.residuals = table.residuals.data() + table.offsets[e];
          entities[position] = e;
          const std::vector<Candidate>* with_e =
              Lookup(pattern.type, here.mask | 1 << position, entities);
          if (with_e && !JoinEach(*with_e, here)) return false;
        }
        continue;
      }
      here.test_after_match = !next.subtree_conclusions.empty() && !next.conclusions_bound_before;
      if (!JoinEach(*candidates, here)) return false;
    }
    return true;
  }

  // A join step of Walk: the trie node `child` at walk depth `depth`.
  struct Step {
    int child = -1;
    size_t depth = 0;
    int mask = 0;                 // the pattern's bound positions
    uint64_t bound_entities = 0;  // the entities at them (EntityBit)
    // When groups > 0: a candidate whose footprint covers these residuals
    // (CoveredWith) is skipped; groups == 0: no such test.
    int groups = 0;
    const uint64_t* residuals = nullptr;
    // Whether coverage is to be tested after the match (the step binds the
    // conclusions below, and no residuals stand for the test).
    bool test_after_match = false;
  };

  // The nodes of the round of `type` with `entities` at the positions in
  // `mask`, from the index of every combination of positions; nullptr if none.
  const std::vector<Candidate>* Lookup(int type, int mask,
                                       const std::array<int, kMaxArity>& entities) const {
    if (mask == 0) return &round_->by_type[type];
    if (const int position = OnlyPosition(mask); position >= 0)
      return &round_->by_position[PositionIndex(type, position, entities[position])];
    return round_->by_bound.Find(BoundKey(type, mask, entities));
  }

  // Matches step `here` against each of `candidates` and walks on below it.
  bool JoinEach(const std::vector<Candidate>& candidates, const Step& here) {
    const TrieNode& next = index_.nodes[here.child];
    const JoinStep& step = next.step;
    const PlanPattern& pattern = step.pattern;
    uint64_t* footprint = UnionAt(here.depth);
    const uint64_t* before = UnionAt(here.depth - 1);
    // Every node in the lists has joined the round (a smaller derivation
    // may have superseded it since).  A premise before the newest one in
    // the rule's order must be an older node, so that each application is
    // enumerated once.  Nothing is added to the lists during the walk (new
    // derivations wait in the agenda).
    const int excluded = step.older_only ? newest_ : -1;
    for (const Candidate& candidate : candidates) {
      // A candidate's entities at the bound positions are the bound ones;
      // one at a fresh position that a variable has already taken fails
      // the match.
      if ((candidate.entities & used_entities_) != here.bound_entities) continue;
      const int id = candidate.id;
      if (id == excluded || dominated_[id]) continue;
      const uint64_t* own = FootprintOf(id);
      if (here.groups > 0 && CoveredWith(here.residuals, here.groups, own)) continue;
      if (!Match(pattern, step.bound_before, keys_[id])) continue;
      if (max_matches_ > 0 && ++matches_ > max_matches_) {
        limit_reached_ = true;
        stopped_ = true;
        return false;
      }
      for (int w = 0; w < words_; ++w) footprint[w] = before[w] | own[w];
      if (here.test_after_match && Covered(next.subtree_conclusions, footprint)) continue;
      path_.push_back(id);
      Mark(pattern, step.bound_before, 1);
      const bool go_on = Walk(here.child);
      Mark(pattern, step.bound_before, -1);
      path_.pop_back();
      if (!go_on) return false;
    }
    return true;
  }

  // Whether `key` matches `pattern`: bound variables agree, fresh ones take
  // entities no bound variable has (distinct variables, distinct entities:
  // used_ counts the bound variables of each entity).  Binds the fresh
  // variables; Mark then records them as used.
  bool Match(const PlanPattern& pattern, int bound_before, const Key& key) {
    for (int i = 0; i < pattern.arity; ++i) {
      const int v = pattern.vars[i];
      const int e = key.refs[i];
      if (v < bound_before) {
        if (binding_[v] != e) return false;
      } else {
        if (used_[e]) return false;
        binding_[v] = e;
      }
    }
    return true;
  }

  // Adds (delta 1) or removes (-1) the fresh variables of a match of
  // `pattern` to the used entities.
  void Mark(const PlanPattern& pattern, int bound_before, int delta) {
    for (int i = 0; i < pattern.arity; ++i) {
      if (pattern.vars[i] < bound_before) continue;
      const int e = binding_[pattern.vars[i]];
      used_[e] += delta;
      used_entities_ ^= EntityBit(e);
    }
  }

  // The bit of entity e in Candidate::entities (0 beyond 64 entities).
  uint64_t EntityBit(int e) const { return entities_ <= 64 ? uint64_t{1} << e : 0; }

  // Whether every one of `conclusions` (over the bound variables) already
  // has a derivation whose footprint lies within the path's: then every
  // application below derives nothing new (footprints only grow).
  bool Covered(const std::vector<PlanPattern>& conclusions, const uint64_t* footprint) const {
    for (const PlanPattern& pattern : conclusions) {
      const std::vector<int>* live = live_.Find(pattern, binding_);
      if (!live || live->empty()) return false;
      // In closure mode the instance being present is enough.
      if (on_duplicate_ && !HasDerivationWithin(*live, footprint)) return false;
    }
    return true;
  }

  // For a step whose conclusions are bound before it, at walk depth
  // `depth`: the leaves each live derivation of each conclusion has outside
  // the path's footprint, into residuals_[depth] as one group per
  // conclusion (its number of derivations, then words_ words for each).
  // Returns the number of groups; 0 when some conclusion has no derivation
  // (every candidate must be walked); -1 when the path's footprint already
  // covers them all.
  int Residuals(const std::vector<PlanPattern>& conclusions, size_t depth) {
    residuals_[depth].clear();
    return AppendResiduals(conclusions, UnionAt(depth - 1), &residuals_[depth]);
  }

  // The same for the conclusions under the current binding and `footprint`,
  // appended to `out`.
  int AppendResiduals(const std::vector<PlanPattern>& conclusions, const uint64_t* footprint,
                      std::vector<uint64_t>* residuals) const {
    std::vector<uint64_t>& out = *residuals;
    bool all_covered = true;
    for (const PlanPattern& pattern : conclusions) {
      const std::vector<int>* live = live_.Find(pattern, binding_);
      if (!live || live->empty()) return 0;
      if (!on_duplicate_) continue;  // Closure mode: present is enough.
      bool covered = false;
      out.push_back(live->size());
      for (int id : *live) {
        const uint64_t* own = FootprintOf(id);
        bool empty = true;
        for (int w = 0; w < words_; ++w) {
          const uint64_t rest = own[w] & ~footprint[w];
          empty = empty && rest == 0;
          out.push_back(rest);
        }
        covered = covered || empty;
      }
      all_covered = all_covered && covered;
    }
    return all_covered ? -1 : static_cast<int>(conclusions.size());
  }

  // For a step that binds one variable of the conclusions below it
  // (TrieNode::conclusion_position), at walk depth `depth`: the Residuals of
  // the conclusions for each entity that variable can take, into
  // by_entity_[depth].
  void ResidualsByEntity(const std::vector<PlanPattern>& conclusions, int variable,
                         size_t depth) {
    EntityResiduals& table = by_entity_[depth];
    table.groups.assign(entities_, -1);
    table.offsets.resize(entities_);
    table.residuals.clear();
    const uint64_t* footprint = UnionAt(depth - 1);
    for (int e = 0; e < entities_; ++e) {
      if (used_[e]) continue;  // A bound variable has it: no candidate matches.
      binding_[variable] = e;  // Unbound until the match binds it.
      table.offsets[e] = table.residuals.size();
      table.groups[e] = AppendResiduals(conclusions, footprint, &table.residuals);
    }
  }

  // Whether a candidate with footprint `own` covers every group of the
  // residuals `r` (Residuals): each group has a derivation whose residual
  // lies in it.
  bool CoveredWith(const uint64_t* r, int groups, const uint64_t* own) const {
    for (int g = 0; g < groups; ++g) {
      const uint64_t count = *r++;
      bool covered = false;
      for (uint64_t d = 0; d < count; ++d, r += words_) {
        bool within = true;
        for (int w = 0; w < words_; ++w) within = within && (r[w] & ~own[w]) == 0;
        covered = covered || within;
      }
      if (!covered) return false;
    }
    return true;
  }

  bool Conclude(const TrieNode& trie) {
    const uint64_t* footprint = UnionAt(path_.size() - 1);
    int level = 0;
    for (int id : path_) level = std::max(level, nodes_[id].level);
    for (const PlanConclusion& c : trie.conclusions)
      if (!Derive(Bound(c.pattern), footprint, c.rule, -1, &c, level + 1)) return false;
    return true;
  }

  // A derivation of `key` with `footprint` at `level`: by rule `rule` from
  // the nodes on the current path (c gives their order), or the leaf `leaf`
  // (rule -1).  Unless a derivation of the key within `footprint` exists, it
  // goes into the agenda, and supersedes every waiting derivation of the key
  // that uses more leaves.
  bool Derive(const Key& key, const uint64_t* footprint, int rule, int leaf,
              const PlanConclusion* c, int level) {
    bool environment_fact = true;
    for (int i = 0; i < kMaxArity && key.refs[i] >= 0; ++i)
      environment_fact = environment_fact && uncontrolled_[key.refs[i]];
    std::vector<int>& live = live_[key];
    Node node;
    if (environment_fact) {
      // An instance over uncontrolled entities alone is an environment fact
      // (NOTES.md), whatever derivation reached it: its footprint is empty
      // and a duplicate of it is consistent.  It joins the graph as an
      // environment leaf, so later derivations through it carry no task
      // constraints it does not need.
      if ((!environment_nodes_ && rule >= 0) || !live.empty()) return true;
      node.key = key;
      node.level = level;
      node.footprint.assign(words_, 0);
      return Append(std::move(node), &live);
    }
    if (!on_duplicate_ && !live.empty()) return true;  // Closure mode.
    if (HasDerivationWithin(live, footprint)) return true;  // Nothing new.
    if (level > max_levels_) {
      limit_reached_ = true;
      stopped_ = true;
      return false;
    }
    node.premises.resize(c ? c->premise_at.size() : 0);
    for (size_t k = 0; k < node.premises.size(); ++k) node.premises[k] = path_[c->premise_at[k]];
    // The new derivation supersedes every one it is a subset of.  (In round
    // 0 that is never a node in the graph, which would be larger; a node
    // that round 1 derives can supersede one.)
    size_t kept = 0;
    for (int id : live) {
      if (Within(footprint, FootprintOf(id))) {
        dominated_[id] = 1;
      } else {
        live[kept++] = id;
      }
    }
    live.resize(kept);
    node.key = key;
    node.level = level;
    node.footprint.assign(footprint, footprint + words_);
    node.rule = rule;
    node.leaf = leaf;
    if (!Append(std::move(node), &live)) return false;
    // The duplicate test, as soon as the derivation is made: against every
    // other derivation of the instance, each incomparable with this one.
    if (on_duplicate_) {
      const int added = live.back();
      for (size_t i = 0; i < kept; ++i) {
        if (!on_duplicate_(live[i], added)) {
          stopped_ = true;
          return false;
        }
      }
    }
    return true;
  }

  // Stores a derivation and puts it in the agenda.
  bool Append(Node node, std::vector<int>* live) {
    if (static_cast<int>(nodes_.size()) >= max_nodes_) {
      limit_reached_ = true;
      stopped_ = true;
      return false;
    }
    const int id = static_cast<int>(nodes_.size());
    live->push_back(id);
    Push(&rounds_[0], id, Size(node.footprint.data()));
    keys_.push_back(node.key);
    dominated_.push_back(0);
    footprints_.insert(footprints_.end(), node.footprint.begin(), node.footprint.end());
    for (Round& round : rounds_) round.joined.push_back(0);
    nodes_.push_back(std::move(node));
    return true;
  }

  size_t Size(const uint64_t* footprint) const {
    size_t size = 0;
    for (int w = 0; w < words_; ++w) size += static_cast<size_t>(__builtin_popcountll(footprint[w]));
    return size;
  }

  // Node `id` joins the index of the nodes in `round`.
  void Index(Round* round, int id) {
    const Key& key = keys_[id];
    int arity = 0;
    while (arity < kMaxArity && key.refs[arity] >= 0) ++arity;
    Candidate candidate{id, 0};
    for (int i = 0; i < arity; ++i) candidate.entities |= EntityBit(key.refs[i]);
    round->by_type[key.type].push_back(candidate);
    for (int mask = 1; mask < (1 << arity); ++mask) {
      if (const int position = OnlyPosition(mask); position >= 0) {
        round->by_position[PositionIndex(key.type, position, key.refs[position])].push_back(
            candidate);
        continue;
      }
      std::array<int, kMaxArity> entities{-1, -1, -1, -1};
      for (int i = 0; i < arity; ++i)
        if (mask >> i & 1) entities[i] = key.refs[i];
      round->by_bound[BoundKey(key.type, mask, entities)].push_back(candidate);
    }
  }

  const RuleIndex& index_;
  int words_;
  const std::vector<bool>& uncontrolled_;
  bool environment_nodes_;
  OnDuplicate on_duplicate_;
  int max_nodes_;
  int max_levels_;
  int64_t max_matches_;
  int64_t matches_ = 0;
  int entities_ = 0;
  std::array<Round, 3> rounds_;
  Round* round_ = nullptr;  // The round being joined.
  // Per instance, its derivations not superseded (in the graph or waiting).
  InstanceLists<int> live_;
  // Every derivation made, in the graph or not.
  std::vector<Node> nodes_;
  // Per derivation, dense: its key (a copy of nodes_[id].key), and whether a
  // smaller derivation superseded it.
  std::vector<Key> keys_;
  std::vector<uint8_t> dominated_;
  // Per derivation, its footprint (words_ words from id * words_), a dense
  // copy of nodes_[id].footprint for the joins.
  std::vector<uint64_t> footprints_;
  int newest_ = -1;           // The node joining the graph.
  std::vector<int> binding_;  // plan variable -> entity
  std::vector<int> used_;     // entity -> bound variables that take it
  uint64_t used_entities_ = 0;  // the entities bound variables take (EntityBit)
  std::vector<int> path_;     // node ids matched so far, newest premise first
  std::vector<uint64_t> unions_;  // UnionAt(d): the footprints of path_[0..d]
  std::vector<std::vector<uint64_t>> residuals_;  // per walk depth (Residuals)
  struct EntityResiduals {
    std::vector<int> groups;        // per entity: as Residuals returns
    std::vector<size_t> offsets;    // per entity: where its groups start
    std::vector<uint64_t> residuals;
  };
  std::vector<EntityResiduals> by_entity_;  // per walk depth (ResidualsByEntity)
  bool stopped_ = false;
  bool limit_reached_ = false;
  bool batch_done_ = false;
};

class GraphChecker {
 public:
  GraphChecker(const Scenario& scenario, const CheckOptions& options)
      : scenario_(scenario), options_(options), robots_(scenario),
        index_(IndexOf(scenario.domain, options.graph_deep_rules ==
                                            CheckOptions::DeepRules::kSingleConstraint)) {
    for (const Robot& r : scenario.robots) Entity(r.id, false);
    for (const Target& t : scenario.targets) Entity(t.id, true);
    g_type_ = scenario.domain.FindType("G");
    for (const InfoType& type : scenario.domain.types) arities_.push_back(type.arity());
  }

  void Run(CheckResult* result) {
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
    Graph graph(
        *index_, arities_, uncontrolled_, options_.graph_environment_nodes,
        static_cast<int>(leaves_.size()),
        [&](int existing, int added) {
          const Node& old = graph_->nodes()[existing];
          if (Consistent(old.footprint, graph_->nodes()[added].footprint, old.key)) return true;
          Report(*graph_, existing, added, result);
          return false;
        },
        options_.max_graph_nodes, options_.max_graph_levels, options_.max_graph_matches);
    graph_ = &graph;
    // Level 0: the environment, then the task leaves.  Neither their order
    // nor the rules' changes the verdict (every minimal derivation is kept),
    // only which witness is found first.
    bool go_on = true;
    for (const Key& key : environment_) go_on = go_on && graph.AddLeaf(key, -1);
    for (size_t leaf = 0; leaf < leaves_.size() && go_on; ++leaf)
      go_on = graph.AddLeaf(leaf_keys_[leaf], static_cast<int>(leaf));
    if (go_on && graph.Build()) result->verdict = Verdict::kCompatible;
    if (graph.limit_reached()) {
      result->verdict = Verdict::kLimitReached;
      result->graph_witness.reset();
    }
    graph_ = nullptr;
    result->graph_levels = graph.levels();
    result->graph_nodes = static_cast<int>(graph.size());
  }

  // C(S) for instances over the scenario's entities (no environment).
  std::vector<Instance> Closure(const std::vector<Instance>& instances) {
    Graph graph(ClosureIndex(), arities_, uncontrolled_, true, static_cast<int>(instances.size()),
                nullptr,
                std::numeric_limits<int>::max(), std::numeric_limits<int>::max());
    for (size_t i = 0; i < instances.size(); ++i)
      graph.AddLeaf(ToKey(instances[i]), static_cast<int>(i));
    graph.Build();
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

  // The index for closures C(S): the closure under the rules applies every
  // rule to every node, deep ones included (CheckOptions::DeepRules).
  const RuleIndex& ClosureIndex() {
    if (!closure_index_) closure_index_ = IndexOf(scenario_.domain, false);
    return *closure_index_;
  }

  // Whether leaves `common` and the environment infer `key`, by the closure
  // C(S) under the domain's rules (cached per leaf set).
  bool Infers(const Footprint& common, const Key& key) {
    if (IsEnvironment(key)) return true;  // Implied by the environment alone.
    if (options_.graph_inference_test == CheckOptions::InferenceTest::kSemantic)
      return InfersSemantically(common, key);
    auto cached = closures_.find(common);
    if (cached == closures_.end()) {
      Graph closure(ClosureIndex(), arities_, uncontrolled_,
                    options_.graph_environment_nodes, static_cast<int>(leaves_.size()), nullptr,
                    options_.max_graph_nodes, options_.max_graph_levels);
      for (const Key& e : environment_) closure.AddLeaf(e, -1);
      for (int leaf : Members(common)) closure.AddLeaf(leaf_keys_[leaf], leaf);
      closure.Build();
      std::unordered_set<Key, KeyHash> keys;
      for (size_t id = 0; id < closure.nodes().size(); ++id)
        if (closure.InGraph(static_cast<int>(id))) keys.insert(closure.nodes()[id].key);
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

  // The witness: node `added` duplicates node `existing`.
  void Report(const Graph& graph, int existing, int added, CheckResult* result) {
    GraphWitness w;
    const Node& old = graph.nodes()[existing];
    const Node& node = graph.nodes()[added];
    w.instance = ToInstance(old.key);
    w.first_footprint = Refs(old.footprint);
    w.second_footprint = Refs(node.footprint);
    w.first = Tree(graph, existing);
    w.second = Tree(graph, added);
    w.level = std::max(old.level, node.level);
    result->verdict = Verdict::kIncompatible;
    result->graph_witness = std::move(w);
  }

  const Scenario& scenario_;
  const CheckOptions& options_;
  RobotColumns robots_;
  std::shared_ptr<const RuleIndex> index_;
  std::shared_ptr<const RuleIndex> closure_index_;  // every rule over every node
  Graph* graph_ = nullptr;  // The main graph, while Run builds it.
  int g_type_ = -1;
  std::vector<int> arities_;  // per type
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
