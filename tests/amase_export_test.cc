// Tests of the OpenAMASE scenario export (amase/export.h, `mtmr amase export`):
// the geographic frame, and the XML it writes read back with lmcp/xml.h.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "amase/bridge.h"
#include "amase/export.h"
#include "lmcp/schema.h"
#include "mtmr/simulation.h"
#include "lmcp/cmasi.h"
#include "lmcp/codec.h"
#include "lmcp/object.h"
#include "lmcp/xml.h"
#include "mtmr/scenario.h"
#include "lmcp_test_util.h"

namespace mtmr {
namespace amase {

using lmcp::AirVehicleConfiguration;
using lmcp::As;
using lmcp::EncodeFrame;
using lmcp::EntityConfiguration;
using lmcp::MakeMessage;
using lmcp::Object;
using lmcp::ObjectFromXml;
using lmcp::ParseXml;
using lmcp::ReadResult;
using lmcp::XmlElement;
using lmcp::kAirVehicleConfigurationType;
using lmcp::kAirVehicleStateType;
using lmcp::kEntityConfigurationType;
using lmcp::kEntityStateType;
using lmcp::kKeepInZoneType;
using lmcp::kKeepOutZoneType;
using lmcp::testing::ReadAll;
namespace {

const char kScenarioYaml[] = R"(
workspace: {min: [0, 0], max: [200, 200]}
robots:
  - {id: v1, start: [80, 90]}
  - {id: v2, start: [110, 80]}
  - {id: v_3.x, start: [105, 120]}
  - {id: v4}
targets:
  - {id: base, position: [100, 100]}
  - {id: t1, position: [150, 100]}
obstacles:
  - {id: wall, polygon: [[135, 88], [138, 88], [138, 112], [135, 112]]}
tasks:
  - {id: m1, type: monitor, robot: v1, target: t1, range: 25.0}
)";

TEST(AmaseExport, GeoFrameMapsMetresToDegreesAndBack) {
  GeoFrame frame;
  frame.origin_latitude = 40.0;
  frame.origin_longitude = -84.0;
  frame.scale = 2.0;
  const GeoPoint g = frame.ToGeo(Vec2{1000.0, 500.0});
  EXPECT_NEAR(g.latitude - 40.0, 1000.0 / kEarthRadius * 180.0 / M_PI, 1e-12);
  EXPECT_NEAR(g.longitude + 84.0,
              2000.0 / (kEarthRadius * std::cos(40.0 * M_PI / 180.0)) * 180.0 / M_PI, 1e-12);
  const Vec2 back = frame.FromGeo(g);
  EXPECT_NEAR(back.x, 1000.0, 1e-6);
  EXPECT_NEAR(back.y, 500.0, 1e-6);
}

TEST(AmaseExport, ParsesBackAndNamesEveryVehicle) {
  Error error;
  std::optional<Scenario> scenario = ParseScenario(kScenarioYaml, "fig1.yaml", &error);
  ASSERT_TRUE(scenario.has_value()) << error;
  AmaseExportOptions options;
  options.duration = 1234.5;
  AmaseExport exported;
  ASSERT_TRUE(ExportAmaseScenario(*scenario, options, &exported, &error)) << error;
  ASSERT_EQ(exported.notes.size(), 1u);  // v4 has no start.
  EXPECT_NE(exported.notes[0].find("v4"), std::string::npos);

  std::optional<XmlElement> root = ParseXml(exported.xml, "export.xml", &error);
  ASSERT_TRUE(root.has_value()) << error << "\n" << exported.xml;
  EXPECT_EQ(root->name, "AMASE");
  const XmlElement* data = root->Child("ScenarioData");
  ASSERT_NE(data, nullptr);
  ASSERT_NE(data->Child("ScenarioDuration"), nullptr);
  EXPECT_EQ(data->Child("ScenarioDuration")->text, "1234.5");
  EXPECT_EQ(data->Child("ScenarioName")->text, "fig1");
  const XmlElement* events = root->Child("ScenarioEventList");
  ASSERT_NE(events, nullptr);

  std::vector<std::string> vehicles, entities;
  std::map<int64_t, Vec2> positions;
  int keep_out = 0, keep_in = 0;
  for (const XmlElement& event : events->children) {
    ASSERT_NE(event.Attribute("Time"), nullptr);
    EXPECT_EQ(*event.Attribute("Series"), "CMASI");
    std::vector<std::string> skipped;
    std::optional<Object> object = ObjectFromXml(event, "export.xml", &skipped, &error);
    ASSERT_TRUE(object.has_value()) << error;
    EXPECT_TRUE(skipped.empty()) << skipped[0];
    EXPECT_EQ(object->Validate(), "");
    // Each object also survives the binary codec.
    const std::vector<ReadResult> wire = ReadAll(EncodeFrame(MakeMessage(*object)));
    ASSERT_EQ(wire.size(), 1u);
    EXPECT_EQ(wire[0].message->object, *object);
    if (object->type == kAirVehicleConfigurationType) {
      const AirVehicleConfiguration config = *As<AirVehicleConfiguration>(*object);
      vehicles.push_back(config.label);
      EXPECT_EQ(config.id, static_cast<int64_t>(vehicles.size()));
      EXPECT_EQ(config.nominal_speed, 25.0f);
    } else if (object->type == kEntityConfigurationType) {
      entities.push_back(As<EntityConfiguration>(*object)->label);
    } else if (object->type == kAirVehicleStateType || object->type == kEntityStateType) {
      const Object& location = object->GetObject("Location");
      ASSERT_FALSE(location.is_null());
      positions[object->GetInt("ID")] = options.frame.FromGeo(
          GeoPoint{location.GetReal("Latitude"), location.GetReal("Longitude")});
      if (object->type == kAirVehicleStateType) {
        EXPECT_EQ(location.GetReal("Altitude"), 500.0);
      }
    } else if (object->type == kKeepOutZoneType) {
      ++keep_out;
      EXPECT_EQ(object->GetString("Label"), "wall");
      EXPECT_EQ(object->GetObject("Boundary").GetObjects("BoundaryPoints").size(), 4u);
    } else if (object->type == kKeepInZoneType) {
      ++keep_in;
    } else {
      ADD_FAILURE() << "unexpected " << object->TypeName();
    }
  }
  EXPECT_EQ(vehicles, (std::vector<std::string>{"v1", "v2", "v_3.x", "v4"}));
  EXPECT_EQ(entities, (std::vector<std::string>{"base", "t1"}));
  EXPECT_EQ(keep_out, 1);
  EXPECT_EQ(keep_in, 1);
  ASSERT_EQ(positions.size(), 6u);
  const std::vector<Vec2> expected = {{80, 90},   {110, 80},  {105, 120},
                                      {100, 100}, {100, 100}, {150, 100}};
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(positions[i + 1].x, expected[i].x, 1e-6) << "id " << i + 1;
    EXPECT_NEAR(positions[i + 1].y, expected[i].y, 1e-6) << "id " << i + 1;
  }
  // The ids the bridge will use agree with the file.
  const std::vector<AmaseEntity> ids = AmaseEntities(*scenario);
  ASSERT_EQ(ids.size(), 6u);
  EXPECT_EQ(ids[4].name, "base");
  EXPECT_EQ(ids[4].id, 5);
  EXPECT_FALSE(ids[4].controlled);
}

TEST(AmaseExport, BadOptionsAreErrors) {
  Error error;
  std::optional<Scenario> scenario = ParseScenario(kScenarioYaml, "fig1.yaml", &error);
  ASSERT_TRUE(scenario.has_value());
  struct Case {
    AmaseExportOptions options;
    const char* option;
  };
  std::vector<Case> cases(5);
  cases[0].options.frame.origin_latitude = 95.0;
  cases[0].option = "--lat";
  cases[1].options.frame.origin_longitude = NAN;
  cases[1].option = "--lon";
  cases[2].options.frame.scale = 0.0;
  cases[2].option = "--scale";
  cases[3].options.duration = -1.0;
  cases[3].option = "--duration";
  cases[4].options.speed = INFINITY;
  cases[4].option = "--speed";
  for (const Case& c : cases) {
    AmaseExport exported;
    Error e;
    EXPECT_FALSE(ExportAmaseScenario(*scenario, c.options, &exported, &e));
    EXPECT_NE(e.message.find(c.option), std::string::npos) << e.message;
    EXPECT_TRUE(exported.xml.empty());
  }
}

// A simulation file with OpenAMASE-true aircraft, a routed target that
// appears later and a static one.
const char kSimulationYaml[] = R"(
simulation: {time_step: 0.5, duration: 100, area: {min: [0, 0], max: [3000, 2000]}}
controller: {motion: orbit, orbit_radius: 100, orbit_speed: 25}
vehicle_model: {type: amase, min_speed: 15, nominal_speed: 25, max_speed: 40, max_bank: 0.5235988}
vehicles:
  - {id: a1, start: [250, 1086.6], heading: -2.618, speed: 25}
  - {id: a2, start: [250, 913.4], heading: -0.5236, speed: 20}
  - {id: a3, start: [400, 1000], heading: 1.5708, speed: 25}
  - {id: convoy, controlled: false, route: {speed: 12, waypoints: [[300, 1000], [1200, 1000], [1800, 1300]]}}
  - {id: intruder, controlled: false, appear: 40, vanish: true, route: {speed: 15, waypoints: [[700, 2100], [1300, 1600]]}}
  - {id: station, controlled: false, start: [1500, 300]}
tasks:
  - {id: escort, type: centroid, size: 3, at: convoy, tolerance: 50}
)";

