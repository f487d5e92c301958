#include "lmcp/codec.h"

#include <cassert>
#include <cstring>
#include <utility>
#include <vector>

namespace mtmr {
namespace lmcp {
namespace {

constexpr int kMaxDepth = 32;  // Nesting of objects accepted when decoding.
constexpr std::string_view kControlString = "LMCP";

void PutUnsigned(uint64_t value, int bytes, std::string* out) {
  for (int i = bytes - 1; i >= 0; --i) {
    out->push_back(static_cast<char>((value >> (8 * i)) & 0xff));
  }
}

void PutReal32(float value, std::string* out) {
  uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof(bits));
  PutUnsigned(bits, 4, out);
}

void PutReal64(double value, std::string* out) {
  uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof(bits));
  PutUnsigned(bits, 8, out);
}

void PutString(const std::string& value, std::string* out) {
  assert(value.size() <= 65535);
  PutUnsigned(value.size(), 2, out);
  out->append(value);
}

int PrimitiveSize(FieldKind kind) {
  switch (kind) {
    case FieldKind::kBool:
    case FieldKind::kByte:
    case FieldKind::kChar:
      return 1;
    case FieldKind::kInt16:
    case FieldKind::kUInt16:
      return 2;
    case FieldKind::kInt32:
    case FieldKind::kUInt32:
    case FieldKind::kEnum:
    case FieldKind::kReal32:
      return 4;
    case FieldKind::kInt64:
    case FieldKind::kReal64:
      return 8;
    default:
      return 0;
  }
}

// Appends element `i` of a field's value.
void PutElement(const FieldInfo& field, const Value& value, size_t i, std::string* out) {
  switch (field.kind) {
    case FieldKind::kReal32:
      PutReal32(value.real32s[i], out);
      return;
    case FieldKind::kReal64:
      PutReal64(value.real64s[i], out);
      return;
    case FieldKind::kString:
      PutString(value.strings[i], out);
      return;
    case FieldKind::kStruct:
      AppendObject(value.objects[i], out);
      return;
    default:
      PutUnsigned(static_cast<uint64_t>(value.integers[i]), PrimitiveSize(field.kind), out);
      return;
  }
}


void AppendFields(const Object& object, std::string* out) {
  const std::vector<const FieldInfo*>& infos = AllFields(object.type);
  for (size_t i = 0; i < infos.size(); ++i) {
    const FieldInfo& field = *infos[i];
    const Value& value = object.fields[i];
    const size_t count = ElementCount(value, field.kind);
    if (field.is_array) PutUnsigned(count, 2, out);
    for (size_t j = 0; j < count; ++j) PutElement(field, value, j, out);
  }
}

// Reads big-endian values from a byte range, remembering the first error.
class Reader {
 public:
  Reader(std::string_view bytes, size_t offset) : bytes_(bytes), offset_(offset) {}

  size_t offset() const { return offset_; }
  size_t remaining() const { return bytes_.size() - offset_; }
  const std::string& error() const { return error_; }
  bool failed() const { return !error_.empty(); }

  bool Fail(size_t at, const std::string& message) {
    if (error_.empty()) error_ = "byte " + std::to_string(at) + ": " + message;
    return false;
  }

  bool Unsigned(int bytes, const std::string& what, uint64_t* value) {
    if (remaining() < static_cast<size_t>(bytes)) {
      return Fail(offset_, "truncated: " + what + " needs " + std::to_string(bytes) + " bytes, " +
                               std::to_string(remaining()) + " left");
    }
    uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) {
      v = (v << 8) | static_cast<unsigned char>(bytes_[offset_ + i]);
    }
    offset_ += bytes;
    *value = v;
    return true;
  }

  bool String(const std::string& what, std::string* value) {
    uint64_t length = 0;
    if (!Unsigned(2, "the length of " + what, &length)) return false;
    if (remaining() < length) {
      return Fail(offset_, "truncated: " + what + " has " + std::to_string(length) +
                               " characters, " + std::to_string(remaining()) + " bytes left");
    }
    value->assign(bytes_.substr(offset_, length));
    offset_ += length;
    return true;
  }

