#include "lmcp/xml.h"

#include <cassert>
#include <cerrno>
#include <charconv>
#include <cstdlib>

namespace mtmr {
namespace lmcp {
namespace {

template <typename Real>
std::string RealText(Real value) {
  char buffer[64];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string IntegerText(const FieldInfo& field, int64_t value) {
  if (field.kind == FieldKind::kEnum) {
    const char* name = EnumName(field.ref, static_cast<int32_t>(value));
    if (name != nullptr) return name;
  } else if (field.kind == FieldKind::kBool && (value == 0 || value == 1)) {
    return value ? "true" : "false";
  }
  return std::to_string(value);
}

// The element name of an array element of a primitive or enum field.
std::string ElementName(const FieldInfo& field) {
  if (field.kind == FieldKind::kEnum) return Enum(field.ref).name;
  return FieldKindName(field.kind);
}

void Indent(int indent, std::string* out) { out->append(indent, ' '); }

void AppendScalar(const std::string& name, const std::string& text, int indent, std::string* out) {
  Indent(indent, out);
  if (text.empty()) {
    *out += "<" + name + "/>\n";
  } else {
    *out += "<" + name + ">" + XmlEscape(text) + "</" + name + ">\n";
  }
}

// The i-th primitive element of a value as text.
std::string PrimitiveText(const FieldInfo& field, const Value& value, size_t i) {
  switch (field.kind) {
    case FieldKind::kReal32:
      return RealText(value.real32s[i]);
    case FieldKind::kReal64:
      return RealText(value.real64s[i]);
    case FieldKind::kString:
      return value.strings[i];
    default:
      return IntegerText(field, value.integers[i]);
  }
}


// --- Reading -----------------------------------------------------------------

class Parser {
 public:
  Parser(std::string_view text, const std::string& file, Error* error)
      : text_(text), file_(file), error_(error) {}

  std::optional<XmlElement> Document() {
    SkipMisc();
    if (failed_) return std::nullopt;
    if (AtEnd() || Peek() != '<') {
      Fail("expected the root element");
      return std::nullopt;
    }
    XmlElement root;
    if (!Element(&root, 0)) return std::nullopt;
    SkipMisc();
    if (failed_) return std::nullopt;
    if (!AtEnd()) {
      Fail("unexpected content after the root element");
      return std::nullopt;
    }
    return root;
  }

 private:
  bool AtEnd() const { return pos_ >= text_.size(); }
  char Peek() const { return text_[pos_]; }
  bool LookingAt(std::string_view s) const { return text_.substr(pos_, s.size()) == s; }

  void Advance(size_t n) {
    for (size_t i = 0; i < n && pos_ < text_.size(); ++i, ++pos_) {
      if (text_[pos_] == '\n') {
        ++line_;
        column_ = 1;
      } else {
        ++column_;
      }
    }
  }

  bool Fail(const std::string& message) {
    if (!failed_) {
      error_->location = Location{file_, line_, column_};
      error_->message = message;
    }
    failed_ = true;
    return false;
  }

  void SkipSpace() {
    while (!AtEnd() && (Peek() == ' ' || Peek() == '\t' || Peek() == '\n' || Peek() == '\r')) {
      Advance(1);
    }
  }

  bool SkipPast(std::string_view end, const char* what) {
    const size_t found = text_.find(end, pos_);
    if (found == std::string_view::npos) {
      return Fail(std::string("unterminated ") + what);
    }
    Advance(found + end.size() - pos_);
    return true;
  }

  // Whitespace, comments, processing instructions and a DOCTYPE.
  void SkipMisc() {
    while (!failed_) {
      SkipSpace();
      if (LookingAt("<?")) {
        SkipPast("?>", "processing instruction");
      } else if (LookingAt("<!--")) {
        SkipPast("-->", "comment");
      } else if (LookingAt("<!DOCTYPE")) {
        SkipPast(">", "DOCTYPE");
      } else {
        return;
      }
    }
  }

  static bool IsNameChar(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.' || c == ':';
  }

  bool Name(std::string* name) {
    const size_t start = pos_;
    while (!AtEnd() && IsNameChar(Peek())) Advance(1);
    if (pos_ == start) return Fail("expected a name");
    *name = std::string(text_.substr(start, pos_ - start));
    return true;
  }

  // Character data up to `stop`, entities resolved.
  bool CharData(char stop, std::string* out) {
    while (!AtEnd() && Peek() != stop && !(stop != '<' && Peek() == '<')) {
      if (Peek() == '&') {
        const size_t semicolon = text_.find(';', pos_);
        if (semicolon == std::string_view::npos || semicolon - pos_ > 10) {
          return Fail("bad character reference");
        }
        const std::string_view entity = text_.substr(pos_ + 1, semicolon - pos_ - 1);
        if (entity == "lt") {
          *out += '<';
        } else if (entity == "gt") {
          *out += '>';
        } else if (entity == "amp") {
          *out += '&';
        } else if (entity == "quot") {
          *out += '"';
        } else if (entity == "apos") {
          *out += '\'';
        } else if (!entity.empty() && entity[0] == '#') {
          const bool hex = entity.size() > 1 && (entity[1] == 'x' || entity[1] == 'X');
          const std::string digits(entity.substr(hex ? 2 : 1));
          char* end = nullptr;
          const long code = std::strtol(digits.c_str(), &end, hex ? 16 : 10);
          if (digits.empty() || *end != '\0' || code <= 0 || code > 0x10ffff) {
            return Fail("bad character reference &" + std::string(entity) + ";");
          }
          AppendUtf8(static_cast<unsigned long>(code), out);
        } else {
          return Fail("unknown entity &" + std::string(entity) + ";");
        }
        Advance(semicolon + 1 - pos_);
      } else {
        *out += Peek();
        Advance(1);
      }
    }
    return true;
  }

  static void AppendUtf8(unsigned long code, std::string* out) {
    if (code < 0x80) {
      *out += static_cast<char>(code);
    } else if (code < 0x800) {
      *out += static_cast<char>(0xc0 | (code >> 6));
      *out += static_cast<char>(0x80 | (code & 0x3f));
    } else if (code < 0x10000) {
      *out += static_cast<char>(0xe0 | (code >> 12));
      *out += static_cast<char>(0x80 | ((code >> 6) & 0x3f));
      *out += static_cast<char>(0x80 | (code & 0x3f));
    } else {
      *out += static_cast<char>(0xf0 | (code >> 18));
      *out += static_cast<char>(0x80 | ((code >> 12) & 0x3f));
      *out += static_cast<char>(0x80 | ((code >> 6) & 0x3f));
      *out += static_cast<char>(0x80 | (code & 0x3f));
    }
  }

  bool Element(XmlElement* element, int depth) {
    if (depth > 200) return Fail("elements nested too deeply");
    element->line = line_;
    element->column = column_;
    Advance(1);  // '<'
    if (!Name(&element->name)) return false;
    while (true) {
      SkipSpace();
      if (AtEnd()) return Fail("unterminated start tag <" + element->name + ">");
      if (LookingAt("/>")) {
        Advance(2);
        return true;
      }
      if (Peek() == '>') {
        Advance(1);
        break;
      }
      std::string name, value;
      if (!Name(&name)) return false;
      SkipSpace();
      if (AtEnd() || Peek() != '=') return Fail("expected '=' after attribute " + name);
      Advance(1);
      SkipSpace();
      if (AtEnd() || (Peek() != '"' && Peek() != '\'')) {
        return Fail("expected a quoted value for attribute " + name);
      }
      const char quote = Peek();
      Advance(1);
      if (!CharData(quote, &value)) return false;
      if (AtEnd() || Peek() != quote) {
        return Fail("unterminated value of attribute " + name);
      }
      Advance(1);
      element->attributes.emplace_back(std::move(name), std::move(value));
    }
    // Content.
    while (true) {
      if (!CharData('<', &element->text)) return false;
      if (AtEnd()) return Fail("element <" + element->name + "> is not closed");
      if (LookingAt("</")) {
        Advance(2);
        std::string name;
        if (!Name(&name)) return false;
        if (name != element->name) {
          return Fail("</" + name + "> closes <" + element->name + ">");
        }
        SkipSpace();
        if (AtEnd() || Peek() != '>') return Fail("expected '>'");
        Advance(1);
        return true;
      }
      if (LookingAt("<!--")) {
        if (!SkipPast("-->", "comment")) return false;
      } else if (LookingAt("<![CDATA[")) {
        Advance(9);
        const size_t end = text_.find("]]>", pos_);
        if (end == std::string_view::npos) return Fail("unterminated CDATA section");
        element->text += std::string(text_.substr(pos_, end - pos_));
        Advance(end + 3 - pos_);
      } else if (LookingAt("<?")) {
        if (!SkipPast("?>", "processing instruction")) return false;
      } else {
        element->children.emplace_back();
        if (!Element(&element->children.back(), depth + 1)) return false;
      }
    }
  }

  std::string_view text_;
  const std::string& file_;
  Error* error_;
  size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
  bool failed_ = false;
};

std::string Trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const size_t end = text.find_last_not_of(" \t\r\n");
  return text.substr(begin, end - begin + 1);
}

class ObjectReader {
 public:
  ObjectReader(const std::string& file, std::vector<std::string>* skipped, Error* error)
      : file_(file), skipped_(skipped), error_(error) {}

