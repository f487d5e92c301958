// Typed views of the CMASI messages the OpenAMASE bridge reads and writes.
// Each converts exactly to and from the generic Object (object.h):
// FromObject(ToObject(x)) == x, and for any decoded object o of the type,
// ToObject(FromObject(o)) == o bit for bit.  Polymorphic lists whose elements
// are usually subtypes (payload configurations and states, vehicle actions)
// stay generic Objects; LoiterAction has a typed view of its own.
//
//   MissionCommand command;
//   command.command_id = 77;
//   command.vehicle_id = 1;
//   command.status = CommandStatusType::kApproved;
//   Waypoint waypoint;  // ... latitude, longitude, altitude, number ...
//   command.waypoint_list.push_back(waypoint);
//   command.first_waypoint = 1;
//   std::string frame = EncodeFrame(MakeMessage(ToObject(command)));
#ifndef MTMR_LMCP_CMASI_H_
#define MTMR_LMCP_CMASI_H_

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "lmcp/object.h"
#include "lmcp/schema.h"

namespace mtmr {
namespace lmcp {

// Enums, with the series' values.  Being int32-based, a variable may also
// hold a value the series does not name (kept when re-encoding).
enum class AltitudeType : int32_t { kAgl = 0, kMsl = 1 };
enum class NavigationMode : int32_t {
  kWaypoint = 0,
  kLoiter = 1,
  kFlightDirector = 2,
  kTargetTrack = 3,
  kFollowLeader = 4,
  kLostComm = 5,
};
enum class SimulationStatusType : int32_t {
  kStopped = 0,
  kRunning = 1,
  kPaused = 2,
  kReset = 3,
};
enum class SpeedType : int32_t { kAirspeed = 0, kGroundspeed = 1 };
enum class TurnType : int32_t { kTurnShort = 0, kFlyOver = 1 };
enum class CommandStatusType : int32_t {
  kPending = 0,
  kApproved = 1,
  kInProcess = 2,
  kExecuted = 3,
  kCancelled = 4,
};
enum class LoiterType : int32_t {
  kVehicleDefault = 0,
  kCircular = 1,
  kRacetrack = 2,
  kFigureEight = 3,
  kHover = 4,
};
enum class LoiterDirection : int32_t {
  kVehicleDefault = 0,
  kCounterClockwise = 1,
  kClockwise = 2,
};

struct KeyValuePair {
  static constexpr uint32_t kType = kKeyValuePairType;
  std::string key;
  std::string value;
};

struct Location3D {
  static constexpr uint32_t kType = kLocation3DType;
  double latitude = 0.0;   // Degrees.
  double longitude = 0.0;  // Degrees.
  float altitude = 0.0f;   // Metres.
  AltitudeType altitude_type = AltitudeType::kMsl;
};

struct FlightProfile {
  static constexpr uint32_t kType = kFlightProfileType;
  std::string name;
  float airspeed = 0.0f;        // m/s
  float pitch_angle = 0.0f;     // degrees
  float vertical_speed = 0.0f;  // m/s
  float max_bank_angle = 0.0f;  // degrees
  float energy_rate = 0.0f;     // %/s
};

struct EntityConfiguration {
  static constexpr uint32_t kType = kEntityConfigurationType;
  int64_t id = 0;
  std::string affiliation = "Unknown";
  std::string entity_type;
  std::string label;
  float nominal_speed = 0.0f;     // m/s
  float nominal_altitude = 0.0f;  // m
  AltitudeType nominal_altitude_type = AltitudeType::kAgl;
  std::vector<Object> payload_configuration_list;  // PayloadConfiguration or subtypes.
  std::vector<KeyValuePair> info;
};

struct AirVehicleConfiguration : EntityConfiguration {
  static constexpr uint32_t kType = kAirVehicleConfigurationType;
  float minimum_speed = 0.0f;  // m/s
  float maximum_speed = 0.0f;  // m/s
  std::optional<FlightProfile> nominal_flight_profile;
  std::vector<FlightProfile> alternate_flight_profiles;
  std::vector<LoiterType> available_loiter_types;
  std::vector<TurnType> available_turn_types;
  float minimum_altitude = 0.0f;  // m
  AltitudeType min_altitude_type = AltitudeType::kAgl;
  float maximum_altitude = 1000000.0f;  // m
  AltitudeType max_altitude_type = AltitudeType::kMsl;
};

struct EntityState {
  static constexpr uint32_t kType = kEntityStateType;
  int64_t id = 0;
  float u = 0.0f, v = 0.0f, w = 0.0f;               // Body velocities, m/s.
  float udot = 0.0f, vdot = 0.0f, wdot = 0.0f;      // m/s^2
  float heading = 0.0f, pitch = 0.0f, roll = 0.0f;  // degrees
  float p = 0.0f, q = 0.0f, r = 0.0f;               // degrees/s
  float course = 0.0f;                              // degrees
  float groundspeed = 0.0f;                         // m/s
  std::optional<Location3D> location;
  float energy_available = 0.0f;           // %
  float actual_energy_rate = 0.0f;         // %/s
  std::vector<Object> payload_state_list;  // PayloadState or subtypes.
  int64_t current_waypoint = 0;
  int64_t current_command = 0;
  NavigationMode mode = NavigationMode::kWaypoint;
  std::vector<int64_t> associated_tasks;
  int64_t time = 0;  // ms
  std::vector<KeyValuePair> info;
};

struct AirVehicleState : EntityState {
  static constexpr uint32_t kType = kAirVehicleStateType;
  float airspeed = 0.0f;        // m/s
  float vertical_speed = 0.0f;  // m/s
  float wind_speed = 0.0f;      // m/s
  float wind_direction = 0.0f;  // degrees
};

struct LoiterAction {
  static constexpr uint32_t kType = kLoiterActionType;
  std::vector<int64_t> associated_task_list;  // From VehicleAction.
  LoiterType loiter_type = LoiterType::kVehicleDefault;
  float radius = 0.0f;  // m
  float axis = 0.0f;    // degrees
  float length = 0.0f;  // m
  LoiterDirection direction = LoiterDirection::kVehicleDefault;
  int64_t duration = 0;   // ms
  float airspeed = 0.0f;  // m/s
  std::optional<Location3D> location;
};

struct Waypoint : Location3D {
  static constexpr uint32_t kType = kWaypointType;
  int64_t number = 0;
  int64_t next_waypoint = 0;
  float speed = 0.0f;  // m/s
  SpeedType speed_type = SpeedType::kAirspeed;
  float climb_rate = 0.0f;  // m/s
  TurnType turn_type = TurnType::kTurnShort;
  std::vector<Object> vehicle_action_list;  // VehicleAction or subtypes.
  int64_t contingency_waypoint_a = 0;
  int64_t contingency_waypoint_b = 0;
  std::vector<int64_t> associated_tasks;
};

struct VehicleActionCommand {
  static constexpr uint32_t kType = kVehicleActionCommandType;
  int64_t command_id = 0;
  int64_t vehicle_id = 0;
  std::vector<Object> vehicle_action_list;  // VehicleAction or subtypes.
  CommandStatusType status = CommandStatusType::kPending;
};

struct MissionCommand : VehicleActionCommand {
  static constexpr uint32_t kType = kMissionCommandType;
  std::vector<Waypoint> waypoint_list;
  int64_t first_waypoint = 0;
};

struct SessionStatus {
  static constexpr uint32_t kType = kSessionStatusType;
  SimulationStatusType state = SimulationStatusType::kStopped;
  int64_t start_time = 0;     // ms
  int64_t scenario_time = 0;  // ms
  float real_time_multiple = 0.0f;
  std::vector<KeyValuePair> parameters;
};

// Conversions, comparison (exact, as objects) and printing.  FromObject accepts an object of
// exactly the struct's type (nested typed fields likewise) and otherwise returns false with *error
// naming the field and the types.
Object ToObject(const KeyValuePair& value);
bool FromObject(const Object& object, KeyValuePair* value, std::string* error);
bool operator==(const KeyValuePair& a, const KeyValuePair& b);
inline bool operator!=(const KeyValuePair& a, const KeyValuePair& b) { return !(a == b); }
std::ostream& operator<<(std::ostream& os, const KeyValuePair& value);

Object ToObject(const Location3D& value);
bool FromObject(const Object& object, Location3D* value, std::string* error);
bool operator==(const Location3D& a, const Location3D& b);
inline bool operator!=(const Location3D& a, const Location3D& b) { return !(a == b); }
std::ostream& operator<<(std::ostream& os, const Location3D& value);

Object ToObject(const FlightProfile& value);
bool FromObject(const Object& object, FlightProfile* value, std::string* error);
bool operator==(const FlightProfile& a, const FlightProfile& b);
inline bool operator!=(const FlightProfile& a, const FlightProfile& b) { return !(a == b); }
std::ostream& operator<<(std::ostream& os, const FlightProfile& value);

Object ToObject(const EntityConfiguration& value);
bool FromObject(const Object& object, EntityConfiguration* value, std::string* error);
bool operator==(const EntityConfiguration& a, const EntityConfiguration& b);
inline bool operator!=(const EntityConfiguration& a, const EntityConfiguration& b) {
  return !(a == b);
}
std::ostream& operator<<(std::ostream& os, const EntityConfiguration& value);

Object ToObject(const AirVehicleConfiguration& value);
bool FromObject(const Object& object, AirVehicleConfiguration* value, std::string* error);
bool operator==(const AirVehicleConfiguration& a, const AirVehicleConfiguration& b);
inline bool operator!=(const AirVehicleConfiguration& a, const AirVehicleConfiguration& b) {
  return !(a == b);
}
std::ostream& operator<<(std::ostream& os, const AirVehicleConfiguration& value);

Object ToObject(const EntityState& value);
bool FromObject(const Object& object, EntityState* value, std::string* error);
bool operator==(const EntityState& a, const EntityState& b);
inline bool operator!=(const EntityState& a, const EntityState& b) { return !(a == b); }
std::ostream& operator<<(std::ostream& os, const EntityState& value);

Object ToObject(const AirVehicleState& value);
bool FromObject(const Object& object, AirVehicleState* value, std::string* error);
bool operator==(const AirVehicleState& a, const AirVehicleState& b);
inline bool operator!=(const AirVehicleState& a, const AirVehicleState& b) { return !(a == b); }
std::ostream& operator<<(std::ostream& os, const AirVehicleState& value);

Object ToObject(const LoiterAction& value);
bool FromObject(const Object& object, LoiterAction* value, std::string* error);
bool operator==(const LoiterAction& a, const LoiterAction& b);
inline bool operator!=(const LoiterAction& a, const LoiterAction& b) { return !(a == b); }
std::ostream& operator<<(std::ostream& os, const LoiterAction& value);

Object ToObject(const Waypoint& value);
bool FromObject(const Object& object, Waypoint* value, std::string* error);
bool operator==(const Waypoint& a, const Waypoint& b);
inline bool operator!=(const Waypoint& a, const Waypoint& b) { return !(a == b); }
std::ostream& operator<<(std::ostream& os, const Waypoint& value);

Object ToObject(const VehicleActionCommand& value);
bool FromObject(const Object& object, VehicleActionCommand* value, std::string* error);
bool operator==(const VehicleActionCommand& a, const VehicleActionCommand& b);
inline bool operator!=(const VehicleActionCommand& a, const VehicleActionCommand& b) {
  return !(a == b);
}
std::ostream& operator<<(std::ostream& os, const VehicleActionCommand& value);

Object ToObject(const MissionCommand& value);
bool FromObject(const Object& object, MissionCommand* value, std::string* error);
bool operator==(const MissionCommand& a, const MissionCommand& b);
inline bool operator!=(const MissionCommand& a, const MissionCommand& b) { return !(a == b); }
std::ostream& operator<<(std::ostream& os, const MissionCommand& value);

Object ToObject(const SessionStatus& value);
bool FromObject(const Object& object, SessionStatus* value, std::string* error);
bool operator==(const SessionStatus& a, const SessionStatus& b);
inline bool operator!=(const SessionStatus& a, const SessionStatus& b) { return !(a == b); }
std::ostream& operator<<(std::ostream& os, const SessionStatus& value);

// The typed value of `object` when it has exactly type T, else nullopt.
template <typename T>
std::optional<T> As(const Object& object) {
  if (object.type != T::kType) return std::nullopt;
  T value;
  std::string error;
  if (!FromObject(object, &value, &error)) return std::nullopt;
  return value;
}

}  // namespace lmcp
}  // namespace mtmr

#endif  // MTMR_LMCP_CMASI_H_
