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

// --- A test AMASE ------------------------------------------------------------

// Accepts one client, runs `script` (which sends), half-closes the connection
// (the bridge sees AMASE close) and reads what the client sends until it
// closes its end.
class TestAmase {
 public:
  TestAmase() {
    Error error;
    listener_ = TcpListener::ListenLoopback(0, &error);
    EXPECT_TRUE(listener_.has_value()) << error.message;
  }
  ~TestAmase() {
    if (thread_.joinable()) thread_.join();
  }
  int port() const { return listener_ ? listener_->port() : 0; }

  using Script = std::function<void(TestAmase*, TcpStream*)>;
  void Start(Script script) {
    thread_ = std::thread([this, script] {
      Error e;
      std::optional<TcpStream> client = listener_->Accept(20000, &e);
      if (!client) {
        failures_.push_back("accept: " + e.message);
        return;
      }
      script(this, &*client);
      ::shutdown(client->fd(), SHUT_WR);
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
      bool closed = false;
      while (!closed && std::chrono::steady_clock::now() < deadline) {
        if (!Drain(&*client, 200, &closed)) break;
      }
      if (!closed) failures_.push_back("the bridge did not close the connection");
      ReadResult result;
      if (reader_.Finish(&result)) failures_.push_back("truncated: " + result.error.ToString());
    });
  }

  // Sends bytes, then reads whatever the client sent meanwhile.
  void Send(TcpStream* client, const std::string& bytes) {
    Error e;
    if (!client->SendAll(bytes, &e)) failures_.push_back("send: " + e.message);
    bool closed = false;
    Drain(client, 0, &closed);
  }

  // The messages received; call after the bridge returned.
  const std::vector<Message>& Join() {
    if (thread_.joinable()) thread_.join();
    return received_;
  }
  const std::vector<std::string>& failures() const { return failures_; }

 private:
  bool Drain(TcpStream* client, int timeout_ms, bool* closed) {
    Error e;
    std::string bytes;
    if (!client->Receive(timeout_ms, &bytes, closed, &e)) {
      failures_.push_back("receive: " + e.message);
      return false;
    }
    reader_.Feed(bytes);
    ReadResult result;
    while (reader_.Next(&result)) {
      if (result.ok()) {
        received_.push_back(*result.message);
      } else {
        failures_.push_back("bad frame from the bridge: " + result.error.ToString());
      }
    }
    return true;
  }

  std::optional<TcpListener> listener_;
  std::thread thread_;
  FrameReader reader_{"bridge"};
  std::vector<Message> received_;
  std::vector<std::string> failures_;
};