  bool Read(const XmlElement& element, Object* object) {
    const uint32_t type = FindStructByName(element.name);
    if (type == 0) return Fail(element, "unknown CMASI type <" + element.name + ">");
    if (const std::string* series = element.Attribute("Series")) {
      if (*series != kCmasiSeriesName) {
        return Fail(element, "series \"" + *series + "\" is not CMASI");
      }
    }
    *object = Object::Make(type);
    const std::vector<const FieldInfo*>& infos = AllFields(type);
    for (const XmlElement& child : element.children) {
      const int index = FieldIndex(type, child.name);
      if (index < 0) {
        if (skipped_ != nullptr) skipped_->push_back(element.name + "." + child.name);
        continue;
      }
      if (!Field(child, *infos[index], &object->fields[index])) return false;
    }
    return true;
  }

 private:
  bool Fail(const XmlElement& element, const std::string& message) {
    error_->location = Location{file_, element.line, element.column};
    error_->message = message;
    return false;
  }

  bool Field(const XmlElement& element, const FieldInfo& field, Value* value) {
    Value result;
    if (field.kind == FieldKind::kStruct) {
      if (!field.is_array && element.children.size() > 1) {
        return Fail(element, std::string(field.name) + " holds more than one object");
      }
      for (const XmlElement& child : element.children) {
        Object object;
        if (!Read(child, &object)) return false;
        if (!IsSubtypeOf(object.type, field.ref)) {
          return Fail(child, std::string(field.name) + " must hold a " +
                                 FindStruct(field.ref)->name + ", not a " + child.name);
        }
        result.objects.push_back(std::move(object));
      }
      if (!field.is_array && result.objects.empty()) result.objects.emplace_back();
    } else if (field.is_array) {
      for (const XmlElement& child : element.children) {
        if (!Primitive(child, field, Trim(child.text), &result)) return false;
      }
    } else {
      const std::string text = field.kind == FieldKind::kString ? element.text : Trim(element.text);
      if (!Primitive(element, field, text, &result)) return false;
    }
    *value = std::move(result);
    return true;
  }

