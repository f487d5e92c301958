// Deriving inference rules from the linear semantics of a domain's types:
// every valid minimal rule within bounds (DeriveRules), a basis of a rule
// list (ReduceRules), and a basis computed while enumerating, which holds
// only the basis and its groundings (DeriveRuleBasis).
#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include "core/dense_rational.h"
#include "core/expects.h"
#include "core/rational.h"
#include "mtmr/info.h"

namespace mtmr {
namespace {

// A pattern instance over variable numbers.
struct Pattern {
  int type;
  std::vector<int> vars;
  bool operator<(const Pattern& o) const {
    return std::tie(type, vars) < std::tie(o.type, o.vars);
  }
  bool operator==(const Pattern& o) const { return type == o.type && vars == o.vars; }
};

using CanonicalRule = std::pair<std::vector<Pattern>, Pattern>;

// Renames variables in order of first appearance (premises in the given
// order, then the conclusion).
CanonicalRule Rename(const std::vector<Pattern>& premises, const Pattern& conclusion) {
  std::map<int, int> names;
  auto rename = [&](const Pattern& p) {
    Pattern out{p.type, {}};
    for (int v : p.vars)
      out.vars.push_back(names.emplace(v, static_cast<int>(names.size())).first->second);
    return out;
  };
  CanonicalRule out;
  for (const Pattern& p : premises) out.first.push_back(rename(p));
  out.second = rename(conclusion);
  return out;
}

// The smallest renaming over all premise orders: one representative of the
// rule's class under variable renaming and premise order.
CanonicalRule Canonical(std::vector<Pattern> premises, const Pattern& conclusion) {
  std::sort(premises.begin(), premises.end());
  CanonicalRule best = Rename(premises, conclusion);
  while (std::next_permutation(premises.begin(), premises.end())) {
    CanonicalRule candidate = Rename(premises, conclusion);
    if (candidate < best) best = candidate;
  }
  return best;
}

void Tuples(int variables, int arity, std::vector<int>* current,
            std::vector<std::vector<int>>* out) {
  if (static_cast<int>(current->size()) == arity) {
    out->push_back(*current);
    return;
  }
  for (int v = 0; v < variables; ++v) {
    if (std::find(current->begin(), current->end(), v) != current->end()) continue;
    current->push_back(v);
    Tuples(variables, arity, current, out);
    current->pop_back();
  }
}

constexpr int kMaxVariables = 10;
const char* const kVariableNames[kMaxVariables] = {"X", "Y", "Z", "W", "V",
                                                   "U", "S", "Q", "P", "O"};

Instance ToInstance(const std::vector<InfoType>& types, const Pattern& p) {
  Instance instance;
  instance.type = types[p.type].name;
  for (int v : p.vars) instance.referents.push_back(kVariableNames[v]);
  return instance;
}

Rule ToRule(const std::vector<InfoType>& types, const CanonicalRule& c) {
  Rule rule;
  for (const Pattern& p : c.first) rule.premises.push_back(ToInstance(types, p));
  rule.conclusion = ToInstance(types, c.second);
  return rule;
}

using IntRow = std::vector<long>;

// Every valid minimal rule over `n` variables with exactly `premises`
// premises that uses all n variables, once or more per class of renaming
// (always from a pick that introduces its variables in order, which the
// smallest pick of each class does).  For each pick with at least one
// conclusion, `visit(premises, conclusions)` gets the patterns.
class RuleEnumerator {
 public:
  // one_orientation: pick only the first of the orientations of a pattern
  // whose rows are proportional (C3(X, Y, Z) and not C3(Y, X, Z), R(X, Y)
  // and not R(Y, X)).  Such orientations have the same span, so a premise
  // set and its reoriented copies have the same closure under any rule list
  // that holds the one-premise rules between them; DeriveRuleBasis derives
  // those first.
  RuleEnumerator(const std::vector<InfoType>& types, int n, bool one_orientation = false)
      : n_(n), one_orientation_(one_orientation) {
    for (size_t t = 0; t < types.size(); ++t) {
      std::vector<std::vector<int>> tuples;
      std::vector<int> current;
      Tuples(n, types[t].arity(), &current, &tuples);
      for (auto& vars : tuples) all_.push_back({static_cast<int>(t), vars});
      max_arity_ = std::max(max_arity_, types[t].arity());
      for (const Fraction& f : types[t].coefficients)
        if (f.num == 0) occurrence_bound_ = false;
    }
    for (const Pattern& p : all_) {
      internal::DenseRow row(n);
      for (size_t i = 0; i < p.vars.size(); ++i)
        row[p.vars[i]] += internal::ToMpq(types[p.type].coefficients[i]);
      rows_.push_back(internal::IntegerRow(row));
    }
    orientation_of_.resize(all_.size());
    for (size_t i = 0; i < all_.size(); ++i) {
      orientation_of_[i] = static_cast<int>(i);
      for (size_t j = 0; j < i && orientation_of_[i] == static_cast<int>(i); ++j)
        if (all_[j].type == all_[i].type && SameVariables(all_[i], all_[j]) &&
            Proportional(rows_[i], rows_[j]))
          orientation_of_[i] = static_cast<int>(j);
    }
  }

