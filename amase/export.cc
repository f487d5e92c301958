#include "amase/export.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <utility>

#include "lmcp/cmasi.h"
#include "lmcp/schema.h"
#include "lmcp/xml.h"

namespace mtmr {
namespace amase {

using lmcp::AirVehicleConfiguration;
using lmcp::AirVehicleState;
using lmcp::AltitudeType;
using lmcp::AppendObjectXml;
using lmcp::EntityConfiguration;
using lmcp::EntityState;
using lmcp::FlightProfile;
using lmcp::KeyValuePair;
using lmcp::Location3D;
using lmcp::LoiterType;
using lmcp::NavigationMode;
using lmcp::Object;
using lmcp::ToObject;
using lmcp::TurnType;
using lmcp::XmlEscape;
using lmcp::kKeepInZoneType;
using lmcp::kKeepOutZoneType;
using lmcp::kPolygonType;
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegrees = 180.0 / kPi;
constexpr double kZoneCeiling = 100000.0;  // Metres MSL: zones cover all heights.

std::string Number(double value) {
  char buffer[64];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

// Text safe inside an XML comment.
std::string CommentSafe(std::string text) {
  size_t pos = 0;
  while ((pos = text.find("--", pos)) != std::string::npos) {
    text.replace(pos, 2, "- -");
  }
  return text;
}

std::string FileStem(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  const size_t dot = name.find_last_of('.');
  if (dot != std::string::npos && dot > 0) name.resize(dot);
  return name.empty() ? "mtmr" : name;
}

Vec2 DefaultPosition(const Scenario& scenario) {
  if (scenario.workspace) {
    return 0.5 * (scenario.workspace->min + scenario.workspace->max);
  }
  return Vec2{0.0, 0.0};
}

Location3D At(const GeoFrame& frame, Vec2 p, double altitude, AltitudeType type) {
  const GeoPoint g = frame.ToGeo(p);
  Location3D location;
  location.latitude = g.latitude;
  location.longitude = g.longitude;
  location.altitude = static_cast<float>(altitude);
  location.altitude_type = type;
  return location;
}

FlightProfile Profile(const char* name, double airspeed, float pitch, float vertical_speed,
                      float bank, float energy_rate) {
  FlightProfile profile;
  profile.name = name;
  profile.airspeed = static_cast<float>(airspeed);
  profile.pitch_angle = pitch;
  profile.vertical_speed = vertical_speed;
  profile.max_bank_angle = bank;
  profile.energy_rate = energy_rate;
  return profile;
}

std::vector<KeyValuePair> Info(const AmaseEntity& entity) {
  return {KeyValuePair{"mtmr.kind", entity.controlled ? "robot" : "target"},
          KeyValuePair{"mtmr.id", entity.name}};
}

AirVehicleConfiguration RobotConfiguration(const AmaseEntity& entity,
                                           const AmaseExportOptions& options,
                                           const AmaseMotion* motion) {
  const double speed = options.speed;
  AirVehicleConfiguration config;
  if (motion != nullptr && motion->model != nullptr &&
      motion->model->kind == sim::VehicleKind::kAmase) {
    // The simulation's AMASE-true model, number for number: one bank limit
    // for every profile, so the bank AMASE interpolates is always max_bank.
    const sim::VehicleModel& m = *motion->model;
    const float bank = static_cast<float>(m.max_bank * kDegrees);
    config.id = entity.id;
    config.entity_type = "mtmr robot";
    config.label = entity.name;
    config.nominal_speed = static_cast<float>(m.nominal_speed);
    config.nominal_altitude = static_cast<float>(options.altitude);
    config.nominal_altitude_type = AltitudeType::kMsl;
    config.info = Info(entity);
    config.minimum_speed = static_cast<float>(m.min_speed);
    config.maximum_speed = static_cast<float>(m.max_speed);
    config.nominal_flight_profile = Profile("Cruise", m.nominal_speed, 0, 0, bank, 0.006944f);
    config.alternate_flight_profiles = {
        Profile("Climb", m.nominal_speed, 5, 2.5f, bank, 0.020833f),
        Profile("Descent", m.nominal_speed, -5, -2.5f, bank, 0.000278f),
        Profile("Loiter", m.min_speed, 5, 0, bank, 0.004167f),
        Profile("Dash", m.max_speed, -2, 0, bank, 0.009722f),
    };
    config.available_loiter_types = {LoiterType::kCircular, LoiterType::kRacetrack,
                                     LoiterType::kFigureEight};
    config.available_turn_types = {TurnType::kTurnShort, TurnType::kFlyOver};
    return config;
  }
  config.id = entity.id;
  config.entity_type = "mtmr robot";
  config.label = entity.name;
  config.nominal_speed = static_cast<float>(speed);
  config.nominal_altitude = static_cast<float>(options.altitude);
  config.nominal_altitude_type = AltitudeType::kMsl;
  config.info = Info(entity);
  config.minimum_speed = static_cast<float>(0.6 * speed);
  config.maximum_speed = static_cast<float>(1.6 * speed);
  // Endurance of a few hours; the named profiles AMASE's aircraft model uses.
  config.nominal_flight_profile = Profile("Cruise", speed, 0, 0, 45, 0.006944f);
  config.alternate_flight_profiles = {
      Profile("Climb", 0.7 * speed, 10, 2.5f, 30, 0.020833f),
      Profile("Descent", speed, -5, -2.5f, 45, 0.000278f),
      Profile("Loiter", 0.8 * speed, 5, 0, 30, 0.004167f),
      Profile("Dash", 1.5 * speed, -2, 0, 45, 0.009722f),
  };
  config.available_loiter_types = {LoiterType::kCircular, LoiterType::kRacetrack,
                                   LoiterType::kFigureEight};
  config.available_turn_types = {TurnType::kTurnShort, TurnType::kFlyOver};
  return config;
}

// Degrees clockwise from north in [0, 360).
float AmaseHeading(double radians) {
  double degrees = std::fmod(90.0 - radians * kDegrees, 360.0);
  if (degrees < 0.0) degrees += 360.0;
  return static_cast<float>(degrees);
}

AirVehicleState RobotState(const AmaseEntity& entity, const AmaseExportOptions& options,
                           const AmaseMotion* motion) {
  AirVehicleState state;
  const double speed = motion != nullptr && motion->speed > 0.0 ? motion->speed : options.speed;
  state.id = entity.id;
  state.u = static_cast<float>(speed);
  state.heading = motion != nullptr ? AmaseHeading(motion->heading) : 0.0f;  // Default north.
  state.groundspeed = static_cast<float>(speed);
  state.location = At(options.frame, entity.position, options.altitude, AltitudeType::kMsl);
  state.energy_available = 100.0f;
  state.mode = NavigationMode::kWaypoint;
  state.airspeed = static_cast<float>(speed);
  return state;
}

EntityConfiguration TargetConfiguration(const AmaseEntity& entity) {
  EntityConfiguration config;
  config.id = entity.id;
  config.entity_type = "mtmr target";
  config.label = entity.name;
  config.info = Info(entity);
  return config;
}

EntityState TargetState(const AmaseEntity& entity, const GeoFrame& frame,
                        const AmaseMotion* motion) {
  EntityState state;
  state.id = entity.id;
  if (motion != nullptr) {
    state.heading = AmaseHeading(motion->heading);
    state.u = static_cast<float>(motion->speed);
  }
  state.location = At(frame, entity.position, 0.0, AltitudeType::kAgl);
  state.energy_available = 100.0f;
  return state;
}

Object Zone(uint32_t type, int64_t zone_id, const std::string& label,
            const std::vector<Vec2>& boundary, const GeoFrame& frame) {
  Object polygon = Object::Make(kPolygonType);
  std::vector<Object> points;
  for (Vec2 p : boundary) {
    points.push_back(ToObject(At(frame, p, 0.0, AltitudeType::kAgl)));
  }
  polygon.SetObjects("BoundaryPoints", std::move(points));
  Object zone = Object::Make(type);
  zone.SetInt("ZoneID", zone_id);
  zone.SetReal("MinAltitude", 0.0);
  zone.SetReal("MaxAltitude", kZoneCeiling);
  zone.SetString("Label", label);
  zone.SetObject("Boundary", std::move(polygon));
  if (type == kKeepOutZoneType) {
    zone.SetInt("ZoneType", 1);  // Physical.
  }
  return zone;
}

// AMASE's entity path command (EntityPathFollower): the route at its
// speed, once; the last waypoint has no successor.
Object FollowPath(const AmaseEntity& entity, const sim::Route& route, const GeoFrame& frame) {
  std::vector<Object> waypoints;
  for (size_t i = 0; i < route.waypoints.size(); ++i) {
    Object w = Object::Make(lmcp::FindStructByName("PathWaypoint"));
    const GeoPoint g = frame.ToGeo(route.waypoints[i]);
    w.SetReal("Latitude", g.latitude);
    w.SetReal("Longitude", g.longitude);
    w.SetReal("Altitude", 0.0);
    w.SetInt("AltitudeType", static_cast<int64_t>(AltitudeType::kAgl));
    w.SetInt("Number", static_cast<int64_t>(i + 1));
    w.SetInt("NextWaypoint", i + 1 < route.waypoints.size() ? static_cast<int64_t>(i + 2) : 0);
    w.SetReal("Speed", route.speed * frame.scale);
    w.SetInt("PauseTime", 0);
    waypoints.push_back(std::move(w));
  }
  Object command = Object::Make(lmcp::FindStructByName("FollowPathCommand"));
  command.SetInt("CommandID", entity.id);
  command.SetInt("VehicleID", entity.id);
  command.SetInt("FirstWaypoint", 1);
  command.SetObjects("WaypointList", std::move(waypoints));
  command.SetInt("StartTime", 0);
  command.SetInt("StopTime", 0);
  command.SetInt("RepeatMode", 0);  // SinglePass.
  return command;
}

std::string TimeAttribute(double seconds) { return "Time=\"" + Number(seconds) + "\" "; }

bool Check(bool ok, const std::string& message, Error* error) {
  if (!ok) error->message = message;
  return ok;
}

}  // namespace

GeoPoint GeoFrame::ToGeo(Vec2 p) const {
  const double cos_latitude = std::cos(origin_latitude / kDegrees);
  GeoPoint g;
  g.latitude = origin_latitude + kDegrees * scale * p.y / kEarthRadius;
  g.longitude = origin_longitude + kDegrees * scale * p.x / (kEarthRadius * cos_latitude);
  return g;
}

Vec2 GeoFrame::FromGeo(GeoPoint g) const {
  const double cos_latitude = std::cos(origin_latitude / kDegrees);
  Vec2 p;
  p.x = (g.longitude - origin_longitude) / kDegrees * kEarthRadius * cos_latitude / scale;
  p.y = (g.latitude - origin_latitude) / kDegrees * kEarthRadius / scale;
  return p;
}

std::vector<AmaseEntity> AmaseEntities(const Scenario& scenario) {
  std::vector<AmaseEntity> entities;
  int64_t id = 1;
  for (const Robot& robot : scenario.robots) {
    AmaseEntity entity;
    entity.id = id++;
    entity.name = robot.id;
    entity.controlled = true;
    entity.position_given = robot.start.has_value();
    entity.position = robot.start.value_or(DefaultPosition(scenario));
    entities.push_back(entity);
  }
  for (const Target& target : scenario.targets) {
    AmaseEntity entity;
    entity.id = id++;
    entity.name = target.id;
    entity.controlled = false;
    entity.position_given = target.position.has_value();
    entity.position = target.position.value_or(DefaultPosition(scenario));
    entities.push_back(entity);
  }
  return entities;
}

bool ExportAmaseScenario(const Scenario& scenario, const AmaseExportOptions& options,
                         AmaseExport* out, Error* error) {
  return ExportAmaseScenario(scenario, {}, options, out, error);
}

bool ExportAmaseScenario(const Scenario& scenario, const std::vector<AmaseMotion>& motions,
                         const AmaseExportOptions& options, AmaseExport* out, Error* error) {
  assert(motions.empty() || motions.size() == scenario.robots.size() + scenario.targets.size());
  const GeoFrame& frame = options.frame;
  if (!Check(std::isfinite(frame.origin_latitude) && std::abs(frame.origin_latitude) <= 80.0,
             "--lat must be a latitude within [-80, 80] degrees", error) ||
      !Check(std::isfinite(frame.origin_longitude) && std::abs(frame.origin_longitude) <= 180.0,
             "--lon must be a longitude within [-180, 180] degrees", error) ||
      !Check(std::isfinite(frame.scale) && frame.scale > 0.0, "--scale must be a positive number",
             error) ||
      !Check(std::isfinite(options.duration) && options.duration > 0.0,
             "--duration must be a positive number of seconds", error) ||
      !Check(std::isfinite(options.speed) && options.speed > 0.0,
             "--speed must be a positive number of m/s", error) ||
      !Check(std::isfinite(options.altitude), "--altitude must be a finite number of metres",
             error)) {
    return false;
  }
  AmaseExport result;
  result.entities = AmaseEntities(scenario);
  const std::string name = options.name.empty() ? FileStem(scenario.file) : options.name;

  // The view: the centre and extent of everything exported.
  std::vector<Vec2> points;
  for (const AmaseEntity& entity : result.entities) points.push_back(entity.position);
  for (const Obstacle& obstacle : scenario.obstacles) {
    points.insert(points.end(), obstacle.polygon.begin(), obstacle.polygon.end());
  }
  if (scenario.workspace) {
    points.push_back(scenario.workspace->min);
    points.push_back(scenario.workspace->max);
  }
  Vec2 low{0, 0}, high{0, 0};
  if (!points.empty()) {
    low = high = points[0];
    for (Vec2 p : points) {
      low = Vec2{std::min(low.x, p.x), std::min(low.y, p.y)};
      high = Vec2{std::max(high.x, p.x), std::max(high.y, p.y)};
    }
  }
  const GeoPoint centre = frame.ToGeo(0.5 * (low + high));
  const double extent =
      std::max(0.02, 1.5 * (frame.ToGeo(high).longitude - frame.ToGeo(low).longitude));

  std::string& xml = result.xml;
  xml += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += "<!-- Written by mtmr amase export from " + CommentSafe(scenario.file) + ".\n";
  xml += "     Origin (scenario 0, 0): latitude " + Number(frame.origin_latitude) + ", longitude " +
         Number(frame.origin_longitude) + "; scale " + Number(frame.scale) +
         " m per scenario metre; x east, y north.\n";
  for (const AmaseEntity& entity : result.entities) {
    xml += "     AMASE id " + std::to_string(entity.id) + ": " +
           (entity.controlled ? "robot " : "target ") + CommentSafe(entity.name) + "\n";
  }
  xml += "-->\n";
  xml += "<AMASE>\n";
  xml += "  <ScenarioData>\n";
  xml += "    <SimulationView LongExtent=\"" + Number(extent) + "\" Latitude=\"" +
         Number(centre.latitude) + "\" Longitude=\"" + Number(centre.longitude) + "\"/>\n";
  xml += "    <ScenarioName>" + XmlEscape(name) + "</ScenarioName>\n";
  xml += "    <Date>01/01/2024:00:00:00</Date>\n";
  xml += "    <ScenarioDuration>" + Number(options.duration) + "</ScenarioDuration>\n";
  xml += "  </ScenarioData>\n";
  xml += "  <ScenarioEventList>\n";
  const std::string at_start = "Time=\"0\" ";
  // Targets that appear later, written after everything at time 0 (AMASE
  // reads its event list in time order).
  std::vector<std::pair<double, size_t>> later;
  for (size_t index = 0; index < result.entities.size(); ++index) {
    AmaseEntity& entity = result.entities[index];
    const AmaseMotion* motion = motions.empty() ? nullptr : &motions[index];
    if (!entity.position_given) {
      result.notes.push_back(std::string(entity.controlled ? "robot " : "target ") + entity.name +
                             " has no position; placed at " +
                             (scenario.workspace ? "the workspace centre" : "the origin"));
    }
    if (entity.controlled) {
      AppendObjectXml(ToObject(RobotConfiguration(entity, options, motion)), 4, at_start, &xml);
      AppendObjectXml(ToObject(RobotState(entity, options, motion)), 4, at_start, &xml);
    } else if (motion != nullptr && motion->appear_time > 0.0) {
      later.push_back({motion->appear_time, index});
    } else {
      AppendObjectXml(ToObject(TargetConfiguration(entity)), 4, at_start, &xml);
      AppendObjectXml(ToObject(TargetState(entity, frame, motion)), 4, at_start, &xml);
      if (motion != nullptr && motion->route != nullptr)
        AppendObjectXml(FollowPath(entity, *motion->route, frame), 4, at_start, &xml);
    }
  }
  int64_t zone_id = 1;
  for (const Obstacle& obstacle : scenario.obstacles) {
    if (!obstacle.holes.empty()) {
      result.notes.push_back("obstacle " + obstacle.id +
                             ": holes cannot be expressed in AMASE and are left out");
    }
    AppendObjectXml(Zone(kKeepOutZoneType, zone_id++, obstacle.id, obstacle.polygon, frame), 4,
                    at_start, &xml);
  }
  if (scenario.workspace) {
    const Vec2 a = scenario.workspace->min, b = scenario.workspace->max;
    AppendObjectXml(Zone(kKeepInZoneType, zone_id++, "workspace",
                         {a, Vec2{b.x, a.y}, b, Vec2{a.x, b.y}}, frame),
                    4, at_start, &xml);
  }
  std::stable_sort(later.begin(), later.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [time, index] : later) {
    const AmaseEntity& entity = result.entities[index];
    const AmaseMotion& motion = motions[index];
    const std::string at = TimeAttribute(time);
    AppendObjectXml(ToObject(TargetConfiguration(entity)), 4, at, &xml);
    AppendObjectXml(ToObject(TargetState(entity, frame, &motion)), 4, at, &xml);
    if (motion.route != nullptr) AppendObjectXml(FollowPath(entity, *motion.route, frame), 4, at, &xml);
  }
  xml += "  </ScenarioEventList>\n";
  xml += "</AMASE>\n";
  *out = std::move(result);
  return true;
}

}  // namespace amase
}  // namespace mtmr
