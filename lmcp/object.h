// A CMASI object in generic form: its type number and every field's value in
// wire order.  The codec (codec.h) reads and writes these, so any CMASI
// object, including subtypes in polymorphic fields, survives a decode and
// encode unchanged.  cmasi.h has typed views of the messages the bridge uses.
//
//   Object waypoint = Object::Make(kWaypointType);  // Declared defaults.
//   waypoint.SetReal("Latitude", 39.714);
//   waypoint.SetInt("Number", 1);
#ifndef MTMR_LMCP_OBJECT_H_
#define MTMR_LMCP_OBJECT_H_

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "lmcp/schema.h"

namespace mtmr {
namespace lmcp {

struct Object;

// One field's value.  Exactly one vector is used, chosen by the field's kind;
// a scalar field holds exactly one element, an array field any number (up to
// 65535, the largest length the wire can say).
struct Value {
  std::vector<int64_t> integers;  // bool, byte, char, int*, uint*, enum
  std::vector<float> real32s;
  std::vector<double> real64s;
  std::vector<std::string> strings;
  std::vector<Object> objects;  // Struct fields; an element may be null.
};

struct Object {
  uint32_t type = 0;          // CMASI type number; 0 is the null object.
  std::vector<Value> fields;  // AllFields(type) order, parents' fields first.

  bool is_null() const { return type == 0; }
  // The type's name ("AirVehicleState"), or "null".
  const char* TypeName() const;
  // "afrl.cmasi.AirVehicleState" (asserts non-null).
  std::string FullTypeName() const;

  // A non-null object of `type` with every field at its declared default:
  // numbers 0 unless declared otherwise, enums their declared entry or value 0,
  // strings empty, arrays empty, struct fields null.  Asserts `type` exists.
  static Object Make(uint32_t type);

  // Checks that the fields match the schema (count, kinds, one element per
  // scalar, array lengths, nested objects recursively).  Returns "" when the
  // object is well formed, otherwise what is wrong.
  std::string Validate() const;

  // Field access by name.  Asserts that the field exists and has a fitting
  // kind (programming errors): GetInt for integer-like kinds and enums,
  // GetReal for real32 and real64, GetString for strings, GetObject for
  // structs.  Array fields: Get*s / Set*s.
  Value& Field(std::string_view name);
  const Value& Field(std::string_view name) const;
  bool HasField(std::string_view name) const;

  int64_t GetInt(std::string_view name) const;
  double GetReal(std::string_view name) const;
  const std::string& GetString(std::string_view name) const;
  const Object& GetObject(std::string_view name) const;
  std::vector<int64_t> GetInts(std::string_view name) const;
  const std::vector<Object>& GetObjects(std::string_view name) const;

  void SetInt(std::string_view name, int64_t value);
  void SetReal(std::string_view name, double value);  // Rounds for real32.
  void SetString(std::string_view name, std::string value);
  void SetObject(std::string_view name, Object value);
  void SetInts(std::string_view name, std::vector<int64_t> values);
  void SetObjects(std::string_view name, std::vector<Object> values);
};

// The number of elements `value` holds in the vector that `kind` uses.
size_t ElementCount(const Value& value, FieldKind kind);

// Exact equality (reals compared bitwise, so NaNs with the same bits agree).
bool operator==(const Value& a, const Value& b);
bool operator!=(const Value& a, const Value& b);
bool operator==(const Object& a, const Object& b);
bool operator!=(const Object& a, const Object& b);
// "Location3D{Latitude: 39.7, Longitude: -84.1, Altitude: 500, AltitudeType: MSL}".
std::ostream& operator<<(std::ostream& os, const Object& object);

}  // namespace lmcp
}  // namespace mtmr

#endif  // MTMR_LMCP_OBJECT_H_