double AmaseHeadingOf(double radians) { return HeadingToAmase(radians); }

// Issue 14: the export moves what the world moves and flies the numbers the
// simulation simulates.
TEST(AmaseExport, SimulationFileKeepsModelsHeadingsSpeedsRoutesAndTimes) {
  Error error;
  std::optional<sim::SimulationConfig> config =
      sim::ParseSimulationConfig(kSimulationYaml, "convoy.yaml", &error);
  ASSERT_TRUE(config.has_value()) << error;
  AmaseExport exported;
  ASSERT_TRUE(ExportSimulationScenario(*config, AmaseExportOptions{}, &exported, &error))
      << error.message;
  std::optional<XmlElement> root = ParseXml(exported.xml, "export.xml", &error);
  ASSERT_TRUE(root.has_value()) << error;
  const XmlElement* events = root->Child("ScenarioEventList");
  ASSERT_NE(events, nullptr);
  double last_time = 0.0;
  std::map<int64_t, double> heading, speed, created;
  std::vector<Object> paths;
  int aircraft = 0;
  for (const XmlElement& event : events->children) {
    const double time = std::stod(*event.Attribute("Time"));
    EXPECT_GE(time, last_time) << "AMASE reads its events in time order";
    last_time = time;
    std::vector<std::string> skipped;
    std::optional<Object> object = ObjectFromXml(event, "export.xml", &skipped, &error);
    ASSERT_TRUE(object.has_value()) << error;
    EXPECT_EQ(object->Validate(), "");
    if (object->type == kAirVehicleConfigurationType) {
      ++aircraft;
      const AirVehicleConfiguration c = *As<AirVehicleConfiguration>(*object);
      EXPECT_EQ(c.minimum_speed, 15.0f);
      EXPECT_EQ(c.maximum_speed, 40.0f);
      EXPECT_EQ(c.nominal_speed, 25.0f);
      // Every profile banks at most max_bank (30 degrees), so AMASE's
      // interpolated bank limit is max_bank whatever the speed.
      std::vector<lmcp::FlightProfile> profiles = c.alternate_flight_profiles;
      ASSERT_TRUE(c.nominal_flight_profile.has_value());
      profiles.push_back(*c.nominal_flight_profile);
      for (const lmcp::FlightProfile& p : profiles) EXPECT_NEAR(p.max_bank_angle, 30.0, 1e-4) << p.name;
    } else if (object->type == kAirVehicleStateType || object->type == kEntityStateType) {
      heading[object->GetInt("ID")] = object->GetReal("Heading");
      speed[object->GetInt("ID")] = object->GetReal("u");
    } else if (object->type == kEntityConfigurationType) {
      created[object->GetInt("ID")] = time;
    } else if (object->type == lmcp::FindStructByName("FollowPathCommand")) {
      paths.push_back(*object);
      EXPECT_EQ(time, created[object->GetInt("VehicleID")]) << "the path starts when the entity appears";
    }
  }
  EXPECT_EQ(aircraft, 3);
  // Headings (AMASE: degrees clockwise from north) and speeds as in the file.
  EXPECT_NEAR(heading[1], AmaseHeadingOf(-2.618), 1e-3);
  EXPECT_NEAR(std::remainder(heading[3], 360.0), 0.0, 1e-3);  // 1.5708 rad = north
  EXPECT_NEAR(speed[2], 20.0, 1e-6);
  EXPECT_NEAR(heading[4], 90.0, 1e-3);  // the convoy drives east
  EXPECT_NEAR(speed[4], 12.0, 1e-6);
  // Entities appear at their times.
  EXPECT_EQ(created[4], 0.0);
  EXPECT_EQ(created[5], 40.0);
  EXPECT_EQ(created[6], 0.0);
  // One path per routed entity; each ends (no successor) so it cannot loop.
  ASSERT_EQ(paths.size(), 2u);
  for (const Object& path : paths) {
    EXPECT_EQ(path.GetInt("FirstWaypoint"), 1);
    const std::vector<Object>& w = path.GetObjects("WaypointList");
    ASSERT_GE(w.size(), 2u);
    for (size_t i = 0; i + 1 < w.size(); ++i) EXPECT_EQ(w[i].GetInt("NextWaypoint"), w[i + 1].GetInt("Number"));
    EXPECT_EQ(w.back().GetInt("NextWaypoint"), 0);
  }
  const std::vector<Object>& convoy = paths[0].GetObjects("WaypointList");
  ASSERT_EQ(convoy.size(), 3u);
  EXPECT_EQ(convoy[0].GetReal("Speed"), 12.0);
  const Vec2 end = AmaseExportOptions{}.frame.FromGeo(
      GeoPoint{convoy[2].GetReal("Latitude"), convoy[2].GetReal("Longitude")});
  EXPECT_NEAR(end.x, 1800.0, 1e-6);
  EXPECT_NEAR(end.y, 1300.0, 1e-6);
}