  bool ReadObject(Object* object, uint32_t declared, int depth, const std::string& what);

 private:
  bool Element(const FieldInfo& field, const std::string& what, Value* value, int depth);

  std::string_view bytes_;
  size_t offset_;
  std::string error_;
};

std::string SeriesText(uint64_t series) {
  std::string text;
  for (int i = 7; i >= 0; --i) {
    const unsigned char c = (series >> (8 * i)) & 0xff;
    if (c == 0) continue;
    text.push_back(c >= 32 && c < 127 ? static_cast<char>(c) : '?');
  }
  return text;
}

bool Reader::ReadObject(Object* object, uint32_t declared, int depth, const std::string& what) {
  const size_t start = offset_;
  uint64_t flag = 0;
  if (!Unsigned(1, "the null flag of " + what, &flag)) return false;
  if (flag == 0) {
    *object = Object();
    return true;
  }
  if (flag != 1) {
    return Fail(start,
                "bad null flag " + std::to_string(flag) + " for " + what + " (expected 0 or 1)");
  }
  if (depth > kMaxDepth) {
    return Fail(start, "objects nested deeper than " + std::to_string(kMaxDepth) + " levels");
  }
  uint64_t series = 0, type = 0, version = 0;
  const size_t series_at = offset_;
  if (!Unsigned(8, "the series name of " + what, &series)) return false;
  if (series != static_cast<uint64_t>(kCmasiSeriesId)) {
    return Fail(series_at, "unknown series \"" + SeriesText(series) + "\" for " + what +
                               " (only CMASI is known)");
  }
  const size_t type_at = offset_;
  if (!Unsigned(4, "the type number of " + what, &type)) return false;
  const StructInfo* info = FindStruct(static_cast<uint32_t>(type));
  if (info == nullptr) {
    return Fail(type_at, "unknown CMASI type " + std::to_string(type) + " for " + what);
  }
  if (declared != 0 && !IsSubtypeOf(static_cast<uint32_t>(type), declared)) {
    return Fail(type_at, what + " is a " + info->name + ", not a " + FindStruct(declared)->name +
                             " or subtype");
  }
  const size_t version_at = offset_;
  if (!Unsigned(2, "the series version of " + what, &version)) return false;
  if (version != kCmasiVersion) {
    return Fail(version_at, "CMASI version " + std::to_string(version) + " for " + what +
                                " (only version " + std::to_string(kCmasiVersion) + " is known)");
  }
  Object result;
  result.type = static_cast<uint32_t>(type);
  const std::vector<const FieldInfo*>& infos = AllFields(result.type);
  result.fields.resize(infos.size());
  for (size_t i = 0; i < infos.size(); ++i) {
    const FieldInfo& field = *infos[i];
    const std::string field_name = std::string(info->name) + "." + field.name;
    Value& value = result.fields[i];
    if (field.is_array) {
      uint64_t count = 0;
      if (!Unsigned(2, "the length of " + field_name, &count)) return false;
      const size_t minimum = field.kind == FieldKind::kString   ? 2
                             : field.kind == FieldKind::kStruct ? 1
                                                                : PrimitiveSize(field.kind);
      if (count * minimum > remaining()) {
        return Fail(offset_ - 2, "truncated: " + field_name + " has " + std::to_string(count) +
                                     " elements, " + std::to_string(remaining()) + " bytes left");
      }
      for (uint64_t j = 0; j < count; ++j) {
        if (!Element(field, field_name + "[" + std::to_string(j) + "]", &value, depth)) {
          return false;
        }
      }
    } else if (!Element(field, field_name, &value, depth)) {
      return false;
    }
  }
  *object = std::move(result);
  return true;
}

