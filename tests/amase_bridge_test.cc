// Tests of the OpenAMASE bridge (amase/bridge.h, `mtmr amase run`): loopback
// servers written here play AMASE, partly by replaying the OpenAMASE capture
// of ../shared/lmcp (skipped when it is absent).
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "amase/export.h"
#include "amase/bridge.h"
#include "lmcp_test_util.h"
#include "lmcp/cmasi.h"
#include "lmcp/codec.h"
#include "lmcp/frame_reader.h"
#include "lmcp/tcp.h"
#include "mtmr/simulation.h"

namespace mtmr {
namespace amase {

using lmcp::AirVehicleState;
using lmcp::AltitudeType;
using lmcp::As;
using lmcp::CommandStatusType;
using lmcp::EncodeFrame;
using lmcp::EntityState;
using lmcp::FrameReader;
using lmcp::Location3D;
using lmcp::LoiterAction;
using lmcp::MakeMessage;
using lmcp::Message;
using lmcp::MissionCommand;
using lmcp::ReadResult;
using lmcp::SessionStatus;
using lmcp::SimulationStatusType;
using lmcp::TcpListener;
using lmcp::TcpStream;
using lmcp::ToObject;
using lmcp::VehicleActionCommand;
using lmcp::Waypoint;
using lmcp::testing::SharedDir;
using lmcp::testing::SharedFile;
using AfterScript = lmcp::testing::LoopbackServer::AfterScript;
namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kConvoy = std::string(MTMR_SOURCE_DIR) + "/data/scenarios/convoy.yaml";

sim::SimulationConfig LoadConvoy() {
  Error error;
  std::optional<sim::SimulationConfig> config = sim::LoadSimulationConfig(kConvoy, &error);
  EXPECT_TRUE(config.has_value()) << error;
  // These tests drive the goal commands (waypoint, loiter): the controller
  // sends goals only (the orbit motion's flight commands are tested in
  // amase_export_test.cc).
  if (config) config->controller.motion = sim::Motion::kGoals;
  return config ? *config : sim::SimulationConfig{};
}

std::string TempDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("mtmr-amase-bridge-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// --- Frames a test AMASE sends ----------------------------------------------

std::string SessionFrame(SimulationStatusType state, int64_t time_ms) {
  SessionStatus status;
  status.state = state;
  status.scenario_time = time_ms;
  status.real_time_multiple = 1.0f;
  return EncodeFrame(MakeMessage(ToObject(status)));
}

Location3D Where(const GeoFrame& frame, Vec2 p, float altitude) {
  const GeoPoint g = frame.ToGeo(p);
  Location3D location;
  location.latitude = g.latitude;
  location.longitude = g.longitude;
  location.altitude = altitude;
  location.altitude_type = AltitudeType::kMsl;
  return location;
}

// An AirVehicleState (air = true) or an EntityState at `p`.
std::string StateFrame(const GeoFrame& frame, int64_t id, bool air, Vec2 p, int64_t time_ms) {
  if (air) {
    AirVehicleState state;
    state.id = id;
    state.location = Where(frame, p, 500.0f);
    state.heading = 90.0f;
    state.groundspeed = 12.0f;
    state.airspeed = 12.0f;
    state.time = time_ms;
    return EncodeFrame(MakeMessage(ToObject(state)));
  }
  EntityState state;
  state.id = id;
  state.location = Where(frame, p, 0.0f);
  state.time = time_ms;
  return EncodeFrame(MakeMessage(ToObject(state)));
}

// Where the convoy's vehicles are at time 0 (as exported).
std::map<std::string, Vec2> InitialPositions(const sim::SimulationConfig& config) {
  std::map<std::string, Vec2> positions;
  for (const Target& t : SimulationScenario(config).targets) positions[t.id] = *t.position;
  for (const Robot& r : SimulationScenario(config).robots) positions[r.id] = *r.start;
  return positions;
}

// --- A test AMASE: the shared loopback server ------------------------------------

using TestAmase = lmcp::testing::LoopbackServer;
using lmcp::testing::FreePort;

BridgeOptions TestOptions(int port) {
  BridgeOptions options;
  options.host = "127.0.0.1";
  options.port = port;
  options.idle_timeout = 60.0;  // Never hang a test run.
  // The test AMASEs send their instants at once, far faster than real time:
  // the bridge counts that as AMASE's clock running ahead (a stall), which
  // would make the exit status 4.  The stall tests turn this back off.
  options.allow_stalls = true;
  return options;
}

// A test AMASE that plays only some of the convoy's vehicles (v2 alone, or
// v7): the scenario check, which wants every exported vehicle, is off.
BridgeOptions PartialOptions(int port) {
  BridgeOptions options = TestOptions(port);
  options.check_scenario = false;
  return options;
}

// Where the exported convoy puts each vehicle at time `seconds` before any
// command: the aircraft flown straight from their starts, the convoy and the
// intruders along their routes (as AMASE moves them).
std::map<std::string, Vec2> ExportedPositions(const sim::SimulationConfig& config,
                                              double seconds) {
  sim::KinematicWorld world(config);
  if (seconds > 0.0) world.Advance({}, seconds);
  std::map<std::string, Vec2> positions;
  for (const sim::EntityState& e : world.State().entities) positions[e.id] = e.position;
  for (const sim::VehicleSpec& v : config.vehicles) {
    if (!v.controlled) continue;
    positions[v.id] = v.start + v.speed * seconds * Vec2{std::cos(v.heading), std::sin(v.heading)};
  }
  return positions;
}

// What a TestAmase sends: v2's state at scenario times 500 * k ms, for k from
// `first` to `last`.
void SendV2States(TestAmase* amase, TcpStream* client, const std::map<std::string, Vec2>& at,
                  int first, int last) {
  for (int k = first; k <= last; ++k)
    amase->Send(client, StateFrame(GeoFrame{}, 1, true, at.at("v2"), 500 * k));
}

// Options of a bridge that waits up to 20 s for AMASE and plays 1 s.
BridgeOptions WaitingOptions(int port, std::ostringstream* said) {
  BridgeOptions options = PartialOptions(port);
  options.wait = 20.0;
  options.duration = 1.0;
  options.messages = said;
  return options;
}

// The waypoint of a MissionCommand, in scenario metres.
std::optional<Vec2> CommandedPoint(const Message& message, const GeoFrame& frame,
                                   int64_t* vehicle) {
  const std::optional<MissionCommand> command = As<MissionCommand>(message.object);
  if (!command || command->waypoint_list.size() != 1) return std::nullopt;
  *vehicle = command->vehicle_id;
  const Waypoint& w = command->waypoint_list[0];
  return frame.FromGeo({w.latitude, w.longitude});
}

// --- Mapping -------------------------------------------------------------------

TEST(AmaseBridgeMapping, IdsFollowTheExportOrder) {
  const sim::SimulationConfig config = LoadConvoy();
  const Scenario scenario = SimulationScenario(config);
  const std::vector<AmaseEntity> entities = AmaseEntities(scenario);
  const std::vector<std::string> expected = {"v2", "v3", "v4", "v7", "v1", "v5", "v6", "v8"};
  ASSERT_EQ(entities.size(), expected.size());
  Bridge bridge(config, BridgeOptions{});
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(entities[i].name, expected[i]);
    EXPECT_EQ(entities[i].id, static_cast<int64_t>(i + 1));
    EXPECT_EQ(entities[i].controlled, i < 4);
    EXPECT_EQ(bridge.AmaseId(expected[i]), static_cast<int64_t>(i + 1));
  }
  EXPECT_EQ(bridge.AmaseId("nobody"), 0);
  // The convoy and the intruders are exported where their routes start.
  EXPECT_EQ(*scenario.targets[0].position, (Vec2{300, 1000}));
  EXPECT_EQ(*scenario.targets[1].position, (Vec2{700, 2100}));
  EXPECT_EQ(*scenario.targets[3].position, (Vec2{1500, 300}));
  EXPECT_EQ(scenario.obstacles.size(), 3u);

  AmaseExport exported;
  Error error;
  ASSERT_TRUE(ExportSimulationScenario(config, AmaseExportOptions{}, &exported, &error))
      << error.message;
  EXPECT_NE(exported.xml.find("<Label>v7</Label>"), std::string::npos);
}

TEST(AmaseBridgeMapping, Headings) {
  EXPECT_NEAR(HeadingFromAmase(0.0), kPi / 2, 1e-12);   // north
  EXPECT_NEAR(HeadingFromAmase(90.0), 0.0, 1e-12);      // east
  EXPECT_NEAR(HeadingFromAmase(180.0), -kPi / 2, 1e-12);
  EXPECT_NEAR(HeadingFromAmase(270.0), kPi, 1e-12);
  for (double d : {0.0, 10.0, 135.0, 200.0, 359.0})
    EXPECT_NEAR(HeadingToAmase(HeadingFromAmase(d)), d, 1e-9) << d;
}

TEST(AmaseBridgeMapping, HostPort) {
  std::string host, error;
  int port = 0;
  ASSERT_TRUE(ParseHostPort("localhost:5555", 1, &host, &port, &error)) << error;
  EXPECT_EQ(host, "localhost");
  EXPECT_EQ(port, 5555);
  ASSERT_TRUE(ParseHostPort("amase.example", 5555, &host, &port, &error)) << error;
  EXPECT_EQ(host, "amase.example");
  EXPECT_EQ(port, 5555);
  ASSERT_TRUE(ParseHostPort("[::1]:6000", 5555, &host, &port, &error)) << error;
  EXPECT_EQ(host, "::1");
  EXPECT_EQ(port, 6000);
  for (const char* bad : {"", ":5555", "host:", "host:abc", "host:0", "host:70000", "::1:5555",
                          "[::1", "[::1]5555", "host:-1", "host:123456"}) {
    error.clear();
    EXPECT_FALSE(ParseHostPort(bad, 5555, &host, &port, &error)) << bad;
    EXPECT_FALSE(error.empty()) << bad;
  }
}

TEST(AmaseBridgeMapping, OptionsAreChecked) {
  std::string error;
  EXPECT_TRUE(BridgeOptions{}.IsValid(&error)) << error;
  BridgeOptions o;
  o.rate = 0.0;
  EXPECT_FALSE(o.IsValid(&error));
  o = BridgeOptions{};
  o.min_command_interval = 0.0;
  EXPECT_FALSE(o.IsValid(&error));
  o = BridgeOptions{};
  o.frame.scale = -1.0;
  EXPECT_FALSE(o.IsValid(&error));
  o = BridgeOptions{};
  o.port = 0;
  EXPECT_FALSE(o.IsValid(&error));
}

// --- The bridge without a socket -----------------------------------------------

Message Decode(const std::string& frame) {
  FrameReader reader("test");
  reader.Feed(frame);
  ReadResult result;
  EXPECT_TRUE(reader.Next(&result));
  EXPECT_TRUE(result.ok()) << result.error;
  return result.ok() ? *result.message : Message{};
}

TEST(AmaseBridge, StopsWhenTheSessionStopsButNotBeforeItRan) {
  const sim::SimulationConfig config = LoadConvoy();
  const GeoFrame frame;
  const std::map<std::string, Vec2> at = InitialPositions(config);
  BridgeOptions options;
  options.tick = BridgeTickTiming::kNextInstant;
  options.check_scenario = false;  // Only v2 reports.
  Bridge bridge(config, options);
  std::vector<Message> commands;
  // AMASE before Play: Stopped, which must not end the run.
  bridge.Handle(Decode(SessionFrame(SimulationStatusType::kStopped, 0)), &commands);
  EXPECT_EQ(bridge.stop(), BridgeStop::kNone);
  for (int k = 0; k < 3; ++k) {
    bridge.Handle(Decode(SessionFrame(SimulationStatusType::kRunning, 500 * k)), &commands);
    bridge.Handle(Decode(StateFrame(frame, 1, true, at.at("v2"), 500 * k)), &commands);
  }
  EXPECT_EQ(bridge.summary().ticks, 2);  // t = 0 and 0.5; t = 1 waits for a later message
  EXPECT_EQ(commands.size(), 1u);        // only v2 reported, and once per second at most
  bridge.Handle(Decode(SessionFrame(SimulationStatusType::kStopped, 1500)), &commands);
  EXPECT_EQ(bridge.stop(), BridgeStop::kSessionStopped);
  EXPECT_EQ(bridge.summary().ticks, 3);
  EXPECT_EQ(bridge.summary().ExitStatus(), 0);
  // Nothing happens after the stop.
  bridge.Handle(Decode(StateFrame(frame, 1, true, at.at("v2"), 5000)), &commands);
  EXPECT_EQ(bridge.summary().ticks, 3);
}

TEST(AmaseBridge, OtherMessagesAreIgnoredAndUnknownVehiclesAreAMismatch) {
  const sim::SimulationConfig config = LoadConvoy();
  Bridge bridge(config, BridgeOptions{});
  std::vector<Message> commands;
  MissionCommand other;
  other.vehicle_id = 1;
  bridge.Handle(MakeMessage(ToObject(other)), &commands);
  EXPECT_EQ(bridge.summary().ignored, 1);
  EXPECT_FALSE(bridge.answered());
  bridge.Handle(Decode(StateFrame(GeoFrame{}, 42, true, {0, 0}, 0)), &commands);
  EXPECT_TRUE(bridge.answered());
  ASSERT_EQ(bridge.summary().mismatches.size(), 1u);
  EXPECT_NE(bridge.summary().mismatches[0].find("vehicle 42"), std::string::npos)
      << bridge.summary().mismatches[0];
  EXPECT_EQ(bridge.stop(), BridgeStop::kNone);  // Until the instant is complete.
  bridge.Handle(Decode(SessionFrame(SimulationStatusType::kRunning, 500)), &commands);
  EXPECT_EQ(bridge.stop(), BridgeStop::kScenarioMismatch);
  EXPECT_EQ(bridge.summary().ExitStatus(), 3);
  EXPECT_EQ(bridge.summary().states, 0);
  EXPECT_EQ(bridge.summary().ticks, 0);
  EXPECT_TRUE(commands.empty());
}

// --- (a) The capture -----------------------------------------------------------

// The capture is a real OpenAMASE running another scenario (TeamSearches):
// its three UAVs have ids the convoy export uses (1-3, air vehicles, as v2,
// v3, v4) but fly kilometres from the convoy's starts.  The bridge must say
// so and command nothing; the log is not created.
TEST(AmaseBridgeCapture, AnotherScenarioIsDetectedBeforeAnyCommand) {
  MTMR_REQUIRE_SHARED(capture, "amase-TeamSearches-20s.bin");
  const sim::SimulationConfig config = LoadConvoy();
  TestAmase amase;
  amase.Start([&](TestAmase* self, TcpStream* client) { self->SendInPieces(client, *capture, 7); });
  const std::string dir = TempDir("capture-mismatch");
  BridgeOptions options = TestOptions(amase.port());
  options.log_path = dir + "/run/log.jsonl";
  std::ostringstream said;
  options.messages = &said;
  BridgeSummary summary;
  const int status = RunBridge(config, options, &summary);
  const std::vector<Message>& received = amase.Join();
  for (const std::string& f : amase.failures()) ADD_FAILURE() << f;
  EXPECT_EQ(status, 3) << summary.message;
  EXPECT_EQ(summary.stop, BridgeStop::kScenarioMismatch);
  EXPECT_TRUE(received.empty());
  EXPECT_TRUE(summary.commands.empty());
  EXPECT_EQ(summary.ticks, 0);
  EXPECT_TRUE(summary.connected);  // It is AMASE, only not with our scenario.
  // Its three aircraft far from v2-v4; v7, v1 and v8 not reported at all
  // (the list names five, then "and 1 more").
  ASSERT_EQ(summary.mismatches.size(), 5u) << summary.message;
  EXPECT_NE(summary.message.find("AMASE vehicle 1 (v2) is first reported at t = 0.51 s"),
            std::string::npos)
      << summary.message;
  EXPECT_NE(summary.message.find("AMASE vehicle 4 (v7) is not reported by t = 0.51 s, though the "
                                 "export has it from the start"),
            std::string::npos)
      << summary.message;
  EXPECT_NE(summary.message.find("and 1 more"), std::string::npos) << summary.message;
  EXPECT_NE(summary.message.find("mtmr amase export"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir + "/run")) << "a run that never ticked left a log";
  EXPECT_EQ(said.str().find("AMASE vehicle 1 is v2"), std::string::npos) << said.str();
  std::filesystem::remove_all(dir);
}

// The same traffic with the scenario check off (and the jump check made
// blind): real OpenAMASE traffic, as v2-v4, gets valid commands.
TEST(AmaseBridgeCapture, ReplayGetsValidCommandsForTheControlledVehicles) {
  MTMR_REQUIRE_SHARED(capture, "amase-TeamSearches-20s.bin");
  const sim::SimulationConfig config = LoadConvoy();
  TestAmase amase;
  amase.Start([&](TestAmase* self, TcpStream* client) { self->SendInPieces(client, *capture, 7); });
  const std::string dir = TempDir("capture");
  BridgeOptions options = TestOptions(amase.port());
  options.log_path = dir + "/log.jsonl";
  options.check_scenario = false;
  options.mismatch_distance = 1e8;  // TeamSearches' aircraft are not near the convoy's.
  // The capture ends at 20.41 s, as a headless AMASE ends its scenario.
  options.duration = 21.0;
  BridgeSummary summary;
  const int status = RunBridge(config, options, &summary);
  const std::vector<Message>& received = amase.Join();
  for (const std::string& f : amase.failures()) ADD_FAILURE() << f;

  EXPECT_EQ(status, 0) << summary.message;
  EXPECT_EQ(summary.stop, BridgeStop::kScenarioEnd) << summary.message;
  EXPECT_EQ(summary.frames.Total(), 0);
  EXPECT_EQ(summary.invalid, 0);
  EXPECT_EQ(summary.messages, 153);
  // SessionStatus every 0.5 s from 0.51 s to 20.41 s: one tick per 0.5 s.
  EXPECT_GE(summary.ticks, 36);
  EXPECT_LE(summary.ticks, 42);
  ASSERT_EQ(received.size(), summary.commands.size());
  ASSERT_GE(received.size(), 3u);
  std::map<int64_t, int> per_vehicle;
  for (size_t i = 0; i < received.size(); ++i) {
    int64_t vehicle = 0;
    const std::optional<Vec2> p = CommandedPoint(received[i], options.frame, &vehicle);
    ASSERT_TRUE(p.has_value()) << received[i];
    const SentCommand& sent = summary.commands[i];
    EXPECT_EQ(received[i], sent.message);
    EXPECT_EQ(vehicle, sent.amase_id);
    EXPECT_TRUE(vehicle >= 1 && vehicle <= 3) << vehicle;  // v7 (4) never reported
    EXPECT_LT(Norm(*p - sent.goal), 1.0);
    ++per_vehicle[vehicle];
    const std::optional<MissionCommand> command = As<MissionCommand>(received[i].object);
    EXPECT_EQ(command->status, CommandStatusType::kApproved);
    EXPECT_EQ(command->first_waypoint, 1);
    EXPECT_EQ(command->waypoint_list[0].next_waypoint, 1);
    // The vehicle keeps its altitude (vehicle 3 flies at 2500 m).
    EXPECT_FLOAT_EQ(command->waypoint_list[0].altitude, vehicle == 3 ? 2500.0f : 500.0f);
  }
  EXPECT_EQ(per_vehicle.size(), 3u);
  for (const auto& [vehicle, n] : per_vehicle) EXPECT_LE(n, 21) << vehicle;  // 20 s, 1 s apart
  // The log: one JSON line per tick, with the goals of the controlled vehicles.
  std::ifstream log(options.log_path);
  std::string line;
  int lines = 0;
  size_t logged = 0;
  while (std::getline(log, line)) {
    const nlohmann::json doc = nlohmann::json::parse(line);
    EXPECT_EQ(doc["tick"].get<int>(), lines);
    // Every command sent is in the line of its tick, in the order sent.
    for (const nlohmann::json& c : doc["commands"]) {
      ASSERT_LT(logged, received.size());
      const SentCommand& sent = summary.commands[logged];
      EXPECT_EQ(c["tick"].get<int>(), lines);
      EXPECT_EQ(c["vehicle"].get<std::string>(), sent.vehicle);
      EXPECT_EQ(c["amase_id"].get<int64_t>(), sent.amase_id);
      EXPECT_EQ(c["command_id"].get<int64_t>(), sent.command_id);
      EXPECT_EQ(c["type"].get<std::string>(), "MissionCommand");
      std::ostringstream printed;
      printed << received[logged];
      EXPECT_EQ(c["lmcp"].get<std::string>(), printed.str());
      ++logged;
    }
    EXPECT_TRUE(doc["goals"].contains("v2"));
    EXPECT_TRUE(doc["positions"].contains("v2"));
    EXPECT_TRUE(doc["positions"].contains("v1"));  // scripted (AMASE has no v1)
    // v7 (controlled) never reported: planned for at its start.
    const Vec2 v7 = config.vehicles[config.FindVehicle("v7")].start;
    EXPECT_EQ(doc["positions"]["v7"]["p"], nlohmann::json::array({v7.x, v7.y}));
    ++lines;
  }
  EXPECT_EQ(lines, summary.ticks);
  EXPECT_EQ(logged, received.size());
  std::filesystem::remove_all(dir);
}

// --- (b) A synthetic AMASE flying the convoy scenario ---------------------------

TEST(AmaseBridgeSynthetic, CommandsTakeTheVehiclesToTheControllersGoals) {
  const sim::SimulationConfig config = LoadConvoy();
  const GeoFrame frame;  // The export's defaults.
  const std::map<std::string, Vec2> at = InitialPositions(config);
  Bridge ids(config, BridgeOptions{});
  constexpr int kFrames = 7;  // t = 0, 0.5, ..., 3 s
  TestAmase amase;
  amase.Start([&](TestAmase* self, TcpStream* client) {
    for (int k = 0; k < kFrames; ++k) {
      std::string bytes = SessionFrame(SimulationStatusType::kRunning, 500 * k);
      for (const sim::VehicleSpec& v : config.vehicles) {
        if (v.appear_time > 0.5 * k) continue;  // AMASE creates the intruders later.
        bytes += StateFrame(frame, ids.AmaseId(v.id), v.controlled, at.at(v.id), 500 * k);
      }
      self->Send(client, bytes);
    }
  });
  const std::string dir = TempDir("synthetic");
  BridgeOptions options = TestOptions(amase.port());
  options.log_path = dir + "/log.jsonl";
  options.duration = 3.5;  // The last frame is at 3 s: AMASE ends the scenario.
  BridgeSummary summary;
  const int status = RunBridge(config, options, &summary);
  const std::vector<Message>& received = amase.Join();
  for (const std::string& f : amase.failures()) ADD_FAILURE() << f;
  EXPECT_EQ(status, 0) << summary.message;
  EXPECT_EQ(summary.stop, BridgeStop::kScenarioEnd) << summary.message;
  EXPECT_EQ(summary.ticks, kFrames);  // the last one when AMASE closed
  EXPECT_EQ(summary.states, kFrames * 6);  // all but the intruders

  // The same ticks on our own controller, from the exact positions.
  sim::Controller controller(config);
  std::vector<std::map<std::string, Vec2>> goals;
  for (int k = 0; k < kFrames; ++k) {
    sim::WorldState world;
    world.time = 0.5 * k;
    for (const sim::VehicleSpec& v : config.vehicles) {
      sim::EntityState e;
      e.id = v.id;
      e.position = at.at(v.id);
      e.present = v.appear_time <= world.time;
      world.entities.push_back(e);
    }
    goals.push_back(controller.Step(world).goals);
  }
  ASSERT_EQ(received.size(), summary.commands.size());
  std::set<int64_t> commanded;
  for (size_t i = 0; i < received.size(); ++i) {
    int64_t vehicle = 0;
    const std::optional<Vec2> p = CommandedPoint(received[i], frame, &vehicle);
    ASSERT_TRUE(p.has_value()) << received[i];
    const SentCommand& sent = summary.commands[i];
    ASSERT_GE(vehicle, 1);
    ASSERT_LE(vehicle, 4) << "only the controlled vehicles are commanded";
    EXPECT_EQ(ids.AmaseId(sent.vehicle), vehicle);
    ASSERT_LT(sent.tick, kFrames);
    const Vec2 expected = goals[sent.tick].at(sent.vehicle);
    EXPECT_LT(Norm(*p - expected), 1.0)
        << sent.vehicle << " tick " << sent.tick << ": " << p->x << "," << p->y << " vs "
        << expected.x << "," << expected.y;
    commanded.insert(vehicle);
  }
  EXPECT_EQ(commanded, (std::set<int64_t>{1, 2, 3, 4}));
  // The first tick commands every controlled vehicle.
  for (int64_t id = 1; id <= 4; ++id) {
    bool first = false;
    for (const SentCommand& c : summary.commands) first = first || (c.tick == 0 && c.amase_id == id);
    EXPECT_TRUE(first) << id;
  }
  // The log has the controller's goals of every tick.
  std::ifstream log(options.log_path);
  std::string line;
  int k = 0;
  while (std::getline(log, line)) {
    ASSERT_LT(k, kFrames);
    const nlohmann::json doc = nlohmann::json::parse(line);
    EXPECT_NEAR(doc["time"].get<double>(), 0.5 * k, 1e-9);
    for (const auto& [id, p] : goals[k]) {
      EXPECT_NEAR(doc["goals"][id][0].get<double>(), p.x, 1.0) << id;
      EXPECT_NEAR(doc["goals"][id][1].get<double>(), p.y, 1.0) << id;
    }
    ++k;
  }
  EXPECT_EQ(k, kFrames);
  std::filesystem::remove_all(dir);
}

// --- (c) Rate limiting ------------------------------------------------------------

TEST(AmaseBridgeSynthetic, ManyStatesDoNotFloodTheSimulator) {
  const sim::SimulationConfig config = LoadConvoy();
  const GeoFrame frame;
  const std::map<std::string, Vec2> at = InitialPositions(config);
  Bridge ids(config, BridgeOptions{});
  constexpr int kStepMs = 50;
  constexpr int kFrames = 121;  // 6 s of states at 20 Hz ...
  constexpr int kRepeats = 30;  // ... after 30 copies of the t = 0 frame.
  TestAmase amase;
  amase.Start([&](TestAmase* self, TcpStream* client) {
    std::string bytes;
    for (int k = -kRepeats; k < kFrames; ++k) {
      const int64_t t = std::max(0, k) * kStepMs;
      bytes += SessionFrame(SimulationStatusType::kRunning, t);
      for (const sim::VehicleSpec& v : config.vehicles) {
        if (v.appear_time > 0.0) continue;  // The intruders appear later.
        // Everything drifts east at 12 m/s, so the goals keep moving.
        const Vec2 p = at.at(v.id) + Vec2{12.0 * t / 1000.0, 0.0};
        bytes += StateFrame(frame, ids.AmaseId(v.id), v.controlled, p, t);
      }
    }
    self->Send(client, bytes);  // All at once.
  });
  BridgeOptions options = TestOptions(amase.port());
  options.duration = 6.5;
  options.rate = 2.0;
  options.min_command_interval = 1.0;
  options.resend_distance = 0.5;
  BridgeSummary summary;
  const int status = RunBridge(config, options, &summary);
  const std::vector<Message>& received = amase.Join();
  for (const std::string& f : amase.failures()) ADD_FAILURE() << f;
  EXPECT_EQ(status, 0) << summary.message;
  const double seconds = (kFrames - 1) * kStepMs / 1000.0;  // 6
  EXPECT_LE(summary.ticks, static_cast<int>(seconds * options.rate) + 1);
  EXPECT_GE(summary.ticks, static_cast<int>(seconds * options.rate) - 1);
  EXPECT_EQ(received.size(), summary.commands.size());
  std::map<int64_t, std::vector<double>> times;
  for (const SentCommand& c : summary.commands) times[c.amase_id].push_back(c.time);
  EXPECT_EQ(times.size(), 4u);
  for (const auto& [vehicle, t] : times) {
    EXPECT_LE(static_cast<int>(t.size()), static_cast<int>(seconds / 1.0) + 1) << vehicle;
    EXPECT_GE(t.size(), 2u) << vehicle << ": moving goals are re-sent";
    for (size_t i = 1; i < t.size(); ++i) EXPECT_GE(t[i] - t[i - 1], 1.0 - 1e-9) << vehicle;
  }
}

TEST(AmaseBridgeSynthetic, UnchangedGoalsAreResentOnlyAfterThePeriod) {
  const sim::SimulationConfig config = LoadConvoy();
  const GeoFrame frame;
  BridgeOptions options;
  options.resend_period = 2.0;
  options.resend_distance = 1e6;  // goals never "move"
  options.check_scenario = false;  // Only v7 reports.
  Bridge bridge(config, options);
  std::vector<Message> commands;
  for (int k = 0; k <= 10; ++k) {  // t = 0 .. 5 s
    bridge.Handle(Decode(SessionFrame(SimulationStatusType::kRunning, 500 * k)), &commands);
    bridge.Handle(Decode(StateFrame(frame, 4, true, config.vehicles[config.FindVehicle("v7")].start, 500 * k)), &commands);
  }
  // v7 commanded at t = 0, 2, 4 (the t = 5 tick waits for a later message).
  ASSERT_EQ(bridge.summary().commands.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(bridge.summary().commands[i].vehicle, "v7");
    EXPECT_NEAR(bridge.summary().commands[i].time, 2.0 * i, 1e-9);
  }
}

TEST(AmaseBridgeSynthetic, LoiterCommands) {
  const sim::SimulationConfig config = LoadConvoy();
  BridgeOptions options;
  options.command = BridgeCommandKind::kLoiter;
  options.loiter_radius = 120.0;
  options.check_scenario = false;  // Only v7 reports.
  Bridge bridge(config, options);
  std::vector<Message> commands;
  bridge.Handle(Decode(StateFrame(GeoFrame{}, 4, true, config.vehicles[config.FindVehicle("v7")].start, 0)), &commands);
  bridge.Handle(Decode(SessionFrame(SimulationStatusType::kRunning, 500)), &commands);
  ASSERT_EQ(commands.size(), 1u);
  const std::optional<VehicleActionCommand> command = As<VehicleActionCommand>(commands[0].object);
  ASSERT_TRUE(command.has_value()) << commands[0];
  EXPECT_EQ(command->vehicle_id, 4);
  ASSERT_EQ(command->vehicle_action_list.size(), 1u);
  const std::optional<LoiterAction> loiter = As<LoiterAction>(command->vehicle_action_list[0]);
  ASSERT_TRUE(loiter.has_value());
  EXPECT_FLOAT_EQ(loiter->radius, 120.0f);
  EXPECT_EQ(loiter->duration, -1);
  const Vec2 centre = GeoFrame{}.FromGeo({loiter->location->latitude, loiter->location->longitude});
  EXPECT_LT(Norm(centre - bridge.summary().goals.at("v7")), 1.0);
  // Re-encodes: a valid LMCP frame.
  std::string error;
  FrameReader reader("again");
  reader.Feed(EncodeFrame(commands[0]));
  ReadResult result;
  ASSERT_TRUE(reader.Next(&result));
  EXPECT_TRUE(result.ok()) << result.error;
}

// --- Connection policy --------------------------------------------------------------

TEST(AmaseBridgeConnection, RefusedIsExitOne) {
  const sim::SimulationConfig config = LoadConvoy();
  BridgeSummary summary;
  EXPECT_EQ(RunBridge(config, TestOptions(FreePort()), &summary), 1);
  EXPECT_EQ(summary.stop, BridgeStop::kConnectFailed);
  EXPECT_NE(summary.message.find("cannot connect"), std::string::npos) << summary.message;
}

TEST(AmaseBridgeConnection, ClosedWithoutAnswerIsExitOne) {
  const sim::SimulationConfig config = LoadConvoy();
  TestAmase amase;
  amase.Start([](TestAmase*, TcpStream*) {});
  std::ostringstream said;
  BridgeOptions options = TestOptions(amase.port());
  options.messages = &said;
  BridgeSummary summary;
  EXPECT_EQ(RunBridge(config, options, &summary), 1);
  amase.Join();
  EXPECT_EQ(summary.stop, BridgeStop::kNoAnswer) << summary.message;
  EXPECT_FALSE(summary.connected);
  EXPECT_FALSE(summary.ran());
  EXPECT_EQ(said.str().find("connected to AMASE"), std::string::npos) << said.str();
}

// A peer that accepts and sends only things that are not AMASE's answer
// (garbage, a command) is not "connected"; the answer timeout ends the run
// with nothing written.
TEST(AmaseBridgeConnection, PeerThatNeverAnswersIsExitOneAndLeavesNothing) {
  const sim::SimulationConfig config = LoadConvoy();
  TestAmase amase;
  amase.Start(
      [](TestAmase* self, TcpStream* client) {
        MissionCommand other;
        self->Send(client, "HTTP/1.0 200 OK\r\n\r\n" + EncodeFrame(MakeMessage(ToObject(other))));
        self->Hold(client, 10000);  // Until the bridge gives up.
      },
      AfterScript::kKeepOpen);
  const std::string dir = TempDir("no-answer");
  std::ostringstream said;
  BridgeOptions options = TestOptions(amase.port());
  options.answer_timeout = 0.5;
  options.idle_timeout = 0.0;  // Only the answer timeout can end it.
  options.log_path = dir + "/out/log.jsonl";
  options.messages = &said;
  BridgeSummary summary;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(RunBridge(config, options, &summary), 1);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  amase.Join();
  EXPECT_EQ(summary.stop, BridgeStop::kNoAnswer) << summary.message;
  EXPECT_NE(summary.message.find("sent no SessionStatus or vehicle state"), std::string::npos)
      << summary.message;
  EXPECT_GE(seconds, 0.5);
  EXPECT_LT(seconds, 5.0);
  EXPECT_FALSE(summary.connected);
  EXPECT_EQ(summary.ignored, 1);
  EXPECT_EQ(summary.frames.garbage, 1);
  EXPECT_NE(said.str().find("TCP connection to 127.0.0.1:"), std::string::npos) << said.str();
  EXPECT_EQ(said.str().find("connected to AMASE"), std::string::npos) << said.str();
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
  std::filesystem::remove_all(dir);
}

// "connected" comes with AMASE's first SessionStatus, not with the TCP accept.
TEST(AmaseBridgeConnection, ConnectedOnlyOnceAmaseAnswers) {
  const sim::SimulationConfig config = LoadConvoy();
  const std::map<std::string, Vec2> at = InitialPositions(config);
  TestAmase amase;
  amase.Start([&](TestAmase* self, TcpStream* client) {
    self->Hold(client, 300);
    self->Send(client, SessionFrame(SimulationStatusType::kRunning, 0));
    self->Hold(client, 300);
    SendV2States(self, client, at, 0, 2);
  });
  std::ostringstream said;
  BridgeOptions options = PartialOptions(amase.port());
  options.duration = 1.0;
  options.messages = &said;
  BridgeSummary summary;
  EXPECT_EQ(RunBridge(config, options, &summary), 0) << summary.message;
  amase.Join();
  EXPECT_TRUE(summary.connected);
  const std::string text = said.str();
  const size_t open = text.find("TCP connection to");
  const size_t connected = text.find("connected to AMASE at 127.0.0.1:");
  const size_t running = text.find("AMASE session running");
  ASSERT_NE(open, std::string::npos) << text;
  ASSERT_NE(connected, std::string::npos) << text;
  EXPECT_LT(open, connected);
  EXPECT_LT(connected, running) << text;
}

// --wait: the bridge starts first; AMASE comes up 1.5 s later on the port.
TEST(AmaseBridgeConnection, WaitRetriesUntilAmaseIsUp) {
  const sim::SimulationConfig config = LoadConvoy();
  const std::map<std::string, Vec2> at = InitialPositions(config);
  const int port = FreePort();
  std::unique_ptr<TestAmase> amase;
  std::thread starter([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    amase = std::make_unique<TestAmase>(port);
    amase->Start([&](TestAmase* self, TcpStream* client) { SendV2States(self, client, at, 0, 2); });
  });
  std::ostringstream said;
  const BridgeOptions options = WaitingOptions(port, &said);
  BridgeSummary summary;
  const int status = RunBridge(config, options, &summary);
  starter.join();
  ASSERT_NE(amase, nullptr);
  amase->Join();
  EXPECT_EQ(status, 0) << summary.message;
  EXPECT_EQ(summary.stop, BridgeStop::kScenarioEnd) << summary.message;
  EXPECT_TRUE(summary.connected);
  EXPECT_NE(said.str().find("waiting up to 20.00 s for AMASE at 127.0.0.1:"), std::string::npos)
      << said.str();
}

TEST(AmaseBridgeConnection, WaitGivesUpWithExitOne) {
  const sim::SimulationConfig config = LoadConvoy();
  BridgeOptions options = TestOptions(FreePort());
  options.wait = 1.0;
  BridgeSummary summary;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(RunBridge(config, options, &summary), 1);
  EXPECT_GE(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  EXPECT_EQ(summary.stop, BridgeStop::kConnectFailed);
  EXPECT_NE(summary.message.find("retried for 1.00 s"), std::string::npos) << summary.message;
}

// A peer that closes before answering is retried while --wait lasts: here
// the first AMASE on the port hangs up at once, the second one answers.
TEST(AmaseBridgeConnection, ClosedBeforeAnswerIsRetriedWhileWaiting) {
  const sim::SimulationConfig config = LoadConvoy();
  const std::map<std::string, Vec2> at = InitialPositions(config);
  const int port = FreePort();
  auto first = std::make_unique<TestAmase>(port);
  first->Start([](TestAmase*, TcpStream*) {});
  std::unique_ptr<TestAmase> second;
  std::thread restarter([&] {
    first->Join();
    first.reset();  // Stops listening.
    second = std::make_unique<TestAmase>(port);
    second->Start([&](TestAmase* self, TcpStream* client) { SendV2States(self, client, at, 0, 2); });
  });
  std::ostringstream said;
  const BridgeOptions options = WaitingOptions(port, &said);
  BridgeSummary summary;
  const int status = RunBridge(config, options, &summary);
  restarter.join();
  ASSERT_NE(second, nullptr);
  second->Join();
  EXPECT_EQ(status, 0) << summary.message << "\n" << said.str();
  EXPECT_EQ(summary.stop, BridgeStop::kScenarioEnd);
  EXPECT_NE(said.str().find("closed the connection before AMASE answered; retrying"),
            std::string::npos)
      << said.str();
}

// AMASE silent after it answered: --idle-timeout ends the run with status 1.
TEST(AmaseBridgeConnection, IdleAfterAnswerIsExitOne) {
  const sim::SimulationConfig config = LoadConvoy();
  const std::map<std::string, Vec2> at = InitialPositions(config);
  TestAmase amase;
  amase.Start(
      [&](TestAmase* self, TcpStream* client) {
        self->Send(client, StateFrame(GeoFrame{}, 1, true, at.at("v2"), 0));
        self->Hold(client, 10000);
      },
      AfterScript::kKeepOpen);
  BridgeOptions options = PartialOptions(amase.port());
  options.idle_timeout = 0.5;
  BridgeSummary summary;
  EXPECT_EQ(RunBridge(config, options, &summary), 1);
  amase.Join();
  EXPECT_EQ(summary.stop, BridgeStop::kIdleTimeout) << summary.message;
  EXPECT_TRUE(summary.connected);
}

TEST(AmaseBridgeConnection, InterruptIsExit130) {
  const sim::SimulationConfig config = LoadConvoy();
  std::atomic<bool> stop{false};
  TestAmase amase;
  amase.Start(
      [&](TestAmase* self, TcpStream* client) {
        self->Send(client, SessionFrame(SimulationStatusType::kRunning, 0));
        self->Hold(client, 300);
        stop.store(true);
        self->Hold(client, 10000);
      },
      AfterScript::kKeepOpen);
  BridgeOptions options = TestOptions(amase.port());
  options.stop = &stop;
  BridgeSummary summary;
  EXPECT_EQ(RunBridge(config, options, &summary), 130);
  amase.Join();
  EXPECT_EQ(summary.stop, BridgeStop::kInterrupted);
}

// AMASE killed mid-run: the ticks so far are logged, the status is 1.
TEST(AmaseBridgeConnection, ClosingBeforeTheEndIsExitOne) {
  const sim::SimulationConfig config = LoadConvoy();
  const std::map<std::string, Vec2> at = InitialPositions(config);
  TestAmase amase;
  amase.Start([&](TestAmase* self, TcpStream* client) { SendV2States(self, client, at, 0, 3); });
  const std::string dir = TempDir("early-close");
  BridgeOptions options = PartialOptions(amase.port());
  options.duration = 60.0;
  options.log_path = dir + "/log.jsonl";
  BridgeSummary summary;
  EXPECT_EQ(RunBridge(config, options, &summary), 1);
  amase.Join();
  EXPECT_EQ(summary.stop, BridgeStop::kConnectionClosed);
  EXPECT_EQ(summary.ticks, 4);
  EXPECT_NE(summary.message.find("AMASE closed the connection at t = 1.50 s, before the "
                                 "scenario's end at 60.00 s"),
            std::string::npos)
      << summary.message;
  std::ifstream log(options.log_path);
  int lines = 0;
  for (std::string line; std::getline(log, line);) ++lines;
  EXPECT_EQ(lines, 4);
  std::filesystem::remove_all(dir);
}

// Headless AMASE exits at its scenario duration without a Stopped status:
// the connection closing within kEndTolerance of the duration is a normal
// end; so is AMASE's time reaching it while the connection stays open.
TEST(AmaseBridgeConnection, ReachingTheDurationIsExitZero) {
  const sim::SimulationConfig config = LoadConvoy();
  const std::map<std::string, Vec2> at = InitialPositions(config);
  for (const bool stays_open : {false, true}) {
    TestAmase amase;
    amase.Start(
        [&](TestAmase* self, TcpStream* client) {
          // Closed: the last state at 4.5 s of 5; open: states up to 5 s.
          SendV2States(self, client, at, 0, stays_open ? 10 : 9);
          if (stays_open) self->Hold(client, 10000);
        },
        stays_open ? AfterScript::kKeepOpen : AfterScript::kHalfClose);
    BridgeOptions options = PartialOptions(amase.port());
    options.duration = 5.0;
    BridgeSummary summary;
    EXPECT_EQ(RunBridge(config, options, &summary), 0) << stays_open << ": " << summary.message;
    amase.Join();
    EXPECT_EQ(summary.stop, BridgeStop::kScenarioEnd) << stays_open << ": " << summary.message;
    EXPECT_EQ(summary.ticks, 10) << stays_open;  // 0, 0.5, ..., 4.5 s
    EXPECT_NE(summary.message.find("the scenario's end was reached"), std::string::npos)
        << summary.message;
  }
}

// A Stopped status at the duration (a GUI AMASE) is the scenario's end too.
TEST(AmaseBridge, StoppedAtTheDurationIsTheScenarioEnd) {
  const sim::SimulationConfig config = LoadConvoy();
  BridgeOptions options;
  options.duration = 3.0;
  options.check_scenario = false;  // Only v2 reports.
  Bridge bridge(config, options);
  std::vector<Message> commands;
  bridge.Handle(Decode(SessionFrame(SimulationStatusType::kRunning, 0)), &commands);
  bridge.Handle(Decode(StateFrame(GeoFrame{}, 1, true, InitialPositions(config).at("v2"), 0)),
                &commands);
  bridge.Handle(Decode(SessionFrame(SimulationStatusType::kStopped, 2500)), &commands);
  EXPECT_EQ(bridge.stop(), BridgeStop::kScenarioEnd) << bridge.summary().message;
  EXPECT_EQ(bridge.summary().ExitStatus(), 0);
}

TEST(AmaseBridgeConnection, MaxTicksIsExitZero) {
  const sim::SimulationConfig config = LoadConvoy();
  const std::map<std::string, Vec2> at = InitialPositions(config);
  TestAmase amase;
  amase.Start([&](TestAmase* self, TcpStream* client) { SendV2States(self, client, at, 0, 9); });
  BridgeOptions options = PartialOptions(amase.port());
  options.max_ticks = 3;
  BridgeSummary summary;
  EXPECT_EQ(RunBridge(config, options, &summary), 0);
  amase.Join();
  EXPECT_EQ(summary.stop, BridgeStop::kMaxTicks);
  EXPECT_EQ(summary.ticks, 3);
}

// --- (e) Another scenario in AMASE -------------------------------------------------

// One instant of the convoy as the export places it at that time (the
// vehicles that exist by then, ExportedPositions), with `change` applied to
// vehicle `id`'s frame (its position moved by `offset`, its kind swapped).
std::vector<Message> ConvoyInstant(const sim::SimulationConfig& config, int64_t time_ms,
                                   const std::string& changed, Vec2 offset, bool swap_kind) {
  const std::map<std::string, Vec2> at = ExportedPositions(config, time_ms / 1000.0);
  Bridge ids(config, BridgeOptions{});
  std::vector<Message> messages = {Decode(SessionFrame(SimulationStatusType::kRunning, time_ms))};
  for (const sim::VehicleSpec& v : config.vehicles) {
    if (v.appear_time > time_ms / 1000.0) continue;  // Not created yet.
    const bool change = v.id == changed;
    const bool air = change && swap_kind ? !v.controlled : v.controlled;
    messages.push_back(Decode(StateFrame(GeoFrame{}, ids.AmaseId(v.id), air,
                                         at.at(v.id) + (change ? offset : Vec2{0, 0}), time_ms)));
  }
  return messages;
}

BridgeSummary Feed(const sim::SimulationConfig& config, const BridgeOptions& options,
                   const std::vector<Message>& messages, std::vector<Message>* commands) {
  Bridge bridge(config, options);
  for (const Message& m : messages) bridge.Handle(m, commands);
  bridge.Finish();
  return bridge.summary();
}

TEST(AmaseBridgeMismatch, TheExportedScenarioPasses) {
  const sim::SimulationConfig config = LoadConvoy();
  // 20 m off is within the tolerance (30 m).
  std::vector<Message> messages = ConvoyInstant(config, 0, "v2", {20, 0}, false);
  messages.push_back(Decode(SessionFrame(SimulationStatusType::kRunning, 500)));
  std::vector<Message> commands;
  const BridgeSummary summary = Feed(config, BridgeOptions{}, messages, &commands);
  EXPECT_TRUE(summary.mismatches.empty()) << summary.mismatches[0];
  EXPECT_EQ(summary.ticks, 2);       // 0 and, at the end of the stream, 0.5 s
  EXPECT_EQ(commands.size(), 4u);    // one per controlled vehicle
}

// --tick complete (the default): an instant in which every vehicle of the
// previous one has reported ticks on its last state, so its commands leave
// before AMASE's next instant; --tick next waits for that instant's first
// message.  A vehicle that stays silent makes the instant wait (fallback).
TEST(AmaseBridge, ACompleteInstantTicksAtOnceElseAtTheNextInstant) {
  const sim::SimulationConfig config = LoadConvoy();
  Bridge ids(config, BridgeOptions{});
  const int64_t v7 = ids.AmaseId("v7");
  for (const BridgeTickTiming timing : {BridgeTickTiming::kComplete, BridgeTickTiming::kNextInstant}) {
    SCOPED_TRACE(BridgeTickTimingName(timing));
    const bool complete = timing == BridgeTickTiming::kComplete;
    BridgeOptions options;
    options.tick = timing;
    options.min_command_interval = 0.5;  // a command every tick
    options.resend_period = 0.5;
    Bridge bridge(config, options);
    std::vector<Message> commands;
    // The first instant has nothing to compare with: it ticks with the
    // first message of the next one, whatever the timing.
    for (const Message& m : ConvoyInstant(config, 0, "", {}, false)) bridge.Handle(m, &commands);
    EXPECT_EQ(bridge.summary().ticks, 0);
    const std::vector<Message> second = ConvoyInstant(config, 500, "", {}, false);
    for (size_t i = 0; i < second.size(); ++i) {
      commands.clear();
      bridge.Handle(second[i], &commands);
      if (i == 0) {
        EXPECT_EQ(bridge.summary().ticks, 1);
        EXPECT_EQ(commands.size(), 4u);  // t = 0: one per controlled vehicle
      } else if (i + 1 < second.size()) {
        EXPECT_EQ(bridge.summary().ticks, 1) << i;
        EXPECT_TRUE(commands.empty()) << i;
      }
    }
    // The last state of t = 0.5: complete ticks now, next does not.
    EXPECT_EQ(bridge.summary().ticks, complete ? 2 : 1);
    EXPECT_EQ(commands.size(), complete ? 4u : 0u);
    // t = 1 without v7's state: no instant is complete, so t = 1 ticks
    // with the next instant's first message under either timing.
    std::vector<Message> third = ConvoyInstant(config, 1000, "", {}, false);
    for (const Message& m : third) {
      if (m.object.type == lmcp::kAirVehicleStateType && lmcp::As<lmcp::AirVehicleState>(m.object)->id == v7)
        continue;
      bridge.Handle(m, &commands);
    }
    EXPECT_EQ(bridge.summary().ticks, 2);
    commands.clear();
    bridge.Handle(Decode(SessionFrame(SimulationStatusType::kRunning, 1500)), &commands);
    EXPECT_EQ(bridge.summary().ticks, 3);
    EXPECT_EQ(bridge.summary().time, 1.5);
  }
}

TEST(AmaseBridgeMismatch, FarPositionsOtherKindsAndUnknownIdsStopBeforeAnyCommand) {
  const sim::SimulationConfig config = LoadConvoy();
  struct Case {
    std::string vehicle;
    Vec2 offset;
    bool swap_kind;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"v2", {400, 0}, false, "AMASE vehicle 1 (v2) is first reported at t = 0.00 s"},
      {"v2", {0, 40}, false, "AMASE vehicle 1 (v2) is first reported at t = 0.00 s at (250, 1127) m, 40 AMASE m"},
      {"v8", {0, -2000}, false, "AMASE vehicle 8 (v8) is first reported"},
      {"v1", {-35, 0}, false, "AMASE vehicle 5 (v1) is first reported"},
      {"v3", {0, 0}, true, "AMASE vehicle 2 (v3) is reported as an entity (EntityState)"},
      {"v1", {0, 0}, true, "AMASE vehicle 5 (v1) is reported as an air vehicle"},
  };
  for (const Case& c : cases) {
    std::vector<Message> messages = ConvoyInstant(config, 0, c.vehicle, c.offset, c.swap_kind);
    messages.push_back(Decode(SessionFrame(SimulationStatusType::kRunning, 500)));
    std::vector<Message> commands;
    const BridgeSummary summary = Feed(config, BridgeOptions{}, messages, &commands);
    EXPECT_EQ(summary.stop, BridgeStop::kScenarioMismatch) << c.vehicle;
    EXPECT_EQ(summary.ExitStatus(), 3);
    EXPECT_EQ(summary.ticks, 0) << c.vehicle;
    EXPECT_TRUE(commands.empty()) << c.vehicle;
    EXPECT_NE(summary.message.find(c.expected), std::string::npos) << summary.message;
  }
  // A bridge that joins at t = 10 s compares with where the export's motion
  // puts the vehicles then: v2 250 m along its heading passes (with 5 % of
  // those 250 m more tolerance: 42 m), v2 at its start does not.
  std::vector<Message> commands;
  for (const double off : {0.0, 40.0, 50.0, -250.0}) {
    SCOPED_TRACE(off);
    const Vec2 along = off * Vec2{std::cos(-2.618), std::sin(-2.618)};
    std::vector<Message> later = ConvoyInstant(config, 10000, "v2", along, false);
    later.push_back(Decode(SessionFrame(SimulationStatusType::kRunning, 10500)));
    const BridgeSummary summary = Feed(config, BridgeOptions{}, later, &commands);
    EXPECT_EQ(summary.mismatches.empty(), off >= 0.0 && off <= 40.0) << summary.message;
  }
}

// The live case of issue 28: AMASE runs the convoy mission moved by 150 m
// (less than the old 300 m tolerance).  It is caught from the first
// instant: status 3, nothing commanded, nothing written.
TEST(AmaseBridgeMismatch, AMissionMovedBy150MetresStopsBeforeAnyCommand) {
  const sim::SimulationConfig config = LoadConvoy();
  Bridge ids(config, BridgeOptions{});
  TestAmase amase;
  amase.Start([&](TestAmase* self, TcpStream* client) {
    for (int k = 0; k < 4; ++k) {
      std::string bytes = SessionFrame(SimulationStatusType::kRunning, 510 + 500 * k);
      for (const sim::VehicleSpec& v : config.vehicles) {
        if (v.appear_time > 0.0) continue;
        bytes += StateFrame(GeoFrame{}, ids.AmaseId(v.id), v.controlled,
                            ExportedPositions(config, 0.51 + 0.5 * k).at(v.id) + Vec2{150, 0},
                            510 + 500 * k);
      }
      self->Send(client, bytes);
    }
  });
  const std::string dir = TempDir("moved-mission");
  BridgeOptions options = TestOptions(amase.port());
  options.log_path = dir + "/run/log.jsonl";
  options.summary_path = dir + "/run/summary.json";
  BridgeSummary summary;
  const int status = RunBridge(config, options, &summary);
  const std::vector<Message>& received = amase.Join();
  EXPECT_EQ(status, 3) << summary.message;
  EXPECT_EQ(summary.stop, BridgeStop::kScenarioMismatch);
  EXPECT_TRUE(received.empty());
  EXPECT_EQ(summary.ticks, 0);
  EXPECT_NE(summary.message.find("no command was sent"), std::string::npos) << summary.message;
  EXPECT_NE(summary.message.find("AMASE vehicle 1 (v2) is first reported at t = 0.51 s at (389, "
                                 "1080) m, 150 AMASE m from where the export puts it then, (239, "
                                 "1080) m (allowed: 30 m + 5 % of the 13 m it has moved)"),
            std::string::npos)
      << summary.message;
  EXPECT_FALSE(std::filesystem::exists(dir + "/run"));
  std::filesystem::remove_all(dir);
}

// Vehicles the export has that AMASE does not report (another mission with
// fewer vehicles) are caught at the end of the first instant, before any
// command; one the export creates later, by its appear time + 1 s.  An
// intruder AMASE reports before the export creates it is caught at once.
TEST(AmaseBridgeMismatch, MissingAndEarlyVehiclesAreAMismatch) {
  sim::SimulationConfig config = LoadConvoy();
  {  // v8 (the station) missing from the first instant.
    std::vector<Message> messages;
    for (const Message& m : ConvoyInstant(config, 0, "", {}, false)) {
      if (m.object.type == lmcp::kEntityStateType && As<EntityState>(m.object)->id == 8) continue;
      messages.push_back(m);
    }
    messages.push_back(Decode(SessionFrame(SimulationStatusType::kRunning, 500)));
    std::vector<Message> commands;
    const BridgeSummary summary = Feed(config, BridgeOptions{}, messages, &commands);
    EXPECT_EQ(summary.stop, BridgeStop::kScenarioMismatch);
    EXPECT_EQ(summary.ticks, 0);
    EXPECT_TRUE(commands.empty());
    EXPECT_NE(summary.message.find("AMASE vehicle 8 (v8) is not reported by t = 0.00 s, though "
                                   "the export has it from the start"),
              std::string::npos)
        << summary.message;
  }
  {  // A status without states (a GUI AMASE before Play) is no instant to judge.
    std::vector<Message> messages = {Decode(SessionFrame(SimulationStatusType::kStopped, 0))};
    for (int k = 1; k <= 2; ++k) {
      const std::vector<Message> instant = ConvoyInstant(config, 500 * k, "", {}, false);
      messages.insert(messages.end(), instant.begin(), instant.end());
    }
    std::vector<Message> commands;
    const BridgeSummary summary = Feed(config, BridgeOptions{}, messages, &commands);
    EXPECT_TRUE(summary.mismatches.empty()) << summary.message;
    EXPECT_EQ(summary.ticks, 2);
  }
  // v5 created at 1.5 s (instead of 40) for a short test.
  config.vehicles[config.FindVehicle("v5")].appear_time = 1.5;
  for (const bool early : {false, true}) {
    SCOPED_TRACE(early);
    Bridge ids(config, BridgeOptions{});
    std::vector<Message> messages;
    for (int k = 0; k <= 6; ++k) {
      std::vector<Message> instant = ConvoyInstant(config, 500 * k, "", {}, false);
      for (const Message& m : instant) {
        const bool v5 = m.object.type == lmcp::kEntityStateType &&
                        As<EntityState>(m.object)->id == ids.AmaseId("v5");
        if (!v5) messages.push_back(m);
      }
      if (early && k == 0)
        messages.push_back(Decode(StateFrame(GeoFrame{}, ids.AmaseId("v5"), false,
                                             ExportedPositions(config, 1.5).at("v5"), 0)));
    }
    std::vector<Message> commands;
    const BridgeSummary summary = Feed(config, BridgeOptions{}, messages, &commands);
    EXPECT_EQ(summary.stop, BridgeStop::kScenarioMismatch);
    if (early) {
      EXPECT_EQ(summary.ticks, 0);
      EXPECT_NE(summary.message.find("AMASE vehicle 6 (v5) is first reported at t = 0.00 s, but "
                                     "the export creates it at t = 1.50 s"),
                std::string::npos)
          << summary.message;
    } else {
      EXPECT_EQ(summary.ticks, 5);  // 0 .. 2 s; the 2.5 s instant (1.5 + 1) stops.
      EXPECT_NE(summary.message.find("AMASE vehicle 6 (v5) is not reported by t = 2.50 s, though "
                                     "the export creates it at t = 1.50 s"),
                std::string::npos)
          << summary.message;
    }
  }
}

// A GUI AMASE may send configurations: a label other than the file's id for
// that number is another scenario; the file's own label is not.
TEST(AmaseBridgeMismatch, ConfigurationLabelsAreChecked) {
  const sim::SimulationConfig config = LoadConvoy();
  for (const std::string label : {"v2", "UAV 1"}) {
    lmcp::AirVehicleConfiguration air;
    air.id = 1;
    air.label = label;
    std::vector<Message> messages = {MakeMessage(ToObject(air))};
    const std::vector<Message> instant = ConvoyInstant(config, 0, "", {}, false);
    messages.insert(messages.end(), instant.begin(), instant.end());
    messages.push_back(Decode(SessionFrame(SimulationStatusType::kRunning, 500)));
    std::vector<Message> commands;
    const BridgeSummary summary = Feed(config, BridgeOptions{}, messages, &commands);
    if (label == "v2") {
      EXPECT_TRUE(summary.mismatches.empty()) << summary.message;
      EXPECT_FALSE(commands.empty());
    } else {
      EXPECT_EQ(summary.stop, BridgeStop::kScenarioMismatch);
      EXPECT_NE(summary.message.find("is labelled 'UAV 1'"), std::string::npos)
          << summary.message;
      EXPECT_TRUE(commands.empty());
    }
  }
}

// A vehicle the export does not have, appearing mid-run, stops the run
// before the next tick: the instant it appears in has ticked already (its
// known vehicles all reported before it), the next one does not.
TEST(AmaseBridgeMismatch, AnUnknownVehicleMidRunStops) {
  const sim::SimulationConfig config = LoadConvoy();
  std::vector<Message> messages;
  for (int k = 0; k < 4; ++k) {
    const std::vector<Message> instant = ConvoyInstant(config, 500 * k, "", {}, false);
    messages.insert(messages.end(), instant.begin(), instant.end());
  }
  messages.push_back(Decode(StateFrame(GeoFrame{}, 9, false, {0, 0}, 1500)));
  messages.push_back(Decode(SessionFrame(SimulationStatusType::kRunning, 2000)));
  std::vector<Message> commands;
  const BridgeSummary summary = Feed(config, BridgeOptions{}, messages, &commands);
  EXPECT_EQ(summary.stop, BridgeStop::kScenarioMismatch);
  EXPECT_EQ(summary.ticks, 4);  // 0, 0.5, 1, 1.5; the 2 s instant does not tick.
  EXPECT_NE(summary.message.find("stopped at t = 1.50 s"), std::string::npos) << summary.message;
  EXPECT_NE(summary.message.find("vehicle 9"), std::string::npos) << summary.message;
}

// --- (g) Stalls ---------------------------------------------------------------------

// The bytes of one whole instant of the exported convoy at `time_ms`
// (ConvoyInstant), its SessionStatus saying AMASE runs `multiple` times
// faster than real time.
std::string ConvoyFrames(const sim::SimulationConfig& config, int64_t time_ms,
                         float multiple = 1.0f) {
  std::string bytes;
  for (const Message& m : ConvoyInstant(config, time_ms, "", {}, false)) {
    if (m.object.type == lmcp::kSessionStatusType) {
      SessionStatus status = *As<SessionStatus>(m.object);
      status.real_time_multiple = multiple;
      bytes += EncodeFrame(MakeMessage(ToObject(status)));
    } else {
      bytes += EncodeFrame(m);
    }
  }
  return bytes;
}

// Feeds instants k = first..last (AMASE time 0.5 k s) to `bridge`, all read
// at wall time `wall` + (k - first) * `wall_step`, checking for a stall after
// each.
void FeedInstants(const sim::SimulationConfig& config, Bridge* bridge, int first, int last,
                  double wall, double wall_step, float multiple = 1.0f) {
  std::vector<Message> commands;
  for (int k = first; k <= last; ++k) {
    const double w = wall + (k - first) * wall_step;
    bridge->SetWallTime(w);
    for (const ReadResult& r : lmcp::testing::ReadAll(ConvoyFrames(config, 500 * k, multiple)))
      bridge->Handle(*r.message, &commands);
    bridge->CheckStall(w);
  }
}

// Issue 28's live case, on the wall clock the bridge is given: AMASE frozen
// for 25 s at t = 4.5 s (SIGSTOP), then racing through the 25 s it missed
// in no wall time (its Timer catching up): one stall, both parts measured.
TEST(AmaseBridgeStall, AFreezeAndItsCatchUpAreOneStall) {
  const sim::SimulationConfig config = LoadConvoy();
  BridgeOptions options;  // stall_timeout 3 s
  std::ostringstream said;
  options.messages = &said;
  Bridge bridge(config, options);
  FeedInstants(config, &bridge, 0, 9, 0.0, 0.5);  // t = 0 .. 4.5 s in real time
  bridge.CheckStall(4.5 + 2.9);
  EXPECT_TRUE(bridge.summary().stalls.empty()) << "2.9 s without a state is no stall";
  bridge.CheckStall(4.5 + 3.1);
  ASSERT_EQ(bridge.summary().stalls.size(), 1u);
  EXPECT_NE(said.str().find("warning: AMASE stalled at t = 4.50 s: no new state for 3.10 s of "
                            "wall time"),
            std::string::npos)
      << said.str();
  bridge.CheckStall(4.5 + 25.0);
  EXPECT_NEAR(bridge.summary().stalls[0].still_seconds, 25.0, 1e-9);
  // SIGCONT: t = 5 .. 30 s all at once, then real time again.
  FeedInstants(config, &bridge, 10, 60, 29.5, 0.0);
  FeedInstants(config, &bridge, 61, 62, 30.0, 0.5);
  ASSERT_EQ(bridge.summary().stalls.size(), 1u) << said.str();
  const BridgeStall& stall = bridge.summary().stalls[0];
  EXPECT_EQ(stall.time, 4.5);
  EXPECT_NEAR(stall.still_seconds, 25.0, 1e-9);
  EXPECT_NEAR(stall.ahead_seconds, 25.0, 1e-9);  // 25 s of AMASE time in no wall time
  EXPECT_NE(said.str().find("AMASE resumed at t = 5.00 s after 25.00 s of wall time"),
            std::string::npos)
      << said.str();
  EXPECT_NE(said.str().find("AMASE is catching up (the same stall): its clock ran"),
            std::string::npos)
      << said.str();
  EXPECT_NE(said.str().find("back in step with the wall clock at t = 30.50 s"), std::string::npos)
      << said.str();
  EXPECT_EQ(bridge.summary().ticks, 63);  // AMASE's states did come: every grid point ticked
  // The scenario's end after it: status 4, or 0 when stalls are allowed.
  BridgeSummary ended = bridge.summary();
  ended.stop = BridgeStop::kScenarioEnd;
  EXPECT_EQ(ended.ExitStatus(), 4);
  ended.allow_stalls = true;
  EXPECT_EQ(ended.ExitStatus(), 0);
  ended.stop = BridgeStop::kConnectionClosed;
  EXPECT_EQ(ended.ExitStatus(), 1);
  const nlohmann::json json = nlohmann::json::parse(BridgeSummaryJson(bridge.summary()));
  EXPECT_EQ(json["stalls"], 1);
  EXPECT_EQ(json["stop"], "running");
  EXPECT_EQ(json["stall_list"][0]["still_seconds"], 25.0);
  EXPECT_EQ(json["stall_list"][0]["ahead_seconds"], 25.0);
}

// AMASE's clock jumping ahead of the ticks (here by 5 s between two
// instants half a second of wall time apart) is a stall; AMASE running four
// times faster than real time, and saying so in its SessionStatus, is not,
// nor is a bridge that read late.
TEST(AmaseBridgeStall, AClockJumpIsAStallAFasterAmaseIsNot) {
  const sim::SimulationConfig config = LoadConvoy();
  {
    Bridge bridge(config, BridgeOptions{});
    FeedInstants(config, &bridge, 0, 4, 0.0, 0.5);    // t = 0 .. 2 s
    FeedInstants(config, &bridge, 14, 20, 2.5, 0.5);  // t = 7 .. 10 s
    ASSERT_EQ(bridge.summary().stalls.size(), 1u);
    EXPECT_EQ(bridge.summary().stalls[0].still_seconds, 0.0);
    EXPECT_NEAR(bridge.summary().stalls[0].ahead_seconds, 4.5, 1e-9);
    EXPECT_EQ(bridge.summary().ticks, 5 + 7);  // 2.5 .. 6.5 s never ticked
  }
  {
    Bridge bridge(config, BridgeOptions{});
    FeedInstants(config, &bridge, 0, 80, 0.0, 0.125, 4.0f);  // 40 s in 10 s of wall time
    EXPECT_TRUE(bridge.summary().stalls.empty());
    FeedInstants(config, &bridge, 81, 90, 12.0, 0.125, 4.0f);  // read 2 s late: no stall
    EXPECT_TRUE(bridge.summary().stalls.empty());
  }
  {  // The same without the multiple: AMASE's clock 30 s ahead of real time.
    Bridge bridge(config, BridgeOptions{});
    FeedInstants(config, &bridge, 0, 80, 0.0, 0.125);
    ASSERT_EQ(bridge.summary().stalls.size(), 1u);
    EXPECT_NEAR(bridge.summary().stalls[0].ahead_seconds, 30.0, 1e-9);
  }
}

// On the loopback AMASE, in real time: states every 0.5 s, then none for
// 2.5 s, then the missed ones at once.  The run reaches the scenario's end
// with exit status 4; summary.json counts the stall.
TEST(AmaseBridgeStall, AStallOnTheLoopbackAmaseIsExitFourAndCounted) {
  const sim::SimulationConfig config = LoadConvoy();
  TestAmase amase;
  amase.Start([&](TestAmase* self, TcpStream* client) {
    self->Send(client, ConvoyFrames(config, 0));
    self->Hold(client, 500);
    self->Send(client, ConvoyFrames(config, 500));
    self->Hold(client, 2500);  // Frozen.
    std::string burst;
    for (int k = 2; k <= 5; ++k) burst += ConvoyFrames(config, 500 * k);
    self->Send(client, burst);  // t = 1 .. 2.5 s at once
    for (int k = 6; k <= 7; ++k) {
      self->Hold(client, 500);
      self->Send(client, ConvoyFrames(config, 500 * k));
    }
  });
  const std::string dir = TempDir("stall");
  BridgeOptions options = TestOptions(amase.port());
  options.allow_stalls = false;
  options.stall_timeout = 1.0;
  options.duration = 4.0;
  options.log_path = dir + "/log.jsonl";
  options.summary_path = dir + "/summary.json";
  std::ostringstream said;
  options.messages = &said;
  BridgeSummary summary;
  const int status = RunBridge(config, options, &summary);
  amase.Join();
  EXPECT_EQ(status, 4) << summary.message << "\n" << said.str();
  EXPECT_EQ(summary.stop, BridgeStop::kScenarioEnd) << summary.message;
  ASSERT_EQ(summary.stalls.size(), 1u) << said.str();
  EXPECT_EQ(summary.stalls[0].time, 0.5);
  EXPECT_GT(summary.stalls[0].still_seconds, 1.5);
  EXPECT_LT(summary.stalls[0].still_seconds, 10.0);
  EXPECT_GT(summary.stalls[0].ahead_seconds, 1.0);  // 1.5 s: t = 1 .. 2.5 at once
  EXPECT_LE(summary.stalls[0].ahead_seconds, 1.5 + 1e-9);
  EXPECT_NE(said.str().find("warning: AMASE stalled at t = 0.50 s"), std::string::npos)
      << said.str();
  std::ifstream file(options.summary_path);
  const nlohmann::json json = nlohmann::json::parse(file);
  EXPECT_EQ(json["bridge"]["stalls"], 1);
  EXPECT_EQ(json["bridge"]["exit_status"], 4);
  EXPECT_EQ(json["bridge"]["stop"], "scenario end");
  EXPECT_EQ(json["bridge"]["ticks"], summary.ticks);
  EXPECT_TRUE(json.contains("tasks"));
  std::filesystem::remove_all(dir);
}

// --- (h) Uncontrolled vehicles' velocities ------------------------------------------

// AMASE reports the convoy (an EntityState) at Groundspeed 0; the bridge
// gives the controller, and logs, the velocity of its positions: 12 m/s
// east on its first leg, from its second state on.  Aircraft keep AMASE's
// own Groundspeed.
TEST(AmaseBridge, UncontrolledSpeedsComeFromPositionsNotFromAmase) {
  const sim::SimulationConfig config = LoadConvoy();
  const std::string dir = TempDir("velocity");
  BridgeOptions options;
  options.log_path = dir + "/log.jsonl";
  {
    Bridge bridge(config, options);
    std::vector<Message> commands;
    for (int k = 0; k <= 6; ++k)
      for (const Message& m : ConvoyInstant(config, 500 * k, "", {}, false))
        bridge.Handle(m, &commands);
    bridge.Finish();
    EXPECT_EQ(bridge.summary().ticks, 7);
  }
  std::ifstream log(options.log_path);
  int tick = 0;
  for (std::string line; std::getline(log, line); ++tick) {
    const nlohmann::json doc = nlohmann::json::parse(line);
    const nlohmann::json& v1 = doc["positions"]["v1"];
    if (tick == 0) {
      EXPECT_EQ(v1["speed"], 0.0);  // One position: no estimate yet.
    } else {
      EXPECT_NEAR(v1["speed"].get<double>(), 12.0, 1e-3) << tick;
      EXPECT_NEAR(v1["heading"].get<double>(), 0.0, 1e-3) << tick;
    }
    EXPECT_NEAR(doc["positions"]["v2"]["speed"].get<double>(), 12.0, 1e-6);  // AMASE's
    EXPECT_EQ(doc["positions"]["v8"]["speed"], 0.0);  // The station stands.
  }
  EXPECT_EQ(tick, 7);
  std::filesystem::remove_all(dir);
}

// --- (f) Untrusted input ------------------------------------------------------------

// Garbage, malformed, oversized, checksum-damaged and undecodable frames
// between good ones, and good frames carrying out-of-range values: each is
// counted by kind and skipped, and the run goes on as if they were not there.
TEST(AmaseBridgeUntrusted, BadFramesAndValuesAreCountedAndSkipped) {
  const sim::SimulationConfig config = LoadConvoy();
  const std::map<std::string, Vec2> at = InitialPositions(config);
  const std::string good = StateFrame(GeoFrame{}, 1, true, at.at("v2"), 0);
  std::string checksum = good;
  checksum[checksum.size() - 10] = checksum[checksum.size() - 10] == '1' ? '2' : '1';
  const std::string body = "afrl.cmasi.AirVehicleState$lmcp|afrl.cmasi.AirVehicleState||0|0$LMCP";
  const std::string undecodable = "+=+=+=+=" + std::to_string(body.size()) + "#@#@#@#@" + body +
                                  "!%!%!%!%" + std::to_string(lmcp::ByteSum(body)) + "?^?^?^?^";
  AirVehicleState nan_state;
  nan_state.id = 1;
  nan_state.location = Location3D{};
  nan_state.location->latitude = std::nan("");
  nan_state.time = 700;
  const std::string bad_value = EncodeFrame(MakeMessage(ToObject(nan_state)));
  const std::string negative_time = SessionFrame(SimulationStatusType::kRunning, -5000);
  const std::string far_future = SessionFrame(SimulationStatusType::kRunning, 1000000000000);
  TestAmase amase;
  amase.Start([&](TestAmase* self, TcpStream* client) {
    std::string bytes = "not lmcp at all" + good;
    bytes += "+=+=+=+=12x#@#@#@#@";                                      // bad size
    bytes += "+=+=+=+=2000000#@#@#@#@" + std::string(3000, 'A');          // oversized
    bytes += checksum + undecodable + bad_value + negative_time + far_future;
    for (int k = 1; k <= 6; ++k) bytes += StateFrame(GeoFrame{}, 1, true, at.at("v2"), 500 * k);
    bytes += good.substr(0, 25);                                         // truncated at the end
    self->SendInPieces(client, bytes, 3);
  });
  BridgeOptions options = PartialOptions(amase.port());
  options.max_frame_size = 4096;
  options.duration = 4.0;
  BridgeSummary summary;
  const int status = RunBridge(config, options, &summary);
  amase.Join();
  EXPECT_EQ(status, 0) << summary.message;
  EXPECT_EQ(summary.stop, BridgeStop::kScenarioEnd) << summary.message;
  EXPECT_EQ(summary.frames.garbage, 1);
  EXPECT_EQ(summary.frames.bad_frames, 1);
  EXPECT_EQ(summary.frames.oversized, 1);
  EXPECT_EQ(summary.frames.checksum, 1);
  EXPECT_EQ(summary.frames.undecodable, 1);
  EXPECT_EQ(summary.frames.truncated, 1);
  EXPECT_EQ(summary.invalid, 3);  // NaN latitude, negative time, time 1e9 s
  EXPECT_EQ(summary.states, 7);   // t = 0 .. 3 s
  EXPECT_EQ(summary.ticks, 7);
  EXPECT_TRUE(summary.mismatches.empty());
}

// A vehicle that jumps farther than it can fly is not where AMASE says:
// that state is skipped (invalid) and the next plausible one is used.
TEST(AmaseBridgeUntrusted, ImpossibleJumpsAreSkipped) {
  const sim::SimulationConfig config = LoadConvoy();
  const Vec2 start = InitialPositions(config).at("v2");
  std::vector<Message> messages;
  for (int k = 0; k < 4; ++k) {
    const Vec2 p = k == 2 ? start + Vec2{0, 50000} : start + Vec2{10.0 * k, 0};
    messages.push_back(Decode(StateFrame(GeoFrame{}, 1, true, p, 500 * k)));
  }
  std::vector<Message> commands;
  BridgeOptions options;
  options.check_scenario = false;  // Only v2 reports.
  const BridgeSummary summary = Feed(config, options, messages, &commands);
  EXPECT_EQ(summary.invalid, 1);
  EXPECT_EQ(summary.states, 3);
  EXPECT_EQ(summary.ticks, 4);  // t = 0 .. 1.5 s; the 1 s tick plans with the 0.5 s state
  EXPECT_TRUE(summary.mismatches.empty());
}

// --- (d) The command line --------------------------------------------------------------

int RunMtmr(const std::string& arguments) {
  const std::string command = std::string(MTMR_BINARY) + " " + arguments + " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(AmaseRunCommand, BadHostPortIsExitTwo) {
  for (const char* bad : {"localhost:", "localhost:port", "localhost:99999", ":5555"}) {
    EXPECT_EQ(RunMtmr("amase run " + kConvoy + " --no-log --connect '" + bad + "'"), 2) << bad;
  }
}

TEST(AmaseRunCommand, BadInputIsExitTwo) {
  EXPECT_EQ(RunMtmr("amase run /nonexistent.yaml --no-log"), 2);
  EXPECT_EQ(RunMtmr("amase run " + kConvoy + " --no-log --rate 0"), 2);
  EXPECT_EQ(RunMtmr("amase run " + kConvoy + " --no-log --command fly"), 2);
}

TEST(AmaseRunCommand, BadBridgeOptionsAreExitTwo) {
  for (const char* bad : {"--wait -1", "--duration 0", "--answer-timeout 0",
                          "--mismatch-distance -3", "--max-frame 10"}) {
    EXPECT_EQ(RunMtmr("amase run " + kConvoy + " --no-log " + bad), 2) << bad;
  }
}

// What `prefix` mtmr `arguments` prints (stdout and stderr) and its exit
// status.
int RunMtmrCapturing(const std::string& prefix, const std::string& arguments,
                     std::string* output) {
  const std::string file = TempDir("cli-output") + "/out.txt";
  const std::string command =
      prefix + std::string(MTMR_BINARY) + " " + arguments + " >" + file + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  *output = text.str();
  std::filesystem::remove_all(std::filesystem::path(file).parent_path());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A bare --wait (followed by another option) waits 60 s; a --wait whose
// value is not a number says so (it was "Could not convert: --wait = --out").
TEST(AmaseRunCommand, ABareWaitWaitsSixtySeconds) {
  std::string output;
  const std::string port = std::to_string(FreePort());
  // Still waiting after 1 s: `timeout` stops it (status 124).
  EXPECT_EQ(RunMtmrCapturing("timeout 1 ",
                             "amase run " + kConvoy + " --wait --no-log --connect 127.0.0.1:" + port,
                             &output),
            124);
  EXPECT_NE(output.find("waiting up to 60.00 s for AMASE at 127.0.0.1:" + port),
            std::string::npos)
      << output;
  EXPECT_EQ(RunMtmrCapturing("", "amase run " + kConvoy + " --no-log --wait soon", &output), 2);
  EXPECT_NE(output.find("--wait: it takes a number of seconds, and 'soon' is not one (a bare "
                        "--wait waits 60 s"),
            std::string::npos)
      << output;
}

// A failed connect leaves nothing in --out: not even the directory.
TEST(AmaseRunCommand, NoAmaseIsExitOneAndLeavesNothing) {
  const std::string dir = TempDir("cli-no-amase");
  const std::string out = dir + "/run";
  EXPECT_EQ(RunMtmr("amase run " + kConvoy + " --out " + out + " --connect 127.0.0.1:" +
                    std::to_string(FreePort())),
            1);
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace amase
}  // namespace mtmr