  // `pick` and `conclusion_ids` number the patterns as all() does.
  using Visit = std::function<void(const std::vector<Pattern>& premises,
                                   const std::vector<Pattern>& conclusions,
                                   const std::vector<int>& pick,
                                   const std::vector<int>& conclusion_ids)>;

  // Every instance pattern over the n variables.
  const std::vector<Pattern>& all() const { return all_; }
  // Per pattern: the first pattern of its type over the same variables
  // whose row is proportional to it (itself when none comes before it).
  const std::vector<int>& orientations() const { return orientation_of_; }

  void Run(int premises, const Visit& visit) {
    premises_ = premises;
    visit_ = &visit;
    pick_.clear();
    occurrences_.assign(n_, 0);
    orthogonal_.assign(premises + 1, Orthogonal{});
    Orthogonal& all = orthogonal_[0];
    all.count = n_;
    for (int j = 0; j < n_; ++j) all.w[j][j] = 1;
    Extend(0, 0);
  }

 private:
  // A basis of the integer vectors orthogonal to every picked row: a row is
  // in the pick's span exactly when it is orthogonal to each of them.
  struct Orthogonal {
    int count = 0;
    std::array<std::array<long, kMaxVariables>, kMaxVariables> w{};
  };

  // 64-bit arithmetic that stops the program rather than wrap (types whose
  // integer rows make the orthogonal vectors too large).
  static long Multiply(long a, long b) {
    long out = 0;
    internal::Expects(!__builtin_mul_overflow(a, b, &out), "RuleEnumerator: 64-bit overflow");
    return out;
  }
  static long Subtract(long a, long b) {
    long out = 0;
    internal::Expects(!__builtin_sub_overflow(a, b, &out), "RuleEnumerator: 64-bit overflow");
    return out;
  }

  static bool SameVariables(const Pattern& a, const Pattern& b) {
    std::vector<int> x = a.vars, y = b.vars;
    std::sort(x.begin(), x.end());
    std::sort(y.begin(), y.end());
    return x == y;
  }

  // Whether a and b (nonzero) are multiples of each other.
  static bool Proportional(const IntRow& a, const IntRow& b) {
    for (size_t u = 0; u < a.size(); ++u)
      for (size_t v = u + 1; v < a.size(); ++v)
        if (a[u] * b[v] != a[v] * b[u]) return false;
    return true;
  }

  long Dot(const IntRow& row, const std::array<long, kMaxVariables>& w) const {
    long sum = 0;
    for (int v = 0; v < n_; ++v) sum = Subtract(sum, Multiply(-row[v], w[v]));
    return sum;
  }

  bool InSpan(const Orthogonal& o, const IntRow& row) const {
    for (int j = 0; j < o.count; ++j)
      if (Dot(row, o.w[j]) != 0) return false;
    return true;
  }

