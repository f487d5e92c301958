#include "lmcp/cmasi.h"

#include <cassert>
#include <utility>

namespace mtmr {
namespace lmcp {
namespace {

// Writes typed fields into an Object made with the type's defaults.
class Writer {
 public:
  explicit Writer(Object* object) : object_(object) {}

  void Int(const char* name, int64_t value) { object_->SetInt(name, value); }
  template <typename E>
  void Enum(const char* name, E value) {
    object_->SetInt(name, static_cast<int32_t>(value));
  }
  void Real32(const char* name, float value) { object_->Field(name).real32s.assign(1, value); }
  void Real64(const char* name, double value) { object_->Field(name).real64s.assign(1, value); }
  void String(const char* name, const std::string& value) { object_->SetString(name, value); }
  void Ints(const char* name, const std::vector<int64_t>& values) {
    object_->SetInts(name, values);
  }
  template <typename E>
  void Enums(const char* name, const std::vector<E>& values) {
    std::vector<int64_t> ints;
    for (E value : values) ints.push_back(static_cast<int32_t>(value));
    object_->SetInts(name, std::move(ints));
  }
  void Objects(const char* name, const std::vector<Object>& values) {
    object_->SetObjects(name, values);
  }
  template <typename T>
  void Typed(const char* name, const std::optional<T>& value) {
    object_->SetObject(name, value ? ToObject(*value) : Object());
  }
  template <typename T>
  void TypedList(const char* name, const std::vector<T>& values) {
    std::vector<Object> objects;
    for (const T& value : values) objects.push_back(ToObject(value));
    object_->SetObjects(name, std::move(objects));
  }

 private:
  Object* object_;
};

// Reads typed fields from an Object, failing on a nested type mismatch.
class Reader {
 public:
  Reader(const Object& object, std::string* error) : object_(object), error_(error) {}

  bool CheckType(uint32_t type) {
    if (object_.type == type) return true;
    return Fail("", type, object_);
  }
  bool ok() const { return ok_; }

  void Int(const char* name, int64_t& value) { value = object_.GetInt(name); }
  template <typename E>
  void Enum(const char* name, E& value) {
    value = static_cast<E>(static_cast<int32_t>(object_.GetInt(name)));
  }
  void Real32(const char* name, float& value) { value = object_.Field(name).real32s.at(0); }
  void Real64(const char* name, double& value) { value = object_.Field(name).real64s.at(0); }
  void String(const char* name, std::string& value) { value = object_.GetString(name); }
  void Ints(const char* name, std::vector<int64_t>& values) { values = object_.GetInts(name); }
  template <typename E>
  void Enums(const char* name, std::vector<E>& values) {
    values.clear();
    for (int64_t v : object_.GetInts(name)) {
      values.push_back(static_cast<E>(static_cast<int32_t>(v)));
    }
  }
  void Objects(const char* name, std::vector<Object>& values) { values = object_.GetObjects(name); }
  template <typename T>
  void Typed(const char* name, std::optional<T>& value) {
    value.reset();
    const Object& child = object_.GetObject(name);
    if (child.is_null() || !ok_) return;
    T typed;
    if (child.type != T::kType) {
      Fail(name, T::kType, child);
      return;
    }
    std::string error;
    if (!FromObject(child, &typed, &error)) {
      Fail(name, error);
      return;
    }
    value = std::move(typed);
  }
  template <typename T>
  void TypedList(const char* name, std::vector<T>& values) {
    values.clear();
    const std::vector<Object>& children = object_.GetObjects(name);
    for (size_t i = 0; i < children.size() && ok_; ++i) {
      const std::string where = std::string(name) + "[" + std::to_string(i) + "]";
      if (children[i].type != T::kType) {
        Fail(where, T::kType, children[i]);
        return;
      }
      T typed;
      std::string error;
      if (!FromObject(children[i], &typed, &error)) {
        Fail(where, error);
        return;
      }
      values.push_back(std::move(typed));
    }
  }

 private:
  bool Fail(const std::string& field, uint32_t expected, const Object& got) {
    return Fail(field,
                std::string("expected a ") + FindStruct(expected)->name + ", got " +
                    (got.is_null() ? std::string("null") : std::string("a ") + got.TypeName()));
  }
  bool Fail(const std::string& field, const std::string& message) {
    if (ok_) {
      *error_ =
          field.empty() ? message : std::string(object_.TypeName()) + "." + field + ": " + message;
    }
    ok_ = false;
    return false;
  }