// The bridge flies the orbit controller's heading and airspeed with AMASE's
// FlightDirectorAction, every tick, as our own world does.
TEST(AmaseBridgeFlight, OrbitMotionSendsTheControllersHeadingsAndSpeeds) {
  Error error;
  std::optional<sim::SimulationConfig> config =
      sim::ParseSimulationConfig(kSimulationYaml, "convoy.yaml", &error);
  ASSERT_TRUE(config.has_value()) << error;
  BridgeOptions options;
  ASSERT_EQ(options.command, BridgeCommandKind::kFlight);
  const std::string summary_path =
      ::testing::TempDir() + "mtmr-amase-flight-summary-" + std::to_string(::getpid()) + ".json";
  options.summary_path = summary_path;
  Bridge bridge(*config, options);
  sim::KinematicWorld world(*config);
  sim::Controller controller(*config);  // the same controller, for the expected commands
  const uint32_t flight_director = lmcp::FindStructByName("FlightDirectorAction");
  int flights = 0;
  for (int tick = 0; tick < 6; ++tick) {
    const sim::WorldState state = world.State();
    std::vector<lmcp::Message> commands;
    for (const sim::EntityState& e : state.entities) {
      if (!e.present) continue;
      const bool aircraft = config->vehicles[config->FindVehicle(e.id)].controlled;
      lmcp::AirVehicleState s;
      s.id = bridge.AmaseId(e.id);
      s.time = static_cast<int64_t>(std::llround(tick * 500.0));
      s.heading = static_cast<float>(HeadingToAmase(e.heading));
      s.groundspeed = static_cast<float>(e.speed);
      s.airspeed = s.groundspeed;
      lmcp::Location3D location;
      const GeoPoint g = options.frame.ToGeo(e.position);
      location.latitude = g.latitude;
      location.longitude = g.longitude;
      location.altitude = 500.0f;
      s.location = location;
      // AMASE reports its air vehicles by AirVehicleState, its entities by
      // EntityState.
      bridge.Handle(aircraft ? MakeMessage(lmcp::ToObject(s))
                             : MakeMessage(lmcp::ToObject(static_cast<const lmcp::EntityState&>(s))),
                    &commands);
    }
    // The tick of this instant runs when the next instant's first message
    // arrives: a status one millisecond later.
    lmcp::SessionStatus status;
    status.state = lmcp::SimulationStatusType::kRunning;
    status.scenario_time = static_cast<int64_t>(std::llround(tick * 500.0)) + 1;
    bridge.Handle(MakeMessage(lmcp::ToObject(status)), &commands);
    // What the bridge observes: AMASE's single-precision headings and speeds.
    sim::WorldState observed = state;
    for (sim::EntityState& e : observed.entities) {
      e.position = options.frame.FromGeo(options.frame.ToGeo(e.position));
      e.heading = HeadingFromAmase(static_cast<float>(HeadingToAmase(e.heading)));
      e.speed = static_cast<float>(e.speed);
    }
    const sim::TickRecord& record = controller.Step(observed);
    ASSERT_EQ(record.commands.size(), 3u);
    int seen = 0;
    for (const lmcp::Message& m : commands) {
      const std::optional<lmcp::VehicleActionCommand> c = As<lmcp::VehicleActionCommand>(m.object);
      ASSERT_TRUE(c.has_value()) << m.object.TypeName();
      ASSERT_EQ(c->vehicle_action_list.size(), 1u);
      const Object& action = c->vehicle_action_list[0];
      ASSERT_EQ(action.type, flight_director);
      const std::string vehicle = "a" + std::to_string(c->vehicle_id);
      const sim::FlightCommand& expected = record.commands.at(vehicle);
      EXPECT_NEAR(std::remainder(action.GetReal("Heading") - HeadingToAmase(expected.heading), 360.0),
                  0.0, 1e-3) << vehicle;
      EXPECT_NEAR(action.GetReal("Speed"), expected.speed, 1e-4) << vehicle;
      ++seen;
    }
    EXPECT_EQ(seen, 3) << "tick " << tick;
    flights += seen;
    world.Advance(controller.goals(), controller.commands(), 0.5);
  }
  EXPECT_EQ(flights, 18);
  // summary.json after every tick: the escort, held on every tick so far.
  std::ifstream in(summary_path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().find("{\"tasks\":[{"), 0u) << text.str();
  EXPECT_NE(text.str().find("\"held\":6,"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("\"id\":\"escort\""), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("\"ticks\":6,"), std::string::npos) << text.str();
  std::remove(summary_path.c_str());
}

}  // namespace
}  // namespace amase
}  // namespace mtmr