  // The basis orthogonal to the pick and `row`; false when `row` is in the
  // pick's span.  Fraction-free: w_j := d_p w_j - d_j w_p for the first basis
  // vector w_p that `row` is not orthogonal to, with d_j = row . w_j.
  bool Restrict(const Orthogonal& o, const IntRow& row, Orthogonal* out) const {
    long d[kMaxVariables];
    int p = -1;
    for (int j = 0; j < o.count; ++j) {
      d[j] = Dot(row, o.w[j]);
      if (p < 0 && d[j] != 0) p = j;
    }
    if (p < 0) return false;
    out->count = 0;
    for (int j = 0; j < o.count; ++j) {
      if (j == p) continue;
      std::array<long, kMaxVariables>& w = out->w[out->count++];
      long g = 0;
      for (int v = 0; v < n_; ++v) {
        w[v] = Subtract(Multiply(d[p], o.w[j][v]), Multiply(d[j], o.w[p][v]));
        g = std::gcd(g, w[v]);
      }
      if (g > 1)
        for (int v = 0; v < n_; ++v) w[v] /= g;
    }
    return true;
  }

  void Extend(size_t from, int next_new) {
    const int size = static_cast<int>(pick_.size());
    if (size == premises_) {
      if (next_new == n_) Conclude();
      return;
    }
    // A variable in one premise only cannot cancel, so it is the
    // conclusion's: at most max_arity_ variables occur once.  The slots left
    // must give each unseen variable one occurrence and all but max_arity_ of
    // the variables seen once or not at all a second one.
    const int unseen = n_ - next_new;
    int singles = 0;
    for (int v = 0; v < next_new; ++v) singles += occurrences_[v] == 1;
    const int needed = occurrence_bound_
                           ? unseen + std::max(0, singles + unseen - max_arity_)
                           : unseen;
    if (needed > (premises_ - size) * max_arity_) return;
    for (size_t i = from; i < all_.size(); ++i) {
      if (one_orientation_ && orientation_of_[i] != static_cast<int>(i)) continue;
      // Variables in order of first appearance, each new one the next number.
      int next = next_new;
      bool in_order = true;
      for (int v : all_[i].vars) {
        if (v < next) continue;
        if (v == next) {
          ++next;
        } else {
          in_order = false;
          break;
        }
      }
      if (!in_order) continue;
      // Independent of the picked rows (a dependent pick has a premise the
      // others determine, so neither it nor any superset is minimal).
      if (!Restrict(orthogonal_[size], rows_[i], &orthogonal_[size + 1])) continue;
      pick_.push_back(static_cast<int>(i));
      for (int v : all_[i].vars) ++occurrences_[v];
      Extend(i + 1, next);
      for (int v : all_[i].vars) --occurrences_[v];
      pick_.pop_back();
    }
  }

  // Conclusions: rows in the span of the pick whose expression needs every
  // premise.  With c = sum of mu_i * premise_i (unique, the premises being
  // independent) and u_i orthogonal to every premise but the i-th,
  // c . u_i = mu_i * (premise_i . u_i), so mu_i != 0 exactly when
  // c . u_i != 0.
  void Conclude() {
    std::array<std::array<long, kMaxVariables>, kMaxVariables> dual{};
    Orthogonal others, next;
    for (int i = 0; i < premises_; ++i) {
      others = orthogonal_[0];
      for (int j = 0; j < premises_; ++j) {
        if (j == i) continue;
        const bool independent = Restrict(others, rows_[pick_[j]], &next);
        internal::Expects(independent, "RuleEnumerator: a dependent pick");
        others = next;
      }
      int found = -1;
      for (int w = 0; w < others.count && found < 0; ++w)
        if (Dot(rows_[pick_[i]], others.w[w]) != 0) found = w;
      internal::Expects(found >= 0, "RuleEnumerator: a dependent pick");
      dual[i] = others.w[found];
    }
    std::vector<Pattern> conclusions;
    std::vector<int> conclusion_ids;
    for (size_t c = 0; c < all_.size(); ++c) {
      if (std::find(pick_.begin(), pick_.end(), static_cast<int>(c)) != pick_.end()) continue;
      if (!InSpan(orthogonal_[premises_], rows_[c])) continue;
      bool needs_all = true;
      for (int i = 0; i < premises_ && needs_all; ++i) needs_all = Dot(rows_[c], dual[i]) != 0;
      if (!needs_all) continue;
      conclusions.push_back(all_[c]);
      conclusion_ids.push_back(static_cast<int>(c));
    }
    if (conclusions.empty()) return;
    std::vector<Pattern> premises;
    for (int i : pick_) premises.push_back(all_[i]);
    (*visit_)(premises, conclusions, pick_, conclusion_ids);
  }