  bool Primitive(const XmlElement& element, const FieldInfo& field, const std::string& text,
                 Value* value) {
    const std::string bad = "bad " + std::string(FieldKindName(field.kind)) + " value \"" + text +
                            "\" for " + field.name;
    if (field.kind == FieldKind::kString) {
      value->strings.push_back(text);
      return true;
    }
    if (field.kind == FieldKind::kReal32 || field.kind == FieldKind::kReal64) {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0') return Fail(element, bad);
      if (field.kind == FieldKind::kReal32) {
        value->real32s.push_back(std::strtof(text.c_str(), nullptr));
      } else {
        value->real64s.push_back(v);
      }
      return true;
    }
    if (field.kind == FieldKind::kEnum) {
      if (std::optional<int32_t> v = EnumValue(field.ref, text)) {
        value->integers.push_back(*v);
        return true;
      }
    }
    if (field.kind == FieldKind::kBool && (text == "true" || text == "false")) {
      value->integers.push_back(text == "true" ? 1 : 0);
      return true;
    }
    int64_t v = 0;
    const std::from_chars_result parsed =
        std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || parsed.ec != std::errc() || parsed.ptr != text.data() + text.size()) {
      return Fail(element, bad);
    }
    value->integers.push_back(v);
    return true;
  }