  const Object& object_;
  std::string* error_;
  bool ok_ = true;
};

// The fields of each struct (own fields only), for either direction; T is
// the struct or a struct derived from it, const when writing.
template <typename IO, typename T>
void KeyValuePairFields(IO& io, T& x) {
  io.String("Key", x.key);
  io.String("Value", x.value);
}

template <typename IO, typename T>
void Location3DFields(IO& io, T& x) {
  io.Real64("Latitude", x.latitude);
  io.Real64("Longitude", x.longitude);
  io.Real32("Altitude", x.altitude);
  io.Enum("AltitudeType", x.altitude_type);
}

template <typename IO, typename T>
void FlightProfileFields(IO& io, T& x) {
  io.String("Name", x.name);
  io.Real32("Airspeed", x.airspeed);
  io.Real32("PitchAngle", x.pitch_angle);
  io.Real32("VerticalSpeed", x.vertical_speed);
  io.Real32("MaxBankAngle", x.max_bank_angle);
  io.Real32("EnergyRate", x.energy_rate);
}

template <typename IO, typename T>
void EntityConfigurationFields(IO& io, T& x) {
  io.Int("ID", x.id);
  io.String("Affiliation", x.affiliation);
  io.String("EntityType", x.entity_type);
  io.String("Label", x.label);
  io.Real32("NominalSpeed", x.nominal_speed);
  io.Real32("NominalAltitude", x.nominal_altitude);
  io.Enum("NominalAltitudeType", x.nominal_altitude_type);
  io.Objects("PayloadConfigurationList", x.payload_configuration_list);
  io.TypedList("Info", x.info);
}

template <typename IO, typename T>
void AirVehicleConfigurationFields(IO& io, T& x) {
  io.Real32("MinimumSpeed", x.minimum_speed);
  io.Real32("MaximumSpeed", x.maximum_speed);
  io.Typed("NominalFlightProfile", x.nominal_flight_profile);
  io.TypedList("AlternateFlightProfiles", x.alternate_flight_profiles);
  io.Enums("AvailableLoiterTypes", x.available_loiter_types);
  io.Enums("AvailableTurnTypes", x.available_turn_types);
  io.Real32("MinimumAltitude", x.minimum_altitude);
  io.Enum("MinAltitudeType", x.min_altitude_type);
  io.Real32("MaximumAltitude", x.maximum_altitude);
  io.Enum("MaxAltitudeType", x.max_altitude_type);
}

template <typename IO, typename T>
void EntityStateFields(IO& io, T& x) {
  io.Int("ID", x.id);
  io.Real32("u", x.u);
  io.Real32("v", x.v);
  io.Real32("w", x.w);
  io.Real32("udot", x.udot);
  io.Real32("vdot", x.vdot);
  io.Real32("wdot", x.wdot);
  io.Real32("Heading", x.heading);
  io.Real32("Pitch", x.pitch);
  io.Real32("Roll", x.roll);
  io.Real32("p", x.p);
  io.Real32("q", x.q);
  io.Real32("r", x.r);
  io.Real32("Course", x.course);
  io.Real32("Groundspeed", x.groundspeed);
  io.Typed("Location", x.location);
  io.Real32("EnergyAvailable", x.energy_available);
  io.Real32("ActualEnergyRate", x.actual_energy_rate);
  io.Objects("PayloadStateList", x.payload_state_list);
  io.Int("CurrentWaypoint", x.current_waypoint);
  io.Int("CurrentCommand", x.current_command);
  io.Enum("Mode", x.mode);
  io.Ints("AssociatedTasks", x.associated_tasks);
  io.Int("Time", x.time);
  io.TypedList("Info", x.info);
}

template <typename IO, typename T>
void AirVehicleStateFields(IO& io, T& x) {
  io.Real32("Airspeed", x.airspeed);
  io.Real32("VerticalSpeed", x.vertical_speed);
  io.Real32("WindSpeed", x.wind_speed);
  io.Real32("WindDirection", x.wind_direction);
}

template <typename IO, typename T>
void LoiterActionFields(IO& io, T& x) {
  io.Ints("AssociatedTaskList", x.associated_task_list);
  io.Enum("LoiterType", x.loiter_type);
  io.Real32("Radius", x.radius);
  io.Real32("Axis", x.axis);
  io.Real32("Length", x.length);
  io.Enum("Direction", x.direction);
  io.Int("Duration", x.duration);
  io.Real32("Airspeed", x.airspeed);
  io.Typed("Location", x.location);
}

template <typename IO, typename T>
void WaypointFields(IO& io, T& x) {
  io.Int("Number", x.number);
  io.Int("NextWaypoint", x.next_waypoint);
  io.Real32("Speed", x.speed);
  io.Enum("SpeedType", x.speed_type);
  io.Real32("ClimbRate", x.climb_rate);
  io.Enum("TurnType", x.turn_type);
  io.Objects("VehicleActionList", x.vehicle_action_list);
  io.Int("ContingencyWaypointA", x.contingency_waypoint_a);
  io.Int("ContingencyWaypointB", x.contingency_waypoint_b);
  io.Ints("AssociatedTasks", x.associated_tasks);
}

template <typename IO, typename T>
void VehicleActionCommandFields(IO& io, T& x) {
  io.Int("CommandID", x.command_id);
  io.Int("VehicleID", x.vehicle_id);
  io.Objects("VehicleActionList", x.vehicle_action_list);
  io.Enum("Status", x.status);
}

template <typename IO, typename T>
void MissionCommandFields(IO& io, T& x) {
  io.TypedList("WaypointList", x.waypoint_list);
  io.Int("FirstWaypoint", x.first_waypoint);
}

template <typename IO, typename T>
void SessionStatusFields(IO& io, T& x) {
  io.Enum("State", x.state);
  io.Int("StartTime", x.start_time);
  io.Int("ScenarioTime", x.scenario_time);
  io.Real32("RealTimeMultiple", x.real_time_multiple);
  io.TypedList("Parameters", x.parameters);
}

}  // namespace

// Defines the conversions, comparison and printing of T from its parts.
#define MTMR_LMCP_DEFINE(T, ...)                                                 \
  Object ToObject(const T& value) {                                              \
    Object object = Object::Make(T::kType);                                      \
    Writer io(&object);                                                          \
    auto parts = [&io](const T& x) { __VA_ARGS__; };                             \
    parts(value);                                                                \
    return object;                                                               \
  }                                                                              \
  bool FromObject(const Object& object, T* value, std::string* error) {          \
    Reader io(object, error);                                                    \
    if (!io.CheckType(T::kType)) return false;                                   \
    T result;                                                                    \
    auto parts = [&io](T& x) { __VA_ARGS__; };                                   \
    parts(result);                                                               \
    if (!io.ok()) return false;                                                  \
    *value = std::move(result);                                                  \
    return true;                                                                 \
  }                                                                              \
  bool operator==(const T& a, const T& b) { return ToObject(a) == ToObject(b); } \
  std::ostream& operator<<(std::ostream& os, const T& value) { return os << ToObject(value); }

MTMR_LMCP_DEFINE(KeyValuePair, KeyValuePairFields(io, x))
MTMR_LMCP_DEFINE(Location3D, Location3DFields(io, x))
MTMR_LMCP_DEFINE(FlightProfile, FlightProfileFields(io, x))
MTMR_LMCP_DEFINE(EntityConfiguration, EntityConfigurationFields(io, x))
MTMR_LMCP_DEFINE(AirVehicleConfiguration, EntityConfigurationFields(io, x);
                 AirVehicleConfigurationFields(io, x))
MTMR_LMCP_DEFINE(EntityState, EntityStateFields(io, x))
MTMR_LMCP_DEFINE(AirVehicleState, EntityStateFields(io, x); AirVehicleStateFields(io, x))
MTMR_LMCP_DEFINE(LoiterAction, LoiterActionFields(io, x))
MTMR_LMCP_DEFINE(Waypoint, Location3DFields(io, x); WaypointFields(io, x))
MTMR_LMCP_DEFINE(VehicleActionCommand, VehicleActionCommandFields(io, x))
MTMR_LMCP_DEFINE(MissionCommand, VehicleActionCommandFields(io, x); MissionCommandFields(io, x))
MTMR_LMCP_DEFINE(SessionStatus, SessionStatusFields(io, x))

#undef MTMR_LMCP_DEFINE

}  // namespace lmcp
}  // namespace mtmr