  int n_;
  int max_arity_ = 0;
  bool occurrence_bound_ = true;  // Every type's coefficients nonzero.
  std::vector<int> occurrences_;  // Per variable, in the pick.
  std::vector<Pattern> all_;
  std::vector<IntRow> rows_;
  bool one_orientation_;              // Pick only first orientations.
  std::vector<int> orientation_of_;  // per pattern: see orientations()
  int premises_ = 0;
  const Visit* visit_ = nullptr;
  std::vector<int> pick_;
  std::vector<Orthogonal> orthogonal_;  // per pick size
};

// The closure C(S) of a premise set S over the instance patterns of n
// variables under a growing rule list, for DeriveRuleBasis: the same set
// InferenceClosure computes (distinct variables bind distinct entities), by
// forward chaining over every grounding of the rules into the n variables.
// Each ground rule watches one premise: a false one, a true one not yet
// processed, or, when all are true, the one processed last.  Undoing
// assertions in reverse order then never needs a watch moved back.
// Consecutive premise sets of the enumeration share a prefix, whose closure
// is kept: Contains() undoes the assertions past the shared prefix and
// asserts the rest.
class PatternClosure {
 public:
  // class_of[i]: the pattern that stands for pattern i.  Patterns that stand
  // for one pattern are true together, which holds once the rules make
  // them equivalent (the one-premise rules between orientations,
  // RuleEnumerator::orientations()); ground rules over them are merged.
  // Identity (empty) for no merging.
  PatternClosure(const std::vector<InfoType>& types, int n, const std::vector<Pattern>& all,
                 std::vector<int> class_of = {})
      : n_(n), class_of_(std::move(class_of)) {
    if (class_of_.empty()) {
      class_of_.resize(all.size());
      std::iota(class_of_.begin(), class_of_.end(), 0);
    }
    for (const InfoType& t : types) max_arity_ = std::max(max_arity_, t.arity());
    int slots = static_cast<int>(types.size());
    for (int i = 0; i < max_arity_; ++i) slots *= n;
    id_of_.assign(slots, -1);
    for (size_t i = 0; i < all.size(); ++i) id_of_[CodeOf(all[i], nullptr)] = static_cast<int>(i);
    true_.assign(all.size(), 0);
    watchers_.resize(all.size());
  }

  // Grounds the rules of `rules` not yet grounded (rules over more than n
  // variables have no grounding).  Undoes every assertion first.
  void Sync(const std::vector<CanonicalRule>& rules) {
    if (synced_ == rules.size()) return;
    UndoTo(0);
    for (; synced_ < rules.size(); ++synced_) Ground(rules[synced_]);
  }

  // True when the pattern numbered `conclusion` is in the closure of the
  // patterns numbered `pick` under the synced rules.
  bool Contains(const std::vector<int>& pick, int conclusion) {
    size_t shared = 0;
    conclusion = class_of_[conclusion];
    while (shared < asserted_.size() && shared < pick.size() &&
           asserted_[shared] == class_of_[pick[shared]])
      ++shared;
    UndoTo(shared);
    for (size_t i = shared; i < pick.size(); ++i) {
      // The premises before the last are closed in full (later sets share
      // them, and a ground rule that fired must not depend on a premise
      // asserted after it); the last only until `conclusion` is reached,
      // and a later query for the same set resumes there.
      Propagate(-1);
      marks_.push_back(trail_.size());
      asserted_.push_back(class_of_[pick[i]]);
      Assert(class_of_[pick[i]]);
    }
    Propagate(conclusion);
    return true_[conclusion] != 0;
  }

 private:
  // A pattern's slot in id_of_, its variables renamed by `image` if given.
  int CodeOf(const Pattern& p, const std::vector<int>* image) const {
    int code = p.type;
    for (int i = 0; i < max_arity_; ++i) {
      const int v = i < static_cast<int>(p.vars.size()) ? p.vars[i] : -1;
      code = code * n_ + (v < 0 ? 0 : image ? (*image)[v] : v);
    }
    return code;
  }

