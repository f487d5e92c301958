#include "lmcp/object.h"

#include <cassert>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace mtmr {
namespace lmcp {
namespace {

bool IsIntegerKind(FieldKind kind) {
  switch (kind) {
    case FieldKind::kBool:
    case FieldKind::kByte:
    case FieldKind::kChar:
    case FieldKind::kInt16:
    case FieldKind::kUInt16:
    case FieldKind::kInt32:
    case FieldKind::kUInt32:
    case FieldKind::kInt64:
    case FieldKind::kEnum:
      return true;
    default:
      return false;
  }
}

const FieldInfo& Info(const Object& object, std::string_view name, int* index) {
  assert(!object.is_null());
  *index = FieldIndex(object.type, name);
  assert(*index >= 0 && "no such field");
  assert(object.fields.size() == AllFields(object.type).size());
  return *AllFields(object.type)[*index];
}


size_t TotalElements(const Value& value) {
  return value.integers.size() + value.real32s.size() + value.real64s.size() +
         value.strings.size() + value.objects.size();
}

template <typename Real>
void PrintReal(std::ostream& os, Real value) {
  char buffer[64];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  os.write(buffer, result.ptr - buffer);
}

void PrintElement(std::ostream& os, const Value& value, const FieldInfo& field, size_t i) {
  if (IsIntegerKind(field.kind)) {
    const int64_t v = value.integers[i];
    if (field.kind == FieldKind::kEnum) {
      const char* name = EnumName(field.ref, static_cast<int32_t>(v));
      if (name != nullptr) {
        os << name;
        return;
      }
    } else if (field.kind == FieldKind::kBool && (v == 0 || v == 1)) {
      os << (v ? "true" : "false");
      return;
    }
    os << v;
    return;
  }
  switch (field.kind) {
    case FieldKind::kReal32:
      PrintReal(os, value.real32s[i]);
      break;
    case FieldKind::kReal64:
      PrintReal(os, value.real64s[i]);
      break;
    case FieldKind::kString:
      os << '"' << value.strings[i] << '"';
      break;
    case FieldKind::kStruct:
      os << value.objects[i];
      break;
    default:
      break;
  }
}

}  // namespace

size_t ElementCount(const Value& value, FieldKind kind) {
  if (IsIntegerKind(kind)) return value.integers.size();
  switch (kind) {
    case FieldKind::kReal32:
      return value.real32s.size();
    case FieldKind::kReal64:
      return value.real64s.size();
    case FieldKind::kString:
      return value.strings.size();
    case FieldKind::kStruct:
      return value.objects.size();
    default:
      return 0;
  }
}

const char* Object::TypeName() const {
  const StructInfo* info = FindStruct(type);
  return info == nullptr ? "null" : info->name;
}

std::string Object::FullTypeName() const {
  assert(!is_null());
  return std::string(kCmasiNamespace) + "." + TypeName();
}

Object Object::Make(uint32_t type) {
  assert(FindStruct(type) != nullptr);
  Object object;
  object.type = type;
  for (const FieldInfo* field : AllFields(type)) {
    Value value;
    if (!field->is_array) {
      const char* text = field->default_value;
      if (IsIntegerKind(field->kind)) {
        int64_t v = 0;
        if (field->kind == FieldKind::kEnum) {
          if (*text != '\0') v = EnumValue(field->ref, text).value_or(0);
        } else if (field->kind == FieldKind::kBool) {
          v = std::strcmp(text, "true") == 0 ? 1 : 0;
        } else if (*text != '\0') {
          v = static_cast<int64_t>(std::strtod(text, nullptr));
        }
        value.integers.push_back(v);
      } else if (field->kind == FieldKind::kReal32) {
        value.real32s.push_back(*text ? std::strtof(text, nullptr) : 0.0f);
      } else if (field->kind == FieldKind::kReal64) {
        value.real64s.push_back(*text ? std::strtod(text, nullptr) : 0.0);
      } else if (field->kind == FieldKind::kString) {
        value.strings.push_back(text);
      } else {
        value.objects.push_back(Object());  // Struct fields start null.
      }
    }
    object.fields.push_back(std::move(value));
  }
  return object;
}

std::string Object::Validate() const {
  if (is_null()) return fields.empty() ? "" : "a null object has fields";
  if (FindStruct(type) == nullptr) {
    return "unknown CMASI type " + std::to_string(type);
  }
  const std::vector<const FieldInfo*>& infos = AllFields(type);
  if (fields.size() != infos.size()) {
    return std::string(TypeName()) + " has " + std::to_string(fields.size()) +
           " fields, the schema " + std::to_string(infos.size());
  }
  for (size_t i = 0; i < infos.size(); ++i) {
    const FieldInfo& info = *infos[i];
    const Value& value = fields[i];
    const std::string where = std::string(TypeName()) + "." + info.name;
    const size_t count = ElementCount(value, info.kind);
    if (count != TotalElements(value)) {
      return where + " holds values of the wrong kind";
    }
    if (!info.is_array && count != 1) {
      return where + " is a scalar but holds " + std::to_string(count) + " values";
    }
    if (info.is_array && count > 65535) {
      return where + " has more than 65535 elements";
    }
    for (const Object& child : value.objects) {
      if (!child.is_null() && !IsSubtypeOf(child.type, info.ref)) {
        return where + " holds a " + child.TypeName() + ", not a " + FindStruct(info.ref)->name;
      }
      std::string child_error = child.Validate();
      if (!child_error.empty()) return child_error;
    }
  }
  return "";
}

Value& Object::Field(std::string_view name) {
  int index = 0;
  Info(*this, name, &index);
  return fields[index];
}

const Value& Object::Field(std::string_view name) const {
  int index = 0;
  Info(*this, name, &index);
  return fields[index];
}

bool Object::HasField(std::string_view name) const {
  return !is_null() && FieldIndex(type, name) >= 0;
}

int64_t Object::GetInt(std::string_view name) const {
  int index = 0;
  const FieldInfo& info = Info(*this, name, &index);
  assert(IsIntegerKind(info.kind) && !info.is_array);
  (void)info;
  return fields[index].integers.at(0);
}

double Object::GetReal(std::string_view name) const {
  int index = 0;
  const FieldInfo& info = Info(*this, name, &index);
  assert(!info.is_array);
  if (info.kind == FieldKind::kReal32) return fields[index].real32s.at(0);
  assert(info.kind == FieldKind::kReal64);
  return fields[index].real64s.at(0);
}

const std::string& Object::GetString(std::string_view name) const {
  int index = 0;
  const FieldInfo& info = Info(*this, name, &index);
  assert(info.kind == FieldKind::kString && !info.is_array);
  (void)info;
  return fields[index].strings.at(0);
}

const Object& Object::GetObject(std::string_view name) const {
  int index = 0;
  const FieldInfo& info = Info(*this, name, &index);
  assert(info.kind == FieldKind::kStruct && !info.is_array);
  (void)info;
  return fields[index].objects.at(0);
}

std::vector<int64_t> Object::GetInts(std::string_view name) const {
  int index = 0;
  const FieldInfo& info = Info(*this, name, &index);
  assert(IsIntegerKind(info.kind) && info.is_array);
  (void)info;
  return fields[index].integers;
}

const std::vector<Object>& Object::GetObjects(std::string_view name) const {
  int index = 0;
  const FieldInfo& info = Info(*this, name, &index);
  assert(info.kind == FieldKind::kStruct && info.is_array);
  (void)info;
  return fields[index].objects;
}

void Object::SetInt(std::string_view name, int64_t value) {
  int index = 0;
  const FieldInfo& info = Info(*this, name, &index);
  assert(IsIntegerKind(info.kind) && !info.is_array);
  (void)info;
  fields[index].integers.assign(1, value);
}

void Object::SetReal(std::string_view name, double value) {
  int index = 0;
  const FieldInfo& info = Info(*this, name, &index);
  assert(!info.is_array);
  if (info.kind == FieldKind::kReal32) {
    fields[index].real32s.assign(1, static_cast<float>(value));
  } else {
    assert(info.kind == FieldKind::kReal64);
    fields[index].real64s.assign(1, value);
  }
}

void Object::SetString(std::string_view name, std::string value) {
  int index = 0;
  const FieldInfo& info = Info(*this, name, &index);
  assert(info.kind == FieldKind::kString && !info.is_array);
  (void)info;
  fields[index].strings.assign(1, std::move(value));
}

void Object::SetObject(std::string_view name, Object value) {
  int index = 0;
  const FieldInfo& info = Info(*this, name, &index);
  assert(info.kind == FieldKind::kStruct && !info.is_array);
  assert(value.is_null() || IsSubtypeOf(value.type, info.ref));
  (void)info;
  fields[index].objects.clear();
  fields[index].objects.push_back(std::move(value));
}

void Object::SetInts(std::string_view name, std::vector<int64_t> values) {
  int index = 0;
  const FieldInfo& info = Info(*this, name, &index);
  assert(IsIntegerKind(info.kind) && info.is_array);
  (void)info;
  fields[index].integers = std::move(values);
}

void Object::SetObjects(std::string_view name, std::vector<Object> values) {
  int index = 0;
  const FieldInfo& info = Info(*this, name, &index);
  assert(info.kind == FieldKind::kStruct && info.is_array);
#ifndef NDEBUG
  for (const Object& value : values) {
    assert(value.is_null() || IsSubtypeOf(value.type, info.ref));
  }
#endif
  (void)info;
  fields[index].objects = std::move(values);
}

bool operator==(const Value& a, const Value& b) {
  if (a.integers != b.integers || a.strings != b.strings || a.objects != b.objects ||
      a.real32s.size() != b.real32s.size() || a.real64s.size() != b.real64s.size()) {
    return false;
  }
  return (a.real32s.empty() ||
          std::memcmp(a.real32s.data(), b.real32s.data(), a.real32s.size() * sizeof(float)) == 0) &&
         (a.real64s.empty() ||
          std::memcmp(a.real64s.data(), b.real64s.data(), a.real64s.size() * sizeof(double)) == 0);
}

bool operator!=(const Value& a, const Value& b) { return !(a == b); }

bool operator==(const Object& a, const Object& b) {
  return a.type == b.type && a.fields == b.fields;
}

bool operator!=(const Object& a, const Object& b) { return !(a == b); }

std::ostream& operator<<(std::ostream& os, const Object& object) {
  if (object.is_null()) return os << "null";
  if (FindStruct(object.type) == nullptr || object.fields.size() != AllFields(object.type).size()) {
    return os << "<malformed object of type " << object.type << ">";
  }
  os << object.TypeName() << "{";
  const std::vector<const FieldInfo*>& infos = AllFields(object.type);
  for (size_t i = 0; i < infos.size(); ++i) {
    const FieldInfo& info = *infos[i];
    const Value& value = object.fields[i];
    if (i > 0) os << ", ";
    os << info.name << ": ";
    const size_t count = ElementCount(value, info.kind);
    if (info.is_array) os << "[";
    for (size_t j = 0; j < count; ++j) {
      if (j > 0) os << ", ";
      PrintElement(os, value, info, j);
    }
    if (info.is_array) os << "]";
  }
  return os << "}";
}

}  // namespace lmcp
}  // namespace mtmr
