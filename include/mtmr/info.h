// The paper's information model: information types with linear semantics,
// information instances F(E), and inference rules S => F.
//
// Example:
//   mtmr::Domain uav = mtmr::BuiltinUavDomain();
//   mtmr::Instance g = mtmr::Instance::Parse("G(v1)", nullptr).value();
//   std::cout << g;                       // G(v1)
#ifndef MTMR_INFO_H_
#define MTMR_INFO_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "mtmr/error.h"

namespace mtmr {

// An exact rational num/den with den > 0 and gcd(num, den) == 1.
struct Fraction {
  int64_t num = 0;
  int64_t den = 1;

  // Parses "3", "-1", "1/3", "-2/4" (normalised).  nullopt on anything else.
  static std::optional<Fraction> Parse(const std::string& text);
  double ToDouble() const { return static_cast<double>(num) / den; }
  std::string ToString() const;  // "1/3", "-1", "0"
};
bool operator==(const Fraction& a, const Fraction& b);
std::ostream& operator<<(std::ostream& os, const Fraction& f);

// An information type: a name, its arity, and its linear semantics.  The value
// of F(e_1, ..., e_k) is sum_i coefficients[i] * position(e_i) (NOTES.md).
struct InfoType {
  std::string name;                    // "R"
  std::vector<Fraction> coefficients;  // one per referent: R = [1, -1]
  std::string description;             // "relative position of x to y"

  int arity() const { return static_cast<int>(coefficients.size()); }
};
bool operator==(const InfoType& a, const InfoType& b);
std::ostream& operator<<(std::ostream& os, const InfoType& type);

// An information instance F(E): a type name and an ordered list of referents
// (entity ids, or variables inside a rule).  Referents are distinct.
struct Instance {
  std::string type;
  std::vector<std::string> referents;

  // Parses "R(v1, t1)".  On malformed text returns nullopt and, if error is
  // not null, sets error->message (location left to the caller) and
  // *error_column to the 1-based column within text where parsing failed.
  static std::optional<Instance> Parse(const std::string& text,
                                       std::string* error,
                                       int* error_column = nullptr);
  std::string ToString() const;  // "R(v1, t1)"
};
bool operator==(const Instance& a, const Instance& b);
bool operator!=(const Instance& a, const Instance& b);
bool operator<(const Instance& a, const Instance& b);
std::ostream& operator<<(std::ostream& os, const Instance& instance);

// An inference rule S => F over variables, as in the paper's table:
// "G(X) + R(Y, X) => G(Y)".  Distinct variables bind distinct entities.
struct Rule {
  std::vector<Instance> premises;
  Instance conclusion;

  // Parses "G(X) + R(Y, X) => G(Y)".  nullopt and *error on malformed text.
  static std::optional<Rule> Parse(const std::string& text, std::string* error);
  std::string ToString() const;
};
bool operator==(const Rule& a, const Rule& b);
std::ostream& operator<<(std::ostream& os, const Rule& rule);

namespace internal {
struct RuleListState;  // Shared storage and the graph checker's compiled index.
}  // namespace internal

// The rules of a domain: a list that copies share until one of them changes
// it (a derived rule set of 20,000 rules is copied into every scenario that
// uses it, at the cost of a pointer).  Reads like a const std::vector<Rule>.
class RuleList {
 public:
  RuleList();
  RuleList(std::vector<Rule> rules);  // NOLINT: implicit, as a vector would be.
  size_t size() const;
  bool empty() const { return size() == 0; }
  const Rule& operator[](size_t i) const;
  std::vector<Rule>::const_iterator begin() const;
  std::vector<Rule>::const_iterator end() const;
  const std::vector<Rule>& rules() const;
  // Appends a rule; copies the list first if another domain shares it.
  void push_back(Rule rule);

  // For the graph checker: the shared state (compiled index cache).
  const std::shared_ptr<internal::RuleListState>& state() const { return state_; }

 private:
  std::shared_ptr<internal::RuleListState> state_;
};
bool operator==(const RuleList& a, const RuleList& b);
std::ostream& operator<<(std::ostream& os, const RuleList& rules);

// A domain: the information types and the inference rules over them.
struct Domain {
  std::string name;
  std::vector<InfoType> types;
  RuleList rules;

