// Tests of the OpenAMASE scenario export (amase/export.h, `mtmr amase export`):
// the geographic frame, and the XML it writes read back with lmcp/xml.h.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "amase/export.h"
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

}  // namespace
}  // namespace amase
}  // namespace mtmr