  void Ground(const CanonicalRule& rule) {
    int variables = 0;
    for (const Pattern& p : rule.first)
      for (int v : p.vars) variables = std::max(variables, v + 1);
    if (variables > n_) return;
    std::vector<int> image(variables, -1);
    std::vector<char> used(n_, 0);
    // Groundings that merge into one ground rule (a symmetry of the rule up
    // to orientation) are kept once.
    std::set<std::vector<int>> seen;
    std::vector<int> ground;
    std::function<void(int)> assign = [&](int v) {
      if (v == variables) {
        ground.clear();
        for (const Pattern& p : rule.first) ground.push_back(IdOf(p, image));
        std::sort(ground.begin(), ground.end());
        ground.erase(std::unique(ground.begin(), ground.end()), ground.end());
        const int conclusion = IdOf(rule.second, image);
        if (std::binary_search(ground.begin(), ground.end(), conclusion)) return;
        ground.push_back(conclusion);
        if (!seen.insert(ground).second) return;
        const int first = static_cast<int>(premises_.size());
        premises_.insert(premises_.end(), ground.begin(), ground.end() - 1);
        ground_.push_back({first, static_cast<int>(ground.size()) - 1, conclusion});
        watchers_[premises_[first]].push_back(static_cast<int>(ground_.size()) - 1);
        return;
      }
      for (int e = 0; e < n_; ++e) {
        if (used[e]) continue;
        used[e] = 1;
        image[v] = e;
        assign(v + 1);
        used[e] = 0;
      }
    };
    assign(0);
  }

  int IdOf(const Pattern& p, const std::vector<int>& image) const {
    const int id = id_of_[CodeOf(p, &image)];
    internal::Expects(id >= 0, "PatternClosure: a grounding outside the patterns");
    return class_of_[id];
  }

  void Assert(int pattern) {
    if (true_[pattern]) return;
    true_[pattern] = 1;
    trail_.push_back(pattern);
  }

  // Fires the ground rules the true patterns not yet processed complete,
  // until none is left or pattern `target` (if >= 0) is true.
  void Propagate(int target) {
    while (processed_ < trail_.size() && !(target >= 0 && true_[target])) {
      std::vector<int>& watching = watchers_[trail_[processed_++]];
      for (size_t i = 0; i < watching.size();) {
        const GroundRule& g = ground_[watching[i]];
        int other = -1;
        for (int k = 0; k < g.count && other < 0; ++k)
          if (!true_[premises_[g.first + k]]) other = premises_[g.first + k];
        if (other >= 0) {
          watchers_[other].push_back(watching[i]);
          watching[i] = watching.back();
          watching.pop_back();
          continue;
        }
        Assert(g.conclusion);
        ++i;
      }
    }
  }

  void UndoTo(size_t depth) {
    if (depth >= asserted_.size()) return;
    for (size_t i = marks_[depth]; i < trail_.size(); ++i) true_[trail_[i]] = 0;
    trail_.resize(marks_[depth]);
    processed_ = std::min(processed_, trail_.size());
    marks_.resize(depth);
    asserted_.resize(depth);
  }

  struct GroundRule {
    int first;  // into premises_
    int count;
    int conclusion;
  };

  int n_;
  int max_arity_ = 0;
  std::vector<int> class_of_;  // per pattern number: the one it stands for
  std::vector<int> id_of_;  // pattern number by CodeOf()
  size_t synced_ = 0;
  std::vector<int> premises_;
  std::vector<GroundRule> ground_;
  std::vector<std::vector<int>> watchers_;  // ground rules by watched premise
  std::vector<char> true_;
  std::vector<int> trail_;     // true patterns, in the order made true
  size_t processed_ = 0;       // trail_[0 .. processed_) have fired their rules
  std::vector<size_t> marks_;  // trail_ size before each asserted premise
  std::vector<int> asserted_;  // the premise prefix whose closure true_ holds
};

int MaxPremises(const DeriveRulesOptions& options, int n) {
  return options.max_size > 0 ? std::min(options.max_premises, options.max_size - n)
                              : options.max_premises;
}

}  // namespace

std::vector<Rule> DeriveRules(const std::vector<InfoType>& types,
                              const DeriveRulesOptions& options) {
  internal::Expects(options.max_variables >= 1 && options.max_variables <= kMaxVariables,
                    "DeriveRules: max_variables out of range");
  std::set<CanonicalRule> found;
  for (int n = 1; n <= options.max_variables; ++n) {
    RuleEnumerator enumerator(types, n);
    for (int k = 1; k <= MaxPremises(options, n); ++k)
      enumerator.Run(k, [&](const std::vector<Pattern>& premises,
                            const std::vector<Pattern>& conclusions, const std::vector<int>&,
                            const std::vector<int>&) {
        for (const Pattern& c : conclusions) found.insert(Canonical(premises, c));
      });
  }
  std::vector<CanonicalRule> ordered(found.begin(), found.end());
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const CanonicalRule& a, const CanonicalRule& b) {
                     return a.first.size() < b.first.size();
                   });
  std::vector<Rule> rules;
  for (const CanonicalRule& c : ordered) rules.push_back(ToRule(types, c));
  return rules;
}

