#include "mtmr/info.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>

#include "core/dense_rational.h"
#include "core/rational.h"

namespace mtmr {

// ---------------------------------------------------------------- Fraction

std::optional<Fraction> Fraction::Parse(const std::string& text) {
  auto parse_int = [](const std::string& s, int64_t* out) {
    if (s.empty() || s.size() > 18) return false;
    size_t i = (s[0] == '-' || s[0] == '+') ? 1 : 0;
    if (i == s.size()) return false;
    for (size_t k = i; k < s.size(); ++k)
      if (!std::isdigit(static_cast<unsigned char>(s[k]))) return false;
    *out = std::strtoll(s.c_str(), nullptr, 10);
    return true;
  };
  Fraction f;
  const size_t slash = text.find('/');
  if (slash == std::string::npos) {
    if (!parse_int(text, &f.num)) return std::nullopt;
    return f;
  }
  if (!parse_int(text.substr(0, slash), &f.num) ||
      !parse_int(text.substr(slash + 1), &f.den) || f.den == 0)
    return std::nullopt;
  if (f.den < 0) {
    f.num = -f.num;
    f.den = -f.den;
  }
  const int64_t g = std::gcd(f.num < 0 ? -f.num : f.num, f.den);
  if (g > 1) {
    f.num /= g;
    f.den /= g;
  }
  return f;
}

std::string Fraction::ToString() const {
  if (den == 1) return std::to_string(num);
  return std::to_string(num) + "/" + std::to_string(den);
}

bool operator==(const Fraction& a, const Fraction& b) {
  return a.num == b.num && a.den == b.den;
}

std::ostream& operator<<(std::ostream& os, const Fraction& f) {
  return os << f.ToString();
}

// ---------------------------------------------------------------- InfoType

bool operator==(const InfoType& a, const InfoType& b) {
  return a.name == b.name && a.coefficients == b.coefficients;
}

std::ostream& operator<<(std::ostream& os, const InfoType& type) {
  os << type.name << "/" << type.arity() << " [";
  for (int i = 0; i < type.arity(); ++i)
    os << (i ? ", " : "") << type.coefficients[i];
  return os << "]";
}

// ---------------------------------------------------------------- Instance

namespace {

bool IsIdentStart(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool IsIdentChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ||
         c == '.';
}

// A tiny scanner over one instance's text.
class Scanner {
 public:
  explicit Scanner(const std::string& text) : text_(text) {}
  void SkipSpace() {
    while (pos_ < text_.size() &&
           std::isspace(static_cast<unsigned char>(text_[pos_])))
      ++pos_;
  }
  bool Ident(std::string* out) {
    SkipSpace();
    if (pos_ >= text_.size() || !IsIdentStart(text_[pos_])) return false;
    const size_t begin = pos_;
    while (pos_ < text_.size() && IsIdentChar(text_[pos_])) ++pos_;
    *out = text_.substr(begin, pos_ - begin);
    return true;
  }
  bool Char(char c) {
    SkipSpace();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  bool AtEnd() {
    SkipSpace();
    return pos_ == text_.size();
  }
  int column() const { return static_cast<int>(pos_) + 1; }

 private:
  const std::string& text_;
  size_t pos_ = 0;
};

}  // namespace

std::optional<Instance> Instance::Parse(const std::string& text,
                                        std::string* error,
                                        int* error_column) {
  Scanner s(text);
  Instance instance;
  auto fail = [&](const std::string& message) -> std::optional<Instance> {
    if (error) *error = message;
    if (error_column) *error_column = s.column();
    return std::nullopt;
  };
  if (!s.Ident(&instance.type))
    return fail("malformed instance '" + text +
                "': expected a type name such as R(v1, t1)");
  if (!s.Char('('))
    return fail("malformed instance '" + text + "': expected '(' after '" +
                instance.type + "'");
  do {
    std::string referent;
    if (!s.Ident(&referent))
      return fail("malformed instance '" + text + "': expected a referent id");
    instance.referents.push_back(referent);
  } while (s.Char(','));
  if (!s.Char(')'))
    return fail("malformed instance '" + text + "': expected ',' or ')'");
  if (!s.AtEnd())
    return fail("malformed instance '" + text + "': unexpected text after ')'");
  std::set<std::string> seen;
  for (const std::string& r : instance.referents) {
    if (!seen.insert(r).second) {
      if (error) *error = "referent '" + r + "' appears twice in '" + text + "'";
      if (error_column) *error_column = 1;
      return std::nullopt;
    }
  }
  return instance;
}

std::string Instance::ToString() const {
  std::string out = type + "(";
  for (size_t i = 0; i < referents.size(); ++i)
    out += (i ? ", " : "") + referents[i];
  return out + ")";
}

bool operator==(const Instance& a, const Instance& b) {
  return a.type == b.type && a.referents == b.referents;
}
bool operator!=(const Instance& a, const Instance& b) { return !(a == b); }
bool operator<(const Instance& a, const Instance& b) {
  return std::tie(a.type, a.referents) < std::tie(b.type, b.referents);
}
std::ostream& operator<<(std::ostream& os, const Instance& instance) {
  return os << instance.ToString();
}

// ---------------------------------------------------------------- Rule

std::optional<Rule> Rule::Parse(const std::string& text, std::string* error) {
  const size_t arrow = text.find("=>");
  if (arrow == std::string::npos || text.find("=>", arrow + 2) != std::string::npos) {
    if (error) *error = "malformed rule '" + text + "': expected 'S => F'";
    return std::nullopt;
  }
  Rule rule;
  std::string lhs = text.substr(0, arrow);
  std::string message;
  size_t begin = 0;
  while (true) {
    const size_t plus = lhs.find('+', begin);
    const std::string part = lhs.substr(begin, plus == std::string::npos
                                                   ? std::string::npos
                                                   : plus - begin);
    std::optional<Instance> premise = Instance::Parse(part, &message);
    if (!premise) {
      if (error) *error = "malformed rule '" + text + "': " + message;
      return std::nullopt;
    }
    rule.premises.push_back(*premise);
    if (plus == std::string::npos) break;
    begin = plus + 1;
  }
  std::optional<Instance> conclusion = Instance::Parse(text.substr(arrow + 2), &message);
  if (!conclusion) {
    if (error) *error = "malformed rule '" + text + "': " + message;
    return std::nullopt;
  }
  rule.conclusion = *conclusion;
  return rule;
}

std::string Rule::ToString() const {
  std::string out;
  for (size_t i = 0; i < premises.size(); ++i)
    out += (i ? " + " : "") + premises[i].ToString();
  return out + " => " + conclusion.ToString();
}

bool operator==(const Rule& a, const Rule& b) {
  return a.premises == b.premises && a.conclusion == b.conclusion;
}
std::ostream& operator<<(std::ostream& os, const Rule& rule) {
  return os << rule.ToString();
}

// ---------------------------------------------------------------- Domain

int Domain::FindType(const std::string& name) const {
  for (size_t i = 0; i < types.size(); ++i)
    if (types[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

int FindTypeIn(const std::vector<InfoType>& types, const std::string& name) {
  for (size_t i = 0; i < types.size(); ++i)
    if (types[i].name == name) return static_cast<int>(i);
  return -1;
}

// The coefficient row of `instance` over `variables` (one column each).
internal::DenseRow RowOver(const InfoType& type, const Instance& instance,
                           const std::map<std::string, int>& variables) {
  internal::DenseRow row(variables.size());
  for (int i = 0; i < type.arity(); ++i)
    row[variables.at(instance.referents[i])] += internal::ToMpq(type.coefficients[i]);
  return row;
}

}  // namespace

std::string ValidateRule(const std::vector<InfoType>& types, const Rule& rule) {
  const std::string name = "rule '" + rule.ToString() + "'";
  if (rule.premises.empty()) return name + " has no premises";
  std::map<std::string, int> variables;
  std::vector<const InfoType*> premise_types;
  auto check_instance = [&](const Instance& instance) -> std::string {
    const int t = FindTypeIn(types, instance.type);
    if (t < 0) return name + " uses unknown type '" + instance.type + "'";
    if (types[t].arity() != static_cast<int>(instance.referents.size()))
      return name + ": " + instance.ToString() + " has " +
             std::to_string(instance.referents.size()) + " referents but " +
             instance.type + " takes " + std::to_string(types[t].arity());
    return "";
  };
  for (const Instance& premise : rule.premises) {
    std::string problem = check_instance(premise);
    if (!problem.empty()) return problem;
    for (const std::string& v : premise.referents)
      variables.emplace(v, static_cast<int>(variables.size()));
  }
  std::string problem = check_instance(rule.conclusion);
  if (!problem.empty()) return problem;
  for (const std::string& v : rule.conclusion.referents)
    if (!variables.count(v))
      return name + ": variable " + v +
             " of the conclusion appears in no premise, so the premises cannot "
             "determine it";
  for (size_t i = 0; i < rule.premises.size(); ++i) {
    if (rule.premises[i] == rule.conclusion)
      return name + ": the conclusion is one of the premises";
    for (size_t j = 0; j < i; ++j)
      if (rule.premises[i] == rule.premises[j])
        return name + ": premise " + rule.premises[i].ToString() + " is listed twice";
  }
  std::vector<internal::DenseRow> rows;
  for (const Instance& premise : rule.premises)
    rows.push_back(RowOver(types[FindTypeIn(types, premise.type)], premise, variables));
  const internal::DenseRow target =
      RowOver(types[FindTypeIn(types, rule.conclusion.type)], rule.conclusion, variables);
  if (!internal::InSpan(rows, target))
    return name + " is not a valid inference: the premises do not determine " +
           rule.conclusion.ToString() + " under the linear semantics";
  for (size_t i = 0; i < rows.size(); ++i) {
    std::vector<internal::DenseRow> without = rows;
    without.erase(without.begin() + i);
    if (internal::InSpan(without, target))
      return name + " is not minimal: premise " + rule.premises[i].ToString() +
             " is not needed";
  }
  return "";
}

}  // namespace mtmr