bool Reader::Element(const FieldInfo& field, const std::string& what, Value* value, int depth) {
  uint64_t raw = 0;
  switch (field.kind) {
    case FieldKind::kReal32: {
      if (!Unsigned(4, what, &raw)) return false;
      const uint32_t bits = static_cast<uint32_t>(raw);
      float v = 0;
      std::memcpy(&v, &bits, sizeof(v));
      value->real32s.push_back(v);
      return true;
    }
    case FieldKind::kReal64: {
      if (!Unsigned(8, what, &raw)) return false;
      double v = 0;
      std::memcpy(&v, &raw, sizeof(v));
      value->real64s.push_back(v);
      return true;
    }
    case FieldKind::kString: {
      std::string text;
      if (!String(what, &text)) return false;
      value->strings.push_back(std::move(text));
      return true;
    }
    case FieldKind::kStruct: {
      Object child;
      if (!ReadObject(&child, static_cast<uint32_t>(field.ref), depth + 1, what)) {
        return false;
      }
      value->objects.push_back(std::move(child));
      return true;
    }
    default:
      break;
  }
  const int size = PrimitiveSize(field.kind);
  if (!Unsigned(size, what, &raw)) return false;
  int64_t v = 0;
  switch (field.kind) {
    case FieldKind::kInt16:
      v = static_cast<int16_t>(raw);
      break;
    case FieldKind::kInt32:
    case FieldKind::kEnum:
      v = static_cast<int32_t>(raw);
      break;
    case FieldKind::kInt64:
      v = static_cast<int64_t>(raw);
      break;
    default:
      v = static_cast<int64_t>(raw);
      break;  // Unsigned kinds.
  }
  value->integers.push_back(v);
  return true;
}

bool SplitAttributes(std::string_view text, Attributes* attributes) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t bar = text.find('|', start);
    parts.emplace_back(
        text.substr(start, bar == std::string_view::npos ? std::string_view::npos : bar - start));
    if (bar == std::string_view::npos) break;
    start = bar + 1;
  }
  if (parts.size() != 5) return false;
  attributes->content_type = parts[0];
  attributes->descriptor = parts[1];
  attributes->source_group = parts[2];
  attributes->source_entity_id = parts[3];
  attributes->source_service_id = parts[4];
  return true;
}

}  // namespace

Message MakeMessage(Object object) {
  assert(!object.is_null());
  Message message;
  message.address = object.FullTypeName();
  message.attributes.descriptor = message.address;
  message.object = std::move(object);
  return message;
}

bool operator==(const Attributes& a, const Attributes& b) {
  return a.content_type == b.content_type && a.descriptor == b.descriptor &&
         a.source_group == b.source_group && a.source_entity_id == b.source_entity_id &&
         a.source_service_id == b.source_service_id;
}

bool operator==(const Message& a, const Message& b) {
  return a.address == b.address && a.attributes == b.attributes && a.object == b.object &&
         a.has_checksum == b.has_checksum;
}

bool operator!=(const Message& a, const Message& b) { return !(a == b); }

std::ostream& operator<<(std::ostream& os, const Message& message) {
  const Attributes& a = message.attributes;
  return os << "Message{address: \"" << message.address << "\", attributes: \"" << a.content_type
            << "|" << a.descriptor << "|" << a.source_group << "|" << a.source_entity_id << "|"
            << a.source_service_id << "\", checksum: " << (message.has_checksum ? "yes" : "no")
            << ", object: " << message.object << "}";
}

uint32_t ByteSum(std::string_view bytes) {
  uint32_t sum = 0;
  for (char c : bytes) sum += static_cast<unsigned char>(c);
  return sum;
}

void AppendObject(const Object& object, std::string* out) {
  if (object.is_null()) {
    out->push_back('\0');
    return;
  }
  assert(object.Validate().empty());
  out->push_back('\1');
  PutUnsigned(static_cast<uint64_t>(kCmasiSeriesId), 8, out);
  PutUnsigned(object.type, 4, out);
  PutUnsigned(kCmasiVersion, 2, out);
  AppendFields(object, out);
}

bool ReadObject(std::string_view bytes, size_t* offset, Object* object, std::string* error) {
  Reader reader(bytes, *offset);
  if (!reader.ReadObject(object, 0, 0, "the object")) {
    *error = reader.error();
    return false;
  }
  *offset = reader.offset();
  return true;
}

std::string EncodeLmcpMessage(const Object& root, bool with_checksum) {
  assert(!root.is_null());
  std::string object;
  AppendObject(root, &object);
  std::string out(kControlString);
  PutUnsigned(object.size(), 4, &out);
  out += object;
  PutUnsigned(with_checksum ? ByteSum(out) : 0, 4, &out);
  return out;
}

