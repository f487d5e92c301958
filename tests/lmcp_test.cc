// Tests of the LMCP codec, the frame reader and the TCP helper, partly against
// OpenAMASE reference data in ../shared/lmcp.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "lmcp/cmasi.h"
#include "lmcp/codec.h"
#include "lmcp/frame_reader.h"
#include "lmcp/object.h"
#include "lmcp/schema.h"
#include "lmcp/tcp.h"
#include "lmcp/xml.h"
#include "lmcp_test_util.h"
#include "mtmr/scenario.h"

namespace mtmr {
namespace lmcp {
namespace {

using testing::ReadAll;
using testing::SharedDir;
using testing::SharedFile;

int CountMessages(const std::vector<ReadResult>& results) {
  int n = 0;
  for (const ReadResult& r : results) n += r.ok() ? 1 : 0;
  return n;
}

int CountErrors(const std::vector<ReadResult>& results) {
  return static_cast<int>(results.size()) - CountMessages(results);
}

// Converts to the typed view and back, expecting identity.
template <typename T>
void ExpectTypedRoundTrip(const Object& object) {
  T typed;
  std::string error;
  ASSERT_TRUE(FromObject(object, &typed, &error)) << error;
  EXPECT_EQ(ToObject(typed), object);
}

// Typed value -> frame bytes -> reader -> typed value.
template <typename T>
T ThroughTheWire(const T& value) {
  const std::string frame = EncodeFrame(MakeMessage(ToObject(value)));
  std::vector<ReadResult> results = ReadAll(frame);
  EXPECT_EQ(results.size(), 1u);
  T decoded;
  if (results.empty() || !results[0].ok()) {
    ADD_FAILURE() << (results.empty() ? "no result" : results[0].error.ToString());
    return decoded;
  }
  std::string error;
  EXPECT_TRUE(FromObject(results[0].message->object, &decoded, &error)) << error;
  // And the decoded message re-encodes to the same frame.
  EXPECT_EQ(EncodeFrame(*results[0].message), frame);
  return decoded;
}

Location3D MakeLocation(double latitude, double longitude, float altitude) {
  Location3D location;
  location.latitude = latitude;
  location.longitude = longitude;
  location.altitude = altitude;
  return location;
}

LoiterAction MakeLoiter() {
  LoiterAction loiter;
  loiter.associated_task_list = {4, 5};
  loiter.loiter_type = LoiterType::kCircular;
  loiter.radius = 300.0f;
  loiter.length = 0.5f;
  loiter.direction = LoiterDirection::kClockwise;
  loiter.duration = 120000;
  loiter.airspeed = 22.5f;
  loiter.location = MakeLocation(39.75, -84.1, 450.0f);
  return loiter;
}

MissionCommand MakeMissionCommand() {
  MissionCommand command;
  command.command_id = 12;
  command.vehicle_id = 3;
  command.status = CommandStatusType::kApproved;
  for (int i = 1; i <= 3; ++i) {
    Waypoint waypoint;
    waypoint.latitude = 39.7 + 0.01 * i;
    waypoint.longitude = -84.0 - 0.01 * i;
    waypoint.altitude = 400.0f + i;
    waypoint.number = i;
    waypoint.next_waypoint = i == 3 ? 1 : i + 1;
    waypoint.speed = 20.0f + i;
    waypoint.speed_type = SpeedType::kGroundspeed;
    waypoint.climb_rate = 1.5f;
    waypoint.turn_type = i == 2 ? TurnType::kFlyOver : TurnType::kTurnShort;
    waypoint.associated_tasks = {i, 10 * i};
    if (i == 3) waypoint.vehicle_action_list.push_back(ToObject(MakeLoiter()));
    command.waypoint_list.push_back(waypoint);
  }
  command.first_waypoint = 1;
  return command;
}

AirVehicleState MakeAirVehicleState() {
  AirVehicleState state;
  state.id = 7;
  state.u = 24.5f;
  state.v = -0.25f;
  state.heading = 271.5f;
  state.course = 270.0f;
  state.groundspeed = 23.0f;
  state.location = MakeLocation(39.7386, -84.0377, 500.0f);
  state.energy_available = 88.5f;
  state.actual_energy_rate = 0.01f;
  Object gimbal = Object::Make(FindStructByName("GimbalState"));
  gimbal.SetInt("PayloadID", 1);
  gimbal.SetReal("Elevation", -45.0);
  state.payload_state_list.push_back(gimbal);
  state.current_waypoint = 2;
  state.current_command = 12;
  state.mode = NavigationMode::kLoiter;
  state.associated_tasks = {1, 2, 3};
  state.time = 123456;
  state.info = {KeyValuePair{"a", "b"}, KeyValuePair{"", "empty key"}};
  state.airspeed = 25.0f;
  state.vertical_speed = -1.0f;
  state.wind_speed = 3.0f;
  state.wind_direction = 90.0f;
  return state;
}

// --- Schema ------------------------------------------------------------------

TEST(LmcpSchema, TypeNumbersOfTheBridgeMessages) {
  EXPECT_EQ(FindStructByName("AirVehicleConfiguration"), 13u);
  EXPECT_EQ(FindStructByName("AirVehicleState"), 15u);
  EXPECT_EQ(FindStructByName("Waypoint"), 35u);
  EXPECT_EQ(FindStructByName("MissionCommand"), 36u);
  EXPECT_EQ(FindStructByName("SessionStatus"), 46u);
  EXPECT_EQ(FindStructByName("VehicleActionCommand"), 47u);
  EXPECT_EQ(FindStructByName("LoiterAction"), kLoiterActionType);
  EXPECT_TRUE(IsSubtypeOf(kMissionCommandType, kVehicleActionCommandType));
  EXPECT_TRUE(IsSubtypeOf(kLoiterActionType, kVehicleActionType));
  EXPECT_FALSE(IsSubtypeOf(kVehicleActionType, kLoiterActionType));
  // Inherited fields first.
  EXPECT_EQ(FieldIndex(kAirVehicleStateType, "ID"), 0);
  EXPECT_EQ(FieldIndex(kWaypointType, "Latitude"), 0);
  EXPECT_EQ(FieldIndex(kMissionCommandType, "WaypointList"), 4);
}

// The typed structs' defaults are the series' declared defaults.
TEST(LmcpSchema, TypedDefaultsAreTheDeclaredDefaults) {
  EXPECT_EQ(ToObject(KeyValuePair()), Object::Make(KeyValuePair::kType));
  EXPECT_EQ(ToObject(Location3D()), Object::Make(Location3D::kType));
  EXPECT_EQ(ToObject(FlightProfile()), Object::Make(FlightProfile::kType));
  EXPECT_EQ(ToObject(EntityConfiguration()), Object::Make(EntityConfiguration::kType));
  EXPECT_EQ(ToObject(AirVehicleConfiguration()), Object::Make(AirVehicleConfiguration::kType));
  EXPECT_EQ(ToObject(EntityState()), Object::Make(EntityState::kType));
  EXPECT_EQ(ToObject(AirVehicleState()), Object::Make(AirVehicleState::kType));
  EXPECT_EQ(ToObject(LoiterAction()), Object::Make(LoiterAction::kType));
  EXPECT_EQ(ToObject(Waypoint()), Object::Make(Waypoint::kType));
  EXPECT_EQ(ToObject(VehicleActionCommand()), Object::Make(VehicleActionCommand::kType));
  EXPECT_EQ(ToObject(MissionCommand()), Object::Make(MissionCommand::kType));
  EXPECT_EQ(ToObject(SessionStatus()), Object::Make(SessionStatus::kType));
  // Every type can be made, validated, encoded and decoded.
  for (uint32_t type = 1; type <= StructCount(); ++type) {
    const Object object = Object::Make(type);
    EXPECT_EQ(object.Validate(), "") << type;
    Object decoded;
    std::string error;
    ASSERT_TRUE(DecodeLmcpMessage(EncodeLmcpMessage(object), &decoded, nullptr, &error))
        << object.TypeName() << ": " << error;
    EXPECT_EQ(decoded, object);
  }
}

// The tables agree with the series definition, struct by struct and field by
// field (names, types, order, parents).
TEST(LmcpSchema, MatchesCmasiXml) {
  MTMR_REQUIRE_SHARED(xml, "CMASI.xml");
  // Drop comments, then walk Struct and Field elements in document order.
  // (Not with std::regex: libstdc++'s matcher recurses once per character
  // of a lazy match, and CMASI.xml's long comments overflow the stack of an
  // unoptimised sanitizer build.)
  std::string text;
  for (size_t at = 0; at < xml->size();) {
    const size_t open = xml->find("<!--", at);
    text.append(*xml, at, open == std::string::npos ? std::string::npos : open - at);
    if (open == std::string::npos) break;
    const size_t close = xml->find("-->", open + 4);
    ASSERT_NE(close, std::string::npos) << "unterminated comment at byte " << open;
    at = close + 3;
  }
  const std::regex tag(R"(<(Struct|Field|/StructList)\b([^>]*)>)");
  const std::regex name_attribute(R"(\bName\s*=\s*"([^"]*)\")");
  const std::regex type_attribute(R"(\bType\s*=\s*"([^"]*)\")");
  const std::regex extends_attribute(R"(\bExtends\s*=\s*"([^"]*)\")");
  const size_t struct_list = text.find("<StructList");
  ASSERT_NE(struct_list, std::string::npos);
  uint32_t type = 0;
  int field = 0;
  auto check_field_count = [&] {
    if (type != 0) {
      EXPECT_EQ(field, FindStruct(type)->field_count) << FindStruct(type)->name;
    }
  };
  for (auto it = std::sregex_iterator(text.begin() + struct_list, text.end(), tag);
       it != std::sregex_iterator(); ++it) {
    const std::string kind = (*it)[1];
    const std::string attributes = (*it)[2];
    std::smatch m;
    if (kind == "/StructList") break;
    if (kind == "Struct") {
      check_field_count();
      ++type;
      field = 0;
      const StructInfo* info = FindStruct(type);
      ASSERT_NE(info, nullptr) << "struct number " << type;
      ASSERT_TRUE(std::regex_search(attributes, m, name_attribute));
      EXPECT_EQ(m[1].str(), info->name);
      const std::string parent =
          std::regex_search(attributes, m, extends_attribute) ? m[1].str() : "";
      EXPECT_EQ(parent, info->parent == 0 ? "" : FindStruct(info->parent)->name) << info->name;
      continue;
    }
    const StructInfo* info = FindStruct(type);
    ASSERT_NE(info, nullptr);
    ASSERT_LT(field, info->field_count) << info->name;
    const FieldInfo& f = *AllFields(type)[AllFields(type).size() - info->field_count + field];
    ASSERT_TRUE(std::regex_search(attributes, m, name_attribute));
    EXPECT_EQ(m[1].str(), f.name) << info->name;
    ASSERT_TRUE(std::regex_search(attributes, m, type_attribute));
    std::string declared = m[1].str();
    const bool is_array = declared.size() > 2 && declared.substr(declared.size() - 2) == "[]";
    if (is_array) declared.resize(declared.size() - 2);
    EXPECT_EQ(is_array, f.is_array) << info->name << "." << f.name;
    const std::string ours = f.kind == FieldKind::kEnum     ? Enum(f.ref).name
                             : f.kind == FieldKind::kStruct ? FindStruct(f.ref)->name
                                                            : FieldKindName(f.kind);
    EXPECT_EQ(declared, ours) << info->name << "." << f.name;
    ++field;
  }
  check_field_count();
  EXPECT_EQ(type, StructCount());
}

// --- Capture -----------------------------------------------------------------

TEST(LmcpCapture, EveryFrameDecodesAndReencodesToTheSameBytes) {
  MTMR_REQUIRE_SHARED(capture, "amase-TeamSearches-20s.bin");
  const std::vector<ReadResult> results = ReadAll(*capture);
  ASSERT_EQ(results.size(), 153u);
  int session_statuses = 0, states = 0;
  size_t covered = 0;
  for (const ReadResult& result : results) {
    ASSERT_TRUE(result.ok()) << result.error;
    EXPECT_EQ(result.offset, covered);
    covered += result.size;
    const Message& message = *result.message;
    EXPECT_EQ(EncodeFrame(message), capture->substr(result.offset, result.size))
        << "frame at byte " << result.offset;
    EXPECT_EQ(message.address, message.object.FullTypeName());
    EXPECT_TRUE(message.has_checksum);
    if (message.object.type == kSessionStatusType) {
      ++session_statuses;
      ExpectTypedRoundTrip<SessionStatus>(message.object);
    } else if (message.object.type == kAirVehicleStateType) {
      ++states;
      ExpectTypedRoundTrip<AirVehicleState>(message.object);
      std::optional<AirVehicleState> state = As<AirVehicleState>(message.object);
      ASSERT_TRUE(state.has_value());
      EXPECT_GE(state->id, 1);
      EXPECT_LE(state->id, 3);
      ASSERT_TRUE(state->location.has_value());
      EXPECT_NEAR(state->location->latitude, 39.78, 0.2);
      EXPECT_NEAR(state->location->longitude, -84.08, 0.2);
    }
  }
  EXPECT_EQ(covered, capture->size());
  EXPECT_GT(session_statuses, 0);
  EXPECT_GT(states, 0);
  EXPECT_EQ(session_statuses + states, 153);
}

TEST(LmcpCapture, ChunkingDoesNotMatter) {
  MTMR_REQUIRE_SHARED(capture, "amase-TeamSearches-20s.bin");
  const std::vector<ReadResult> whole = ReadAll(*capture);
  for (size_t chunk : {1, 7, 100, 4096}) {
    const std::vector<ReadResult> pieces = ReadAll(*capture, chunk);
    ASSERT_EQ(pieces.size(), whole.size()) << "chunk " << chunk;
    for (size_t i = 0; i < whole.size(); ++i) {
      ASSERT_TRUE(pieces[i].ok());
      EXPECT_EQ(*pieces[i].message, *whole[i].message);
    }
  }
}

// The generic layer keeps subtypes in polymorphic lists.
TEST(LmcpCapture, PayloadStatesKeepTheirSubtypes) {
  MTMR_REQUIRE_SHARED(capture, "amase-TeamSearches-20s.bin");
  for (const ReadResult& result : ReadAll(*capture)) {
    if (!result.ok() || result.message->object.type != kAirVehicleStateType) continue;
    const AirVehicleState state = *As<AirVehicleState>(result.message->object);
    ASSERT_FALSE(state.payload_state_list.empty());
    for (const Object& payload : state.payload_state_list) {
      EXPECT_TRUE(IsSubtypeOf(payload.type, kPayloadStateType)) << payload;
      EXPECT_NE(payload.type, kPayloadStateType) << "expected subtypes in the capture";
    }
    return;
  }
  FAIL() << "no AirVehicleState in the capture";
}

TEST(LmcpMissionCommand, SharedCommandDecodesAndReencodesIdentically) {
  MTMR_REQUIRE_SHARED(bytes, "mission-command-vehicle1.bin");
  const std::vector<ReadResult> results = ReadAll(*bytes);
  ASSERT_EQ(results.size(), 1u);
  ASSERT_TRUE(results[0].ok()) << results[0].error;
  const Message& message = *results[0].message;
  EXPECT_EQ(EncodeFrame(message), *bytes);
  std::optional<MissionCommand> command = As<MissionCommand>(message.object);
  ASSERT_TRUE(command.has_value()) << message;
  EXPECT_EQ(command->command_id, 77);
  EXPECT_EQ(command->vehicle_id, 1);
  EXPECT_EQ(command->status, CommandStatusType::kApproved);
  EXPECT_EQ(command->first_waypoint, 1);
  ASSERT_EQ(command->waypoint_list.size(), 1u);
  EXPECT_EQ(command->waypoint_list[0].latitude, 39.714);
  EXPECT_EQ(command->waypoint_list[0].longitude, -84.0377);
}

// An encoder writing the README's values produces the shared bytes exactly.
TEST(LmcpMissionCommand, BuiltFromScratchMatchesTheSharedBytes) {
  MTMR_REQUIRE_SHARED(bytes, "mission-command-vehicle1.bin");
  MissionCommand command;
  command.command_id = 77;
  command.vehicle_id = 1;
  command.status = CommandStatusType::kApproved;
  Waypoint waypoint;
  waypoint.latitude = 39.714;
  waypoint.longitude = -84.0377;
  waypoint.altitude = 500.0f;
  waypoint.altitude_type = AltitudeType::kMsl;
  waypoint.number = 1;
  waypoint.next_waypoint = 1;
  waypoint.speed = 25.0f;
  waypoint.speed_type = SpeedType::kAirspeed;
  waypoint.turn_type = TurnType::kTurnShort;
  command.waypoint_list.push_back(waypoint);
  command.first_waypoint = 1;
  EXPECT_EQ(EncodeFrame(MakeMessage(ToObject(command))), *bytes);
}

// --- Round trips of what the bridge writes -------------------------------------

TEST(LmcpRoundTrip, MissionCommandWithWaypoints) {
  const MissionCommand command = MakeMissionCommand();
  EXPECT_EQ(ThroughTheWire(command), command);
  EXPECT_NE(ThroughTheWire(command), MissionCommand());
}

TEST(LmcpRoundTrip, VehicleActionCommandWithLoiterAction) {
  VehicleActionCommand command;
  command.command_id = 5;
  command.vehicle_id = 2;
  command.status = CommandStatusType::kPending;
  command.vehicle_action_list.push_back(ToObject(MakeLoiter()));
  const VehicleActionCommand decoded = ThroughTheWire(command);
  EXPECT_EQ(decoded, command);
  ASSERT_EQ(decoded.vehicle_action_list.size(), 1u);
  std::optional<LoiterAction> loiter = As<LoiterAction>(decoded.vehicle_action_list[0]);
  ASSERT_TRUE(loiter.has_value());
  EXPECT_EQ(*loiter, MakeLoiter());
}

TEST(LmcpRoundTrip, LoiterActionAlone) {
  EXPECT_EQ(ThroughTheWire(MakeLoiter()), MakeLoiter());
  LoiterAction without_location = MakeLoiter();
  without_location.location.reset();
  EXPECT_EQ(ThroughTheWire(without_location), without_location);
}

TEST(LmcpRoundTrip, AirVehicleState) {
  const AirVehicleState state = MakeAirVehicleState();
  EXPECT_EQ(ThroughTheWire(state), state);
  AirVehicleState no_location = state;
  no_location.location.reset();  // A null object on the wire.
  EXPECT_EQ(ThroughTheWire(no_location), no_location);
}

TEST(LmcpRoundTrip, AirVehicleConfiguration) {
  AirVehicleConfiguration config;
  config.id = 4;
  config.affiliation = "Blue";
  config.entity_type = "FixedWing";
  config.label = "UAV 4";
  config.nominal_speed = 30.0f;
  config.nominal_altitude = 700.0f;
  config.info = {KeyValuePair{"mtmr.id", "v4"}};
  Object camera = Object::Make(FindStructByName("CameraConfiguration"));
  camera.SetInt("PayloadID", 10001);
  camera.SetReal("MaxHorizontalFieldOfView", 50.0);
  config.payload_configuration_list.push_back(camera);
  config.minimum_speed = 20.0f;
  config.maximum_speed = 60.0f;
  FlightProfile cruise;
  cruise.name = "Cruise";
  cruise.airspeed = 41.155f;
  cruise.max_bank_angle = 45.0f;
  config.nominal_flight_profile = cruise;
  cruise.name = "Dash";
  config.alternate_flight_profiles = {cruise, cruise};
  config.available_loiter_types = {LoiterType::kCircular, LoiterType::kHover};
  config.available_turn_types = {TurnType::kFlyOver};
  config.max_altitude_type = AltitudeType::kAgl;
  EXPECT_EQ(ThroughTheWire(config), config);
}

TEST(LmcpRoundTrip, SessionStatus) {
  SessionStatus status;
  status.state = SimulationStatusType::kRunning;
  status.start_time = 1000;
  status.scenario_time = 20500;
  status.real_time_multiple = 2.0f;
  status.parameters = {KeyValuePair{"ScenarioName", "fig1"}};
  EXPECT_EQ(ThroughTheWire(status), status);
}

TEST(LmcpRoundTrip, UnnamedEnumValuesAndNoChecksumSurvive) {
  SessionStatus status;
  status.state = static_cast<SimulationStatusType>(42);
  Message message = MakeMessage(ToObject(status));
  message.has_checksum = false;
  const std::string frame = EncodeFrame(message);
  const std::vector<ReadResult> results = ReadAll(frame);
  ASSERT_EQ(results.size(), 1u);
  ASSERT_TRUE(results[0].ok()) << results[0].error;
  EXPECT_EQ(*results[0].message, message);
  EXPECT_FALSE(results[0].message->has_checksum);
  EXPECT_EQ(EncodeFrame(*results[0].message), frame);
}

TEST(LmcpRoundTrip, TypedViewRejectsOtherTypes) {
  LoiterAction loiter;
  std::string error;
  EXPECT_FALSE(FromObject(ToObject(MakeMissionCommand()), &loiter, &error));
  EXPECT_NE(error.find("LoiterAction"), std::string::npos) << error;
  // A Waypoint where the typed view expects exactly a Location3D.
  Object state = ToObject(MakeAirVehicleState());
  Waypoint waypoint;
  state.SetObject("Location", ToObject(waypoint));
  AirVehicleState typed;
  EXPECT_FALSE(FromObject(state, &typed, &error));
  EXPECT_NE(error.find("AirVehicleState.Location"), std::string::npos) << error;
  // The generic codec still carries it faithfully.
  const std::string frame = EncodeFrame(MakeMessage(state));
  const std::vector<ReadResult> results = ReadAll(frame);
  ASSERT_EQ(results.size(), 1u);
  ASSERT_TRUE(results[0].ok());
  EXPECT_EQ(results[0].message->object, state);
}

TEST(LmcpRoundTrip, PrintsBothSides) {
  std::ostringstream out;
  out << MakeLoiter();
  EXPECT_NE(out.str().find("LoiterType: Circular"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("Location: Location3D{Latitude: 39.75"), std::string::npos) << out.str();
}

// --- Bad input ---------------------------------------------------------------

std::string SessionFrame(int64_t scenario_time) {
  SessionStatus status;
  status.state = SimulationStatusType::kRunning;
  status.scenario_time = scenario_time;
  return EncodeFrame(MakeMessage(ToObject(status)));
}

// The scenario times of the messages among `results`.
std::vector<int64_t> Times(const std::vector<ReadResult>& results) {
  std::vector<int64_t> times;
  for (const ReadResult& r : results) {
    if (r.ok()) times.push_back(As<SessionStatus>(r.message->object)->scenario_time);
  }
  return times;
}

TEST(LmcpBadInput, TruncatedFrameAtTheEnd) {
  const std::string frame = SessionFrame(1);
  for (size_t length : {size_t{3}, size_t{12}, size_t{40}, frame.size() - 1}) {
    const std::vector<ReadResult> results = ReadAll(SessionFrame(0) + frame.substr(0, length));
    ASSERT_EQ(results.size(), 2u) << length;
    EXPECT_TRUE(results[0].ok());
    EXPECT_FALSE(results[1].ok());
    EXPECT_NE(results[1].error.message.find("end of the stream"), std::string::npos)
        << results[1].error;
    EXPECT_EQ(results[1].error.location.file, "test");
  }
}

TEST(LmcpBadInput, BadFrameChecksumSkipsOnlyThatFrame) {
  std::string bad = SessionFrame(2);
  bad[bad.size() - 10] = bad[bad.size() - 10] == '1' ? '2' : '1';  // A checksum digit.
  const std::vector<ReadResult> results = ReadAll(SessionFrame(1) + bad + SessionFrame(3));
  ASSERT_EQ(results.size(), 3u);
  EXPECT_FALSE(results[1].ok());
  EXPECT_NE(results[1].error.message.find("checksum"), std::string::npos) << results[1].error;
  EXPECT_EQ(Times(results), (std::vector<int64_t>{1, 3}));
}

TEST(LmcpBadInput, CorruptedBodyIsCaughtByTheChecksum) {
  std::string bad = SessionFrame(2);
  bad[bad.size() / 2] ^= 0x40;
  const std::vector<ReadResult> results = ReadAll(bad + SessionFrame(3));
  EXPECT_EQ(CountErrors(results), 1);
  EXPECT_EQ(Times(results), (std::vector<int64_t>{3}));
}

TEST(LmcpBadInput, BadSizes) {
  const std::string good = SessionFrame(2);
  const size_t size_end = good.find(kSizeEnd);
  const std::string body_and_rest = good.substr(size_end);
  const std::string size = good.substr(kFrameStart.size(), size_end - kFrameStart.size());
  const std::vector<std::string> bad_frames = {
      std::string(kFrameStart) + "12x" + body_and_rest,          // Not a number.
      std::string(kFrameStart) + body_and_rest,                  // No digits.
      std::string(kFrameStart) + "99999999999" + body_and_rest,  // Too many digits.
      std::string(kFrameStart) + "999999999" + body_and_rest,    // Over the limit.
      std::string(kFrameStart) + std::to_string(std::stoi(size) - 1) + body_and_rest,
      std::string(kFrameStart) + std::to_string(std::stoi(size) + 5) + body_and_rest,
  };
  for (const std::string& bad : bad_frames) {
    const std::vector<ReadResult> results =
        ReadAll(SessionFrame(1) + bad + SessionFrame(3) + SessionFrame(4));
    EXPECT_EQ(Times(results), (std::vector<int64_t>{1, 3, 4})) << bad.substr(0, 30);
    EXPECT_GE(CountErrors(results), 1);
    for (const ReadResult& r : results) {
      if (!r.ok()) {
        EXPECT_NE(r.error.message.find("byte "), std::string::npos);
      }
    }
  }
}

TEST(LmcpBadInput, GarbageBeforeAFrame) {
  const std::string garbage = "hello +=+= world \x01\x02\x03 +=+=+=";
  const std::vector<ReadResult> results = ReadAll(garbage + SessionFrame(1) + SessionFrame(2));
  ASSERT_EQ(results.size(), 3u);
  EXPECT_FALSE(results[0].ok());
  EXPECT_EQ(results[0].offset, 0u);
  EXPECT_EQ(results[0].size, garbage.size());
  EXPECT_NE(results[0].error.message.find("skipped"), std::string::npos) << results[0].error;
  EXPECT_EQ(Times(results), (std::vector<int64_t>{1, 2}));
  // Fed byte by byte, the same.
  const std::vector<ReadResult> slow = ReadAll(garbage + SessionFrame(1) + SessionFrame(2), 1);
  ASSERT_EQ(slow.size(), 3u);
  EXPECT_EQ(slow[0].size, garbage.size());
  EXPECT_EQ(Times(slow), (std::vector<int64_t>{1, 2}));
}

// A long run of "+=" pairs, arriving in pieces that each end in half a pair,
// is skipped as it comes rather than buffered (it was kept whole before).
TEST(LmcpBadInput, RunsOfMarkerPairsAreNotBuffered) {
  FrameReader reader("test");
  ReadResult result;
  size_t most = 0;
  for (int i = 0; i < 20000; ++i) {
    reader.Feed(i == 0 ? "+" : "=+");  // The stream always ends in "+".
    while (reader.Next(&result)) {
    }
    most = std::max(most, reader.buffered());
  }
  EXPECT_LE(most, 16u);
  reader.Feed("=" + SessionFrame(7).substr(kFrameStart.size()));
  std::vector<int64_t> times;
  while (reader.Next(&result)) {
    if (result.ok()) times.push_back(As<SessionStatus>(result.message->object)->scenario_time);
  }
  EXPECT_EQ(times, std::vector<int64_t>{7});
}

// Each failed result says what kind of bad input it covers.
TEST(LmcpBadInput, ErrorsHaveKinds) {
  auto kinds_of = [](const std::string& bytes, size_t limit = FrameReader::kDefaultMaxBodySize) {
    FrameReader reader("test", limit);
    reader.Feed(bytes);
    std::vector<ReadError> kinds;
    ReadResult result;
    while (reader.Next(&result)) kinds.push_back(result.kind);
    if (reader.Finish(&result)) kinds.push_back(result.kind);
    return kinds;
  };
  using K = std::vector<ReadError>;
  const std::string good = SessionFrame(1);
  EXPECT_EQ(kinds_of(good), K{ReadError::kNone});
  EXPECT_EQ(kinds_of("junk" + good), (K{ReadError::kGarbage, ReadError::kNone}));
  EXPECT_EQ(kinds_of(std::string(kFrameStart) + "12x" + good),
            (K{ReadError::kBadFrame, ReadError::kNone}));
  EXPECT_EQ(kinds_of(good + good, good.size() - 60),
            (K{ReadError::kOversized, ReadError::kOversized}));
  std::string checksum = good;
  checksum[checksum.size() - 10] = checksum[checksum.size() - 10] == '1' ? '2' : '1';
  EXPECT_EQ(kinds_of(checksum + good), (K{ReadError::kChecksum, ReadError::kNone}));
  const std::string body = "afrl.cmasi.SessionStatus$lmcp|afrl.cmasi.SessionStatus||0|0$LMCPxx";
  const std::string undecodable = std::string(kFrameStart) + std::to_string(body.size()) +
                                  std::string(kSizeEnd) + body + std::string(kBodyEnd) +
                                  std::to_string(ByteSum(body)) + std::string(kFrameEnd);
  EXPECT_EQ(kinds_of(undecodable + good), (K{ReadError::kUndecodable, ReadError::kNone}));
  EXPECT_EQ(kinds_of(good + good.substr(0, 30)), (K{ReadError::kNone, ReadError::kTruncated}));
  EXPECT_STREQ(ReadErrorName(ReadError::kOversized), "oversized frame");
}

// A well-framed body whose LMCP content is bad: the frame checksum is right,
// the decoder reports the problem and the reader goes on.
TEST(LmcpBadInput, BadLmcpContent) {
  const std::string lmcp = EncodeLmcpMessage(ToObject(SessionStatus()));
  auto frame_with = [](const std::string& lmcp_bytes) {
    std::string body = "afrl.cmasi.SessionStatus$lmcp|afrl.cmasi.SessionStatus||0|0$" + lmcp_bytes;
    return std::string(kFrameStart) + std::to_string(body.size()) + std::string(kSizeEnd) + body +
           std::string(kBodyEnd) + std::to_string(ByteSum(body)) + std::string(kFrameEnd);
  };
  std::string bad_control = lmcp;
  bad_control[0] = 'X';
  std::string bad_series = lmcp;
  bad_series[9] = 'X';
  std::string bad_type = lmcp;
  bad_type[20] = 99;  // Type number 99.
  std::string bad_checksum = lmcp;
  bad_checksum.back() ^= 1;
  std::string bad_flag = lmcp;
  bad_flag[8] = 7;
  std::string bad_size = lmcp;
  bad_size[7] += 1;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {bad_control, "LMCP"},
      {bad_series, "series"},
      {bad_type, "type 99"},
      {bad_checksum, "checksum"},
      {bad_flag, "null flag"},
      {bad_size, "header"},
      {lmcp.substr(0, 30), "has room"},
      {lmcp + "x", "has room"},
  };
  for (const auto& [bytes, expected] : cases) {
    const std::vector<ReadResult> results = ReadAll(frame_with(bytes) + SessionFrame(5));
    ASSERT_EQ(results.size(), 2u) << expected;
    EXPECT_FALSE(results[0].ok());
    EXPECT_NE(results[0].error.message.find(expected), std::string::npos) << results[0].error;
    EXPECT_EQ(Times(results), (std::vector<int64_t>{5}));
  }
  // Unknown content types and malformed attributes.
  for (const char* prefix : {"x$json|a||0|0$", "x$lmcp|a|0|0$", "no dollar"}) {
    std::string body = std::string(prefix) + lmcp;
    const std::string frame = std::string(kFrameStart) + std::to_string(body.size()) +
                              std::string(kSizeEnd) + body + std::string(kBodyEnd) +
                              std::to_string(ByteSum(body)) + std::string(kFrameEnd);
    const std::vector<ReadResult> results = ReadAll(frame + SessionFrame(6));
    EXPECT_EQ(CountErrors(results), 1) << prefix;
    EXPECT_EQ(Times(results), (std::vector<int64_t>{6}));
  }
}

TEST(LmcpBadInput, TruncatedObjectsAreErrors) {
  const std::string lmcp = EncodeLmcpMessage(ToObject(MakeAirVehicleState()));
  const std::string object = lmcp.substr(8, lmcp.size() - 12);
  for (size_t length = 0; length < object.size(); ++length) {
    size_t offset = 0;
    Object decoded;
    std::string error;
    EXPECT_FALSE(ReadObject(object.substr(0, length), &offset, &decoded, &error));
    EXPECT_FALSE(error.empty());
  }
  size_t offset = 0;
  Object decoded;
  std::string error;
  ASSERT_TRUE(ReadObject(object, &offset, &decoded, &error)) << error;
  EXPECT_EQ(offset, object.size());
}

// Random damage to the capture: never a crash, and each damaged spot costs at
// most the frames it touches.
TEST(LmcpBadInput, RandomDamageResynchronises) {
  MTMR_REQUIRE_SHARED(capture, "amase-TeamSearches-20s.bin");
  std::mt19937 random(7);
  for (int trial = 0; trial < 40; ++trial) {
    std::string damaged = *capture;
    const int spots = 1 + trial % 4;
    for (int i = 0; i < spots; ++i) {
      const size_t at = random() % damaged.size();
      switch (random() % 3) {
        case 0:
          damaged[at] ^= static_cast<char>(1 + random() % 255);
          break;
        case 1:
          damaged.erase(at, 1 + random() % 50);
          break;
        default:
          damaged.insert(at, std::string(1 + random() % 20, '+'));
          break;
      }
    }
    const std::vector<ReadResult> results = ReadAll(damaged, 1 + random() % 3000);
    EXPECT_GE(CountMessages(results), 153 - 2 * spots) << "trial " << trial;
    EXPECT_GE(CountErrors(results), 1) << "trial " << trial;
  }
}

// --- TCP ---------------------------------------------------------------------

// A loopback server replays the capture in uneven pieces and reads one
// command back; the client sees every message and the server the command.
TEST(LmcpTcp, LoopbackReplayOfTheCapture) {
  MTMR_REQUIRE_SHARED(capture, "amase-TeamSearches-20s.bin");
  testing::LoopbackServer server;
  server.Start([&](testing::LoopbackServer* self, TcpStream* client) {
    self->SendInPieces(client, *capture);
    self->WaitForMessages(client, 1, 10000);
  });
  Error error;
  std::optional<LmcpConnection> connection =
      LmcpConnection::Connect("127.0.0.1", server.port(), &error);
  ASSERT_TRUE(connection.has_value()) << error.message;
  std::vector<ReadResult> results;
  while (CountMessages(results) < 153) {
    ASSERT_TRUE(connection->Poll(10000, &results, &error)) << error.message;
    ASSERT_FALSE(connection->closed());
  }
  ASSERT_TRUE(connection->Send(MakeMessage(ToObject(MakeMissionCommand())), &error))
      << error.message;
  for (int i = 0; i < 100 && !connection->closed(); ++i) {
    ASSERT_TRUE(connection->Poll(100, &results, &error)) << error.message;
  }
  EXPECT_TRUE(connection->closed());
  connection.reset();  // The server reads until we close.
  const std::vector<Message>& received = server.Join();
  for (const std::string& f : server.failures()) ADD_FAILURE() << f;
  EXPECT_EQ(results.size(), 153u);
  EXPECT_EQ(CountErrors(results), 0);
  ASSERT_EQ(received.size(), 1u);
  EXPECT_EQ(As<MissionCommand>(received[0].object), MakeMissionCommand());
}

// A frame announcing more than the connection's limit is reported as
// oversized and skipped; the frames after it still arrive.
TEST(LmcpTcp, OversizedFramesAreSkippedNotBuffered) {
  SessionStatus status;
  status.scenario_time = 1500;
  const std::string good = EncodeFrame(MakeMessage(ToObject(status)));
  // A frame header announcing 10 MB, followed by 5000 bytes of its "body".
  const std::string oversized = "+=+=+=+=10000000#@#@#@#@" + std::string(5000, 'x');
  testing::LoopbackServer server;
  server.Start([&](testing::LoopbackServer* self, TcpStream* client) {
    self->Send(client, good + oversized + good);
  });
  Error error;
  std::optional<LmcpConnection> connection =
      LmcpConnection::Connect("127.0.0.1", server.port(), &error, 4096);
  ASSERT_TRUE(connection.has_value()) << error.message;
  std::vector<ReadResult> results;
  for (int i = 0; i < 200 && !connection->closed(); ++i) {
    ASSERT_TRUE(connection->Poll(100, &results, &error)) << error.message;
  }
  ASSERT_TRUE(connection->closed());
  connection.reset();
  server.Join();
  ASSERT_EQ(CountMessages(results), 2);
  std::vector<ReadError> kinds;
  for (const ReadResult& r : results)
    if (!r.ok()) kinds.push_back(r.kind);
  ASSERT_EQ(kinds.size(), 1u);
  EXPECT_EQ(kinds[0], ReadError::kOversized);
}

TEST(LmcpTcp, ConnectionRefusedIsAnError) {
  Error error;
  int port = 0;
  {
    std::optional<TcpListener> listener = TcpListener::ListenLoopback(0, &error);
    ASSERT_TRUE(listener.has_value());
    port = listener->port();
  }
  EXPECT_FALSE(LmcpConnection::Connect("127.0.0.1", port, &error).has_value());
  EXPECT_NE(error.message.find("cannot connect"), std::string::npos) << error.message;
}

TEST(LmcpXml, ReadsTheSharedAmaseScenario) {
  MTMR_REQUIRE_SHARED(xml, "amase-scenario-TeamSearches.xml");
  Error error;
  std::optional<XmlElement> root = ParseXml(*xml, "TeamSearches.xml", &error);
  ASSERT_TRUE(root.has_value()) << error;
  const XmlElement* events = root->Child("ScenarioEventList");
  ASSERT_NE(events, nullptr);
  std::vector<int64_t> ids;
  for (const XmlElement& event : events->children) {
    if (event.name != "AirVehicleConfiguration" && event.name != "AirVehicleState") continue;
    std::vector<std::string> skipped;  // Fields of older CMASI versions.
    std::optional<Object> object = ObjectFromXml(event, "TeamSearches.xml", &skipped, &error);
    ASSERT_TRUE(object.has_value()) << error;
    if (object->type == kAirVehicleConfigurationType) {
      ids.push_back(object->GetInt("ID"));
    } else {
      const AirVehicleState state = *As<AirVehicleState>(*object);
      ASSERT_TRUE(state.location.has_value());
      EXPECT_NEAR(state.location->latitude, 39.78, 0.1);
      ASSERT_EQ(state.payload_state_list.size(), 2u);
      EXPECT_STREQ(state.payload_state_list[0].TypeName(), "GimbalState");
    }
  }
  EXPECT_EQ(ids, (std::vector<int64_t>{1, 2, 3}));
}

// Any object the codec knows survives XML: escaping, enums, arrays, nulls.
TEST(LmcpXml, ObjectsRoundTripThroughXml) {
  AirVehicleConfiguration config;
  config.label = "a <b> & \"c\" 'd'";
  config.available_turn_types = {TurnType::kFlyOver};
  config.nominal_flight_profile = FlightProfile{};
  for (const Object& object :
       {ToObject(MakeMissionCommand()), ToObject(MakeAirVehicleState()), ToObject(config)}) {
    std::string xml;
    AppendObjectXml(object, 0, "", &xml);
    Error error;
    std::optional<XmlElement> root = ParseXml(xml, "x.xml", &error);
    ASSERT_TRUE(root.has_value()) << error << xml;
    std::vector<std::string> skipped;
    std::optional<Object> back = ObjectFromXml(*root, "x.xml", &skipped, &error);
    ASSERT_TRUE(back.has_value()) << error;
    EXPECT_TRUE(skipped.empty());
    EXPECT_EQ(*back, object) << xml;
  }
}

TEST(LmcpXml, ErrorsAreLocated) {
  Error error;
  EXPECT_FALSE(ParseXml("<a>\n  <b></c>\n</a>", "x.xml", &error).has_value());
  EXPECT_EQ(error.location.line, 2);
  EXPECT_EQ(error.location.file, "x.xml");
  EXPECT_FALSE(ParseXml("<a x='1>", "x.xml", &error).has_value());
  EXPECT_FALSE(ParseXml("<a>&bogus;</a>", "x.xml", &error).has_value());
  EXPECT_FALSE(ParseXml("<a></a><b/>", "x.xml", &error).has_value());
  std::optional<XmlElement> ok = ParseXml(
      "<?xml version='1.0'?><!-- c --><Location3D Series='CMASI'>"
      "<Latitude>1.5</Latitude><AltitudeType>AGL</AltitudeType></Location3D>",
      "x.xml", &error);
  ASSERT_TRUE(ok.has_value()) << error;
  std::optional<Object> location = ObjectFromXml(*ok, "x.xml", nullptr, &error);
  ASSERT_TRUE(location.has_value()) << error;
  EXPECT_EQ(location->GetReal("Latitude"), 1.5);
  EXPECT_EQ(location->GetInt("AltitudeType"), 0);
  std::optional<XmlElement> bad =
      ParseXml("<Location3D>\n<Latitude>north</Latitude></Location3D>", "y.xml", &error);
  ASSERT_TRUE(bad.has_value());
  EXPECT_FALSE(ObjectFromXml(*bad, "y.xml", nullptr, &error).has_value());
  EXPECT_EQ(error.ToString().substr(0, 8), "y.xml:2:") << error;
}

}  // namespace
}  // namespace lmcp
}  // namespace mtmr
