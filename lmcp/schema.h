// The layout of the CMASI series, version 3 (the one OpenAMASE speaks): its
// enums and structs, each struct's fields in declaration order.  A struct's
// type number is its position in the series' struct list, counting from 1.
//
// The tables drive the generic codec (codec.h), so every CMASI object, whatever
// its type, decodes and re-encodes to the same bytes.
#ifndef MTMR_LMCP_SCHEMA_H_
#define MTMR_LMCP_SCHEMA_H_

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace mtmr {
namespace lmcp {

// The series name "CMASI" as the 8 bytes of an object header, read as a
// big-endian int64.
constexpr int64_t kCmasiSeriesId = 0x434d415349000000;
constexpr uint16_t kCmasiVersion = 3;
constexpr char kCmasiSeriesName[] = "CMASI";
// Prefix of the full type names used as addresses: "afrl.cmasi.MissionCommand".
constexpr char kCmasiNamespace[] = "afrl.cmasi";

// Type numbers of the structs the bridge uses (the others are reachable by
// FindStruct / FindStructByName).
constexpr uint32_t kKeyValuePairType = 2;
constexpr uint32_t kLocation3DType = 3;
constexpr uint32_t kPayloadStateType = 6;
constexpr uint32_t kVehicleActionType = 7;
constexpr uint32_t kEntityConfigurationType = 11;
constexpr uint32_t kFlightProfileType = 12;
constexpr uint32_t kAirVehicleConfigurationType = 13;
constexpr uint32_t kEntityStateType = 14;
constexpr uint32_t kAirVehicleStateType = 15;
constexpr uint32_t kKeepInZoneType = 29;
constexpr uint32_t kKeepOutZoneType = 30;
constexpr uint32_t kNavigationActionType = 32;
constexpr uint32_t kLoiterActionType = 33;
constexpr uint32_t kWaypointType = 35;
constexpr uint32_t kMissionCommandType = 36;
constexpr uint32_t kPolygonType = 42;
constexpr uint32_t kSessionStatusType = 46;
constexpr uint32_t kVehicleActionCommandType = 47;

enum class FieldKind {
  kBool,
  kByte,
  kChar,
  kInt16,
  kUInt16,
  kInt32,
  kUInt32,
  kInt64,
  kReal32,
  kReal64,
  kString,
  kEnum,    // Serialised as int32.
  kStruct,  // A nullable object of the declared type or one of its subtypes.
};

// "int64", "real32", ..., for the primitive kinds; the enum or struct name for
// the others is in FieldInfo::ref.
const char* FieldKindName(FieldKind kind);

struct FieldInfo {
  const char* name;
  FieldKind kind;
  int ref;  // kEnum: index into the enum table; kStruct: type number; else -1.
  bool is_array;
  const char* default_value;  // As the series declares it; "" when none.
};

struct EnumEntry {
  const char* name;
  int32_t value;
};

struct EnumInfo {
  const char* name;
  int first_entry;
  int entry_count;
};

struct StructInfo {
  const char* name;
  uint32_t parent;  // Type number of the parent, 0 when none.
  int first_field;  // Own fields only (the parent's come first on the wire).
  int field_count;
};

// The number of structs of the series (type numbers 1..StructCount()).
uint32_t StructCount();
// nullptr when `type` is not a CMASI type number.
const StructInfo* FindStruct(uint32_t type);
// The type number, or 0 when there is no struct of that name.
uint32_t FindStructByName(std::string_view name);
// Every field of `type`, inherited ones first, in wire order.  Asserts that
// `type` exists.
const std::vector<const FieldInfo*>& AllFields(uint32_t type);
// The position of `name` among AllFields(type), or -1.
int FieldIndex(uint32_t type, std::string_view name);
// True when `type` is `base` or derives from it.
bool IsSubtypeOf(uint32_t type, uint32_t base);

int EnumCount();
const EnumInfo& Enum(int index);
const EnumEntry& EnumEntryAt(int enum_index, int entry);
// The entry's value, or nullopt when the enum has no entry of that name.
std::optional<int32_t> EnumValue(int enum_index, std::string_view name);
// The entry's name, or nullptr when the enum has no entry with that value.
const char* EnumName(int enum_index, int32_t value);

}  // namespace lmcp
}  // namespace mtmr

#endif  // MTMR_LMCP_SCHEMA_H_