bool DecodeLmcpMessage(std::string_view bytes, Object* root, bool* has_checksum,
                       std::string* error) {
  if (bytes.size() < 12) {
    *error =
        "truncated LMCP message: " + std::to_string(bytes.size()) + " bytes, at least 12 needed";
    return false;
  }
  if (bytes.substr(0, 4) != kControlString) {
    *error = "byte 0: the LMCP message does not start with \"LMCP\"";
    return false;
  }
  Reader header(bytes, 4);
  uint64_t size = 0;
  header.Unsigned(4, "the object size", &size);
  if (size + 12 != bytes.size()) {
    *error = "byte 4: the LMCP header says the object has " + std::to_string(size) +
             " bytes, the message has room for " + std::to_string(bytes.size() - 12);
    return false;
  }
  const std::string_view object_bytes = bytes.substr(0, 8 + size);
  Reader reader(object_bytes, 8);
  Object object;
  if (!reader.ReadObject(&object, 0, 0, "the root object")) {
    *error = reader.error();
    return false;
  }
  if (object.is_null()) {
    *error = "byte 8: the root object is null";
    return false;
  }
  if (reader.offset() != object_bytes.size()) {
    *error = "byte " + std::to_string(reader.offset()) + ": " +
             std::to_string(object_bytes.size() - reader.offset()) + " bytes after the " +
             object.TypeName() + " object";
    return false;
  }
  Reader trailer(bytes, 8 + size);
  uint64_t checksum = 0;
  trailer.Unsigned(4, "the checksum", &checksum);
  if (checksum != 0 && checksum != ByteSum(object_bytes)) {
    *error = "byte " + std::to_string(8 + size) + ": LMCP checksum " + std::to_string(checksum) +
             " does not match the bytes' sum " + std::to_string(ByteSum(object_bytes));
    return false;
  }
  if (has_checksum != nullptr) *has_checksum = checksum != 0;
  *root = std::move(object);
  return true;
}

std::string EncodeFrameBody(const Message& message) {
  assert(message.address.find('$') == std::string::npos);
  const Attributes& a = message.attributes;
  std::string body = message.address;
  body += '$';
  body += a.content_type + "|" + a.descriptor + "|" + a.source_group + "|" + a.source_entity_id +
          "|" + a.source_service_id;
  body += '$';
  body += EncodeLmcpMessage(message.object, message.has_checksum);
  return body;
}

bool DecodeFrameBody(std::string_view body, Message* message, std::string* error) {
  const size_t first = body.find('$');
  const size_t second = first == std::string_view::npos ? first : body.find('$', first + 1);
  if (second == std::string_view::npos) {
    *error = "the frame body has no \"ADDRESS$ATTRIBUTES$\" prefix";
    return false;
  }
  Message result;
  result.address = std::string(body.substr(0, first));
  const std::string_view attributes = body.substr(first + 1, second - first - 1);
  if (!SplitAttributes(attributes, &result.attributes)) {
    *error =
        "frame attributes \"" + std::string(attributes) + "\" are not five '|'-separated fields";
    return false;
  }
  if (result.attributes.content_type != "lmcp") {
    *error = "content type \"" + result.attributes.content_type + "\" is not lmcp";
    return false;
  }
  std::string lmcp_error;
  if (!DecodeLmcpMessage(body.substr(second + 1), &result.object, &result.has_checksum,
                         &lmcp_error)) {
    *error = "in the LMCP message of " + result.address + ": " + lmcp_error;
    return false;
  }
  *message = std::move(result);
  return true;
}

std::string EncodeFrame(const Message& message) {
  const std::string body = EncodeFrameBody(message);
  std::string frame(kFrameStart);
  frame += std::to_string(body.size());
  frame += kSizeEnd;
  frame += body;
  frame += kBodyEnd;
  frame += std::to_string(ByteSum(body));
  frame += kFrameEnd;
  return frame;
}

}  // namespace lmcp
}  // namespace mtmr