  // Index of the type called `name`, or -1.
  int FindType(const std::string& name) const;
};

// The paper's UAV domain (G, R, C2, C3, M) with its rule basis (1,754 rules,
// the basis of every valid minimal rule with at most 5 premises over at most
// 7 variables): the same content as data/domains/uav.yaml, compiled in.
// Parsed on first use (its rules are not re-validated under the semantics,
// since tests tie the text to the file); thread-safe; never fails.
const Domain& BuiltinUavDomain();

// Loads a domain file (format: docs/domains.md).  Every rule is checked against
// the linear semantics: a rule that is not a valid, minimal inference is an
// error naming the rule.  nullopt and *error (located) on failure.
std::optional<Domain> LoadDomain(const std::string& path, Error* error);
std::optional<Domain> ParseDomain(const std::string& yaml_text,
                                  const std::string& file_name, Error* error);

// Why `rule` is not a valid minimal inference over `types`, or "" when it is.
std::string ValidateRule(const std::vector<InfoType>& types, const Rule& rule);

// The inference closure C(S) of the paper: S and every instance the domain's
// rules derive from it, over the entities S mentions, sorted.  Asserts that S
// is well formed for the domain.
//   C({G(r1), G(r2)}) = {C2(r1, r2), C2(r2, r1), G(r1), G(r2), R(r1, r2), R(r2, r1)}
std::vector<Instance> InferenceClosure(const Domain& domain,
                                       const std::vector<Instance>& instances);

// Options for DeriveRules and DeriveRuleBasis.
struct DeriveRulesOptions {
  // Largest number of premises of a derived rule, at least 1.  Default 2.
  // Chains of two-premise rules do not reach every dependency of the uav
  // types (docs/checkers.md, "Which rule set the method needs").
  int max_premises = 2;
  // Largest number of distinct variables in a rule, 1 to 10.  Default 4.
  int max_variables = 4;
  // Largest number of premises plus variables; 0 (the default) for no bound.
  // With max_premises 4, max_variables 5 and max_size 8: rules of up to 3
  // premises over 5 variables and of 4 premises over 4.
  int max_size = 0;
};

// Every valid minimal rule over `types` within the limits, one per class of
// variable renaming and premise order, sorted deterministically (fewer
// premises first).  Holds every rule in memory: for deep limits use
// DeriveRuleBasis.  `mtmr rules derive` without --reduce.
std::vector<Rule> DeriveRules(const std::vector<InfoType>& types,
                              const DeriveRulesOptions& options);

// A basis of `rules`: each rule in turn is dropped when the rules kept before
// it already derive its conclusion from its premises (its conclusion is in
// their closure C(S)), and kept otherwise.  A graph over the basis reaches
// every instance with every minimal footprint that the graph over all of
// `rules` reaches, so the checker's verdict is the same; it only needs more
// levels.  Keeps the order of `rules`.
std::vector<Rule> ReduceRules(const std::vector<InfoType>& types,
                              const std::vector<Rule>& rules);

// What DeriveRuleBasis examined.  It picks one orientation of a premise
// whose orientations have proportional rows (C3(X, Y, Z), not C3(Y, X, Z);
// R(X, Y), not R(Y, X)): the others have the same closure once the
// one-premise rules between them are kept, so they are not examined.
struct RuleBasisStatistics {
  // Premise sets with at least one valid minimal conclusion (a class of
  // renaming can be met more than once).
  size_t premise_sets = 0;
  // Valid minimal rules examined, as (premise set, conclusion) pairs.
  size_t candidates = 0;
};

// A basis of every valid minimal rule within the limits, computed while
// enumerating: premise counts in increasing order, and a rule is kept only
// when the rules kept so far do not derive its conclusion from its premises.
// It has the property ReduceRules states for DeriveRules' list (every rule
// within the limits follows from it), holds only the basis (and its
// groundings into the variables, for the closure test) in memory, and is
// sorted by premise count, then by its canonical form.  Stops the program if
// its 64-bit integer arithmetic would overflow (types whose coefficients
// need very large integer rows; never for the uav types).  This is how the
// builtin uav rule set is produced (`mtmr rules derive --max-premises 5
// --max-variables 7 --reduce`, about 6 minutes, docs/domains.md).
//   DeriveRulesOptions options;
//   options.max_premises = 3; options.max_variables = 6;
//   std::vector<Rule> basis = DeriveRuleBasis(domain.types, options);  // 51 rules
std::vector<Rule> DeriveRuleBasis(const std::vector<InfoType>& types,
                                  const DeriveRulesOptions& options,
                                  RuleBasisStatistics* statistics = nullptr);

}  // namespace mtmr

#endif  // MTMR_INFO_H_
