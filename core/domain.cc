// Domain files: information types and rules (docs/domains.md).
#include <cstdio>
#include <set>

#include "core/expects.h"
#include "core/yaml_input.h"
#include "mtmr/info.h"

namespace mtmr {

// Defined in the generated builtin_domains.cc (data/domains/uav.yaml).
extern const char kUavDomainYaml[];

namespace {

constexpr int kMaxArity = 4;

// validate_rules: check each rule against the linear semantics (every file
// but the builtin text, which BuiltinDomainIsTheShippedFile ties to the
// shipped file that LoadDomain checks).
Domain ReadDomain(const internal::YamlReader& reader, const YAML::Node& root,
                  bool validate_rules) {
  reader.ExpectMap(root, "domain file");
  reader.ExpectKeys(root, {"name", "types", "rules", "derive_rules"}, "domain");
  Domain domain;
  const YAML::Node name = internal::YamlReader::Get(root, "name");
  if (name.IsDefined()) domain.name = reader.String(name, "domain name");
  const YAML::Node types = reader.Require(root, "types", "domain");
  reader.ExpectSequence(types, "types");
  if (types.size() == 0) reader.Fail(types, "a domain needs at least one type");
  for (const YAML::Node& t : types) {
    reader.ExpectMap(t, "type");
    reader.ExpectKeys(t, {"name", "coefficients", "description"}, "type");
    InfoType type;
    const YAML::Node type_name = reader.Require(t, "name", "type");
    type.name = reader.String(type_name, "type name");
    std::string problem;
    std::optional<Instance> probe = Instance::Parse(type.name + "(x)", &problem);
    if (!probe || probe->type != type.name)
      reader.Fail(type_name, "type name '" + type.name + "' is not an identifier");
    if (domain.FindType(type.name) >= 0)
      reader.Fail(type_name, "type '" + type.name + "' is declared twice");
    const YAML::Node coefficients = reader.Require(t, "coefficients", "type " + type.name);
    reader.ExpectSequence(coefficients, "coefficients of " + type.name);
    if (coefficients.size() == 0 || coefficients.size() > kMaxArity)
      reader.Fail(coefficients, "type " + type.name + " must have 1 to " +
                                    std::to_string(kMaxArity) + " coefficients");
    for (const YAML::Node& c : coefficients) {
      std::optional<Fraction> f =
          c.IsScalar() ? Fraction::Parse(c.Scalar()) : std::nullopt;
      if (!f)
        reader.Fail(c, "coefficient of " + type.name +
                           " must be an integer or a fraction such as 1/3");
      if (f->num == 0)
        reader.Fail(c, "coefficient of " + type.name +
                           " must not be zero (the referent would not matter)");
      type.coefficients.push_back(*f);
    }
    const YAML::Node description = internal::YamlReader::Get(t, "description");
    if (description.IsDefined())
      type.description = reader.String(description, "description");
    domain.types.push_back(type);
  }
  std::set<std::string> seen_rules;
  const YAML::Node rules = internal::YamlReader::Get(root, "rules");
  if (rules.IsDefined()) {
    reader.ExpectSequence(rules, "rules");
    for (const YAML::Node& r : rules) {
      const std::string text = reader.String(r, "rule");
      std::string problem;
      std::optional<Rule> rule = Rule::Parse(text, &problem);
      if (!rule) reader.Fail(r, problem);
      if (validate_rules) {
        problem = ValidateRule(domain.types, *rule);
        if (!problem.empty()) reader.Fail(r, problem);
      }
      if (!seen_rules.insert(rule->ToString()).second)
        reader.Fail(r, "rule '" + rule->ToString() + "' is listed twice");
      domain.rules.push_back(*rule);
    }
  }
  const YAML::Node derive = internal::YamlReader::Get(root, "derive_rules");
  if (derive.IsDefined()) {
    reader.ExpectMap(derive, "derive_rules");
    reader.ExpectKeys(derive, {"max_premises", "max_variables", "max_size"}, "derive_rules");
    DeriveRulesOptions options;
    const YAML::Node premises = internal::YamlReader::Get(derive, "max_premises");
    if (premises.IsDefined()) options.max_premises = reader.Integer(premises, "max_premises");
    const YAML::Node variables = internal::YamlReader::Get(derive, "max_variables");
    if (variables.IsDefined()) options.max_variables = reader.Integer(variables, "max_variables");
    const YAML::Node size = internal::YamlReader::Get(derive, "max_size");
    if (size.IsDefined()) options.max_size = reader.Integer(size, "max_size");
    if (options.max_size < 0 || options.max_size > 12)
      reader.Fail(derive, "derive_rules.max_size must be 0 (no bound) to 12");
    if (options.max_premises < 1 || options.max_premises > 4)
      reader.Fail(derive, "derive_rules.max_premises must be 1 to 4");
    if (options.max_variables < 1 || options.max_variables > 6)
      reader.Fail(derive, "derive_rules.max_variables must be 1 to 6");
    for (const Rule& rule : DeriveRules(domain.types, options))
      if (seen_rules.insert(rule.ToString()).second) domain.rules.push_back(rule);
  }
  return domain;
}

std::optional<Domain> ParseDomainText(const std::string& yaml_text, const std::string& file_name,
                                      bool validate_rules, Error* error) {
  internal::YamlReader reader(file_name);
  try {
    return ReadDomain(reader, reader.Parse(yaml_text), validate_rules);
  } catch (const internal::InputError& e) {
    *error = e.error;
    return std::nullopt;
  }
}

}  // namespace

std::optional<Domain> ParseDomain(const std::string& yaml_text,
                                  const std::string& file_name, Error* error) {
  return ParseDomainText(yaml_text, file_name, /*validate_rules=*/true, error);
}

std::optional<Domain> LoadDomain(const std::string& path, Error* error) {
  std::optional<std::string> text = internal::ReadFile(path);
  if (!text) {
    *error = Error{Location{path, 0, 0}, "cannot read domain file"};
    return std::nullopt;
  }
  return ParseDomain(*text, path, error);
}

const Domain& BuiltinUavDomain() {
  static const Domain domain = [] {
    Error error;
    // 1,754 rules: validating each under the linear semantics would take
    // about 0.1 s at every start.
    std::optional<Domain> parsed =
        ParseDomainText(kUavDomainYaml, "<builtin uav>", /*validate_rules=*/false, &error);
    // The builtin text is compiled from data/domains/uav.yaml, which the
    // tests load: failing here is a programming error.
    if (!parsed) std::fprintf(stderr, "%s\n", error.ToString().c_str());
    internal::Expects(parsed.has_value(), "builtin uav domain does not load");
    return std::move(*parsed);
  }();
  return domain;
}

}  // namespace mtmr