std::vector<Rule> DeriveRuleBasis(const std::vector<InfoType>& types,
                                  const DeriveRulesOptions& options,
                                  RuleBasisStatistics* statistics) {
  internal::Expects(options.max_variables >= 1 && options.max_variables <= kMaxVariables,
                    "DeriveRuleBasis: max_variables out of range");
  RuleBasisStatistics stats;
  std::vector<CanonicalRule> basis;
  std::vector<RuleEnumerator> enumerators;
  std::vector<PatternClosure> closures;
  for (int n = 1; n <= options.max_variables; ++n) {
    enumerators.emplace_back(types, n, /*one_orientation=*/true);
    closures.emplace_back(types, n, enumerators.back().all());
  }
  // Fewer premises first, as ReduceRules keeps them: a rule is kept only
  // when the rules kept so far do not already derive it.
  for (int k = 1; k <= options.max_premises; ++k) {
    if (k == 2) {
      // The one-premise rules are in: every orientation of a pattern now
      // derives the others, so the closures merge them.
      closures.clear();
      for (int n = 1; n <= options.max_variables; ++n)
        closures.emplace_back(types, n, enumerators[n - 1].all(),
                              enumerators[n - 1].orientations());
    }
    for (int n = 1; n <= options.max_variables; ++n) {
      if (k > MaxPremises(options, n)) continue;
      PatternClosure& closure = closures[n - 1];
      enumerators[n - 1].Run(k, [&](const std::vector<Pattern>& premises,
                                    const std::vector<Pattern>& conclusions,
                                    const std::vector<int>& pick,
                                    const std::vector<int>& conclusion_ids) {
        ++stats.premise_sets;
        stats.candidates += conclusions.size();
        for (size_t c = 0; c < conclusions.size(); ++c) {
          closure.Sync(basis);
          if (closure.Contains(pick, conclusion_ids[c])) continue;
          basis.push_back(Canonical(premises, conclusions[c]));
        }
      });
    }
  }
  std::stable_sort(basis.begin(), basis.end(), [](const CanonicalRule& a, const CanonicalRule& b) {
    return a.first.size() != b.first.size() ? a.first.size() < b.first.size() : a < b;
  });
  std::vector<Rule> rules;
  for (const CanonicalRule& c : basis) rules.push_back(ToRule(types, c));
  if (statistics) *statistics = stats;
  return rules;
}

std::vector<Rule> ReduceRules(const std::vector<InfoType>& types,
                              const std::vector<Rule>& rules) {
  Domain kept;
  kept.types = types;
  std::vector<Rule> out;
  // Rules with the same premises are adjacent in DeriveRules' order: their
  // closure is computed once, and again only after a rule is kept.
  std::vector<Instance> closure;
  const std::vector<Instance>* closure_of = nullptr;
  for (const Rule& rule : rules) {
    if (!closure_of || *closure_of != rule.premises) {
      closure = InferenceClosure(kept, rule.premises);
      closure_of = &rule.premises;
    }
    if (std::binary_search(closure.begin(), closure.end(), rule.conclusion)) continue;
    kept.rules.push_back(rule);
    out.push_back(rule);
    closure_of = nullptr;
  }
  return out;
}

}  // namespace mtmr