  const std::string& file_;
  std::vector<std::string>* skipped_;
  Error* error_;
};

}  // namespace

std::string XmlEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
        break;
    }
  }
  return out;
}

void AppendObjectXml(const Object& object, int indent, const std::string& attributes,
                     std::string* out) {
  assert(!object.is_null());
  const std::string name = object.TypeName();
  Indent(indent, out);
  *out += "<" + name + " " + attributes + "Series=\"" + kCmasiSeriesName + "\">\n";
  const std::vector<const FieldInfo*>& infos = AllFields(object.type);
  for (size_t i = 0; i < infos.size(); ++i) {
    const FieldInfo& field = *infos[i];
    const Value& value = object.fields[i];
    const size_t count = ElementCount(value, field.kind);
    if (field.kind == FieldKind::kStruct && !field.is_array) {
      if (value.objects.empty() || value.objects[0].is_null()) continue;
      Indent(indent + 2, out);
      *out += std::string("<") + field.name + ">\n";
      AppendObjectXml(value.objects[0], indent + 4, "", out);
      Indent(indent + 2, out);
      *out += std::string("</") + field.name + ">\n";
    } else if (!field.is_array) {
      AppendScalar(field.name, PrimitiveText(field, value, 0), indent + 2, out);
    } else if (count == 0) {
      Indent(indent + 2, out);
      *out += std::string("<") + field.name + "/>\n";
    } else {
      Indent(indent + 2, out);
      *out += std::string("<") + field.name + ">\n";
      for (size_t j = 0; j < count; ++j) {
        if (field.kind == FieldKind::kStruct) {
          if (!value.objects[j].is_null()) {
            AppendObjectXml(value.objects[j], indent + 4, "", out);
          }
        } else {
          AppendScalar(ElementName(field), PrimitiveText(field, value, j), indent + 4, out);
        }
      }
      Indent(indent + 2, out);
      *out += std::string("</") + field.name + ">\n";
    }
  }
  Indent(indent, out);
  *out += "</" + name + ">\n";
}

const std::string* XmlElement::Attribute(std::string_view name) const {
  for (const auto& [key, value] : attributes) {
    if (key == name) return &value;
  }
  return nullptr;
}

const XmlElement* XmlElement::Child(std::string_view name) const {
  for (const XmlElement& child : children) {
    if (child.name == name) return &child;
  }
  return nullptr;
}

std::optional<XmlElement> ParseXml(std::string_view text, const std::string& file, Error* error) {
  Parser parser(text, file, error);
  return parser.Document();
}

std::optional<Object> ObjectFromXml(const XmlElement& element, const std::string& file,
                                    std::vector<std::string>* skipped, Error* error) {
  ObjectReader reader(file, skipped, error);
  Object object;
  if (!reader.Read(element, &object)) return std::nullopt;
  return object;
}

}  // namespace lmcp
}  // namespace mtmr