BridgeOptions TestOptions(int port) {
  BridgeOptions options;
  options.host = "127.0.0.1";
  options.port = port;
  options.idle_timeout = 60.0;  // Never hang a test run.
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

TEST(AmaseBridge, UnknownVehiclesAndOtherMessagesAreIgnored) {
  const sim::SimulationConfig config = LoadConvoy();
  Bridge bridge(config, BridgeOptions{});
  std::vector<Message> commands;
  bridge.Handle(Decode(StateFrame(GeoFrame{}, 42, true, {0, 0}, 0)), &commands);
  MissionCommand other;
  other.vehicle_id = 1;
  bridge.Handle(MakeMessage(ToObject(other)), &commands);
  EXPECT_EQ(bridge.summary().ignored, 2);
  EXPECT_EQ(bridge.summary().states, 0);
  EXPECT_EQ(bridge.summary().ticks, 0);
  EXPECT_TRUE(commands.empty());
}

// --- (a) The capture -----------------------------------------------------------

// The TeamSearches capture: vehicles 1, 2, 3 are the convoy file's v2, v3, v4.
TEST(AmaseBridgeCapture, ReplayGetsValidCommandsForTheControlledVehicles) {
  MTMR_REQUIRE_SHARED(capture, "amase-TeamSearches-20s.bin");
  const sim::SimulationConfig config = LoadConvoy();
  TestAmase amase;
  amase.Start([&](TestAmase* self, TcpStream* client) {
    // In uneven pieces, as TCP may deliver them.
    size_t sent = 0, piece = 7;
    while (sent < capture->size()) {
      const size_t n = std::min(piece, capture->size() - sent);
      self->Send(client, capture->substr(sent, n));
      sent += n;
      piece = piece * 5 % 9000 + 1;
    }
  });
  const std::string dir = TempDir("capture");
  BridgeOptions options = TestOptions(amase.port());
  options.log_path = dir + "/log.jsonl";
  BridgeSummary summary;
  const int status = RunBridge(config, options, &summary);
  const std::vector<Message>& received = amase.Join();
  for (const std::string& f : amase.failures()) ADD_FAILURE() << f;

  EXPECT_EQ(status, 0) << summary.message;
  EXPECT_EQ(summary.stop, BridgeStop::kConnectionClosed) << summary.message;
  EXPECT_EQ(summary.frame_errors, 0);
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
  while (std::getline(log, line)) {
    const nlohmann::json doc = nlohmann::json::parse(line);
    EXPECT_EQ(doc["tick"].get<int>(), lines);
    EXPECT_TRUE(doc["goals"].contains("v2"));
    EXPECT_TRUE(doc["positions"].contains("v2"));
    EXPECT_TRUE(doc["positions"].contains("v1"));  // scripted (AMASE has no v1)
    // v7 (controlled) never reported: planned for at its start.
    const Vec2 v7 = config.vehicles[config.FindVehicle("v7")].start;
    EXPECT_EQ(doc["positions"]["v7"]["p"], nlohmann::json::array({v7.x, v7.y}));
    ++lines;
  }
  EXPECT_EQ(lines, summary.ticks);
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
      for (const sim::VehicleSpec& v : config.vehicles)
        bytes += StateFrame(frame, ids.AmaseId(v.id), v.controlled, at.at(v.id), 500 * k);
      self->Send(client, bytes);
    }
  });
  const std::string dir = TempDir("synthetic");
  BridgeOptions options = TestOptions(amase.port());
  options.log_path = dir + "/log.jsonl";
  BridgeSummary summary;
  const int status = RunBridge(config, options, &summary);
  const std::vector<Message>& received = amase.Join();
  for (const std::string& f : amase.failures()) ADD_FAILURE() << f;
  EXPECT_EQ(status, 0) << summary.message;
  EXPECT_EQ(summary.stop, BridgeStop::kConnectionClosed);
  EXPECT_EQ(summary.ticks, kFrames);  // the last one when AMASE closed
  EXPECT_EQ(summary.states, kFrames * 8);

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
        // Everything drifts east at 12 m/s, so the goals keep moving.
        const Vec2 p = at.at(v.id) + Vec2{12.0 * t / 1000.0, 0.0};
        bytes += StateFrame(frame, ids.AmaseId(v.id), v.controlled, p, t);
      }
    }
    self->Send(client, bytes);  // All at once.
  });
  BridgeOptions options = TestOptions(amase.port());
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
  Bridge bridge(config, options);
  std::vector<Message> commands;
  for (int k = 0; k <= 10; ++k) {  // t = 0 .. 5 s
    bridge.Handle(Decode(SessionFrame(SimulationStatusType::kRunning, 500 * k)), &commands);
    bridge.Handle(Decode(StateFrame(frame, 4, true, {1300, 450}, 500 * k)), &commands);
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
  Bridge bridge(config, options);
  std::vector<Message> commands;
  bridge.Handle(Decode(StateFrame(GeoFrame{}, 4, true, {1300, 450}, 0)), &commands);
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

int FreePort() {
  Error error;
  std::optional<TcpListener> listener = TcpListener::ListenLoopback(0, &error);
  return listener ? listener->port() : 1;
}

TEST(AmaseBridgeConnection, RefusedIsExitOne) {
  const sim::SimulationConfig config = LoadConvoy();
  BridgeSummary summary;
  EXPECT_EQ(RunBridge(config, TestOptions(FreePort()), &summary), 1);
  EXPECT_EQ(summary.stop, BridgeStop::kConnectFailed);
  EXPECT_NE(summary.message.find("cannot connect"), std::string::npos) << summary.message;
}

TEST(AmaseBridgeConnection, ClosedBeforeAnyTickIsExitOne) {
  const sim::SimulationConfig config = LoadConvoy();
  TestAmase amase;
  amase.Start([](TestAmase*, TcpStream*) {});
  BridgeSummary summary;
  EXPECT_EQ(RunBridge(config, TestOptions(amase.port()), &summary), 1);
  amase.Join();
  EXPECT_EQ(summary.stop, BridgeStop::kConnectionClosed);
  EXPECT_FALSE(summary.ran());
}

TEST(AmaseBridgeConnection, InterruptStopsCleanly) {
  const sim::SimulationConfig config = LoadConvoy();
  Error error;
  std::optional<TcpListener> listener = TcpListener::ListenLoopback(0, &error);
  ASSERT_TRUE(listener.has_value());
  std::atomic<bool> stop{false};
  std::thread interrupter([&] {
    Error e;
    std::optional<TcpStream> client = listener->Accept(10000, &e);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop.store(true);
    std::string bytes;
    bool closed = false;
    if (client) client->Receive(5000, &bytes, &closed, &e);  // Until the bridge leaves.
  });
  BridgeOptions options = TestOptions(listener->port());
  options.stop = &stop;
  BridgeSummary summary;
  EXPECT_EQ(RunBridge(config, options, &summary), 0);
  interrupter.join();
  EXPECT_EQ(summary.stop, BridgeStop::kInterrupted);
}

TEST(AmaseBridgeConnection, MaxTicks) {
  const sim::SimulationConfig config = LoadConvoy();
  const std::map<std::string, Vec2> at = InitialPositions(config);
  TestAmase amase;
  amase.Start([&](TestAmase* self, TcpStream* client) {
    for (int k = 0; k < 10; ++k)
      self->Send(client, StateFrame(GeoFrame{}, 1, true, at.at("v2"), 500 * k));
  });
  BridgeOptions options = TestOptions(amase.port());
  options.max_ticks = 3;
  BridgeSummary summary;
  EXPECT_EQ(RunBridge(config, options, &summary), 0);
  amase.Join();
  EXPECT_EQ(summary.stop, BridgeStop::kMaxTicks);
  EXPECT_EQ(summary.ticks, 3);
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

TEST(AmaseRunCommand, NoAmaseIsExitOne) {
  EXPECT_EQ(RunMtmr("amase run " + kConvoy + " --no-log --connect 127.0.0.1:" +
                    std::to_string(FreePort())),
            1);
}

}  // namespace
}  // namespace amase
}  // namespace mtmr
