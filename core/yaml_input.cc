#include "core/yaml_input.h"

#include <cmath>
#include <fstream>
#include <yaml-cpp/depthguard.h>
#include <sstream>

#include "mtmr/info.h"

namespace mtmr {
namespace internal {

namespace {

// Our formats nest a few levels deep; anything deeper is refused before
// yaml-cpp recurses into it.
constexpr int kMaxNesting = 64;

// The deepest bracket nesting of flow collections and the location where the
// limit is first exceeded (a cheap guard; block nesting is bounded by
// indentation and yaml-cpp's own depth guard).
bool TooDeep(const std::string& text, int* line, int* column) {
  int depth = 0;
  int l = 1, c = 1;
  bool in_single = false, in_double = false, in_comment = false;
  for (char ch : text) {
    if (ch == '\n') {
      ++l;
      c = 1;
      in_comment = false;
      continue;
    }
    if (!in_comment) {
      if (in_double) {
        if (ch == '"') in_double = false;
      } else if (in_single) {
        if (ch == '\'') in_single = false;
      } else if (ch == '"') {
        in_double = true;
      } else if (ch == '\'') {
        in_single = true;
      } else if (ch == '#') {
        in_comment = true;
      } else if (ch == '[' || ch == '{') {
        if (++depth > kMaxNesting) {
          *line = l;
          *column = c;
          return true;
        }
      } else if (ch == ']' || ch == '}') {
        if (depth > 0) --depth;
      }
    }
    ++c;
  }
  return false;
}

}  // namespace

Location YamlReader::At(const YAML::Node& node) const {
  Location location{file_, 0, 0};
  if (node.IsDefined()) {
    const YAML::Mark mark = node.Mark();
    if (mark.line >= 0) {
      location.line = mark.line + 1;
      location.column = mark.column + 1;
    }
  }
  return location;
}

void YamlReader::Fail(const YAML::Node& node, const std::string& message) const {
  throw InputError{Error{At(node), message}};
}

void YamlReader::FailAt(const Location& location, const std::string& message) const {
  throw InputError{Error{location, message}};
}

YAML::Node YamlReader::Parse(const std::string& text) const {
  bool blank = true;
  for (char ch : text)
    if (!std::isspace(static_cast<unsigned char>(ch))) blank = false;
  if (blank) FailAt(Location{file_, 0, 0}, "file is empty");
  int line = 0, column = 0;
  if (TooDeep(text, &line, &column))
    FailAt(Location{file_, line, column},
           "nesting deeper than " + std::to_string(kMaxNesting) + " levels");
  try {
    YAML::Node root = YAML::Load(text);
    if (root.IsNull() || !root.IsDefined())
      FailAt(Location{file_, 0, 0}, "file holds no YAML document");
    return root;
  } catch (const YAML::DeepRecursion& e) {
    FailAt(Location{file_, e.mark.line + 1, e.mark.column + 1}, "nesting too deep");
  } catch (const YAML::Exception& e) {
    Location location{file_, 0, 0};
    if (e.mark.line >= 0) {
      location.line = e.mark.line + 1;
      location.column = e.mark.column + 1;
    }
    FailAt(location, "not valid YAML: " + e.msg);
  }
}

void YamlReader::ExpectMap(const YAML::Node& node, const std::string& what) const {
  if (!node.IsMap()) Fail(node, what + " must be a map");
}

void YamlReader::ExpectSequence(const YAML::Node& node, const std::string& what) const {
  if (!node.IsSequence()) Fail(node, what + " must be a list");
}

void YamlReader::ExpectKeys(const YAML::Node& node,
                            const std::vector<std::string>& allowed,
                            const std::string& what) const {
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) Fail(entry.first, what + ": keys must be names");
    const std::string key = entry.first.Scalar();
    bool known = false;
    for (const std::string& a : allowed) known = known || a == key;
    if (!known) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      Fail(entry.first, what + ": unknown key '" + key + "' (expected one of: " + list + ")");
    }
  }
}

std::string YamlReader::String(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) Fail(node, what + " must be a string");
  return node.Scalar();
}

std::string YamlReader::Id(const YAML::Node& node, const std::string& what) const {
  const std::string id = String(node, what);
  std::string problem;
  std::optional<Instance> probe = Instance::Parse("G(" + id + ")", &problem);
  if (id.empty() || !probe || probe->referents.size() != 1 || probe->referents[0] != id)
    Fail(node, what + " '" + id +
                   "' is not a valid id (letters, digits, '_', '-', '.', "
                   "starting with a letter or '_')");
  return id;
}

double YamlReader::Number(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) Fail(node, what + " must be a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    Fail(node, what + " must be a number, not '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value)) Fail(node, what + " must be finite, not '" + node.Scalar() + "'");
  return value;
}

double YamlReader::NonNegative(const YAML::Node& node, const std::string& what) const {
  const double value = Number(node, what);
  if (value < 0) Fail(node, what + " must not be negative (got " + node.Scalar() + ")");
  return value;
}

double YamlReader::Positive(const YAML::Node& node, const std::string& what) const {
  const double value = Number(node, what);
  if (value <= 0) Fail(node, what + " must be positive (got " + node.Scalar() + ")");
  return value;
}

int YamlReader::Integer(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) Fail(node, what + " must be an integer");
  try {
    return node.as<int>();
  } catch (const YAML::Exception&) {
    Fail(node, what + " must be an integer, not '" + node.Scalar() + "'");
  }
}

bool YamlReader::Bool(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) Fail(node, what + " must be true or false");
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    Fail(node, what + " must be true or false, not '" + node.Scalar() + "'");
  }
}

Vec2 YamlReader::Point(const YAML::Node& node, const std::string& what) const {
  if (!node.IsSequence() || node.size() != 2)
    Fail(node, what + " must be a point [x, y]");
  return Vec2{Number(node[0], what + " x"), Number(node[1], what + " y")};
}

std::vector<Vec2> YamlReader::Points(const YAML::Node& node, const std::string& what) const {
  ExpectSequence(node, what);
  std::vector<Vec2> points;
  for (size_t i = 0; i < node.size(); ++i)
    points.push_back(Point(node[i], what + " vertex " + std::to_string(i)));
  return points;
}

YAML::Node YamlReader::Get(const YAML::Node& node, const std::string& key) {
  for (const auto& entry : node)
    if (entry.first.IsScalar() && entry.first.Scalar() == key) {
      if (entry.second.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
      return entry.second;
    }
  return YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node YamlReader::Require(const YAML::Node& node, const std::string& key,
                               const std::string& what) const {
  YAML::Node value = Get(node, key);
  if (!value.IsDefined()) Fail(node, what + ": missing key '" + key + "'");
  return value;
}

std::optional<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return buffer.str();
}

}  // namespace internal
}  // namespace mtmr
