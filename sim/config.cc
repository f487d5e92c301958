// The simulation file format (docs/simulation.md, "File format"), parsed with
// yaml-cpp.  Every error is located: FILE:LINE:COL.
#include <yaml-cpp/yaml.h>

#include <cassert>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/yaml_input.h"
#include "geometry/geometry.h"
#include "mtmr/simulation.h"

namespace mtmr {
namespace sim {
namespace {

// The core YAML reader (located errors), plus what the simulation format
// adds: keys checked on a mapping, and point lists with a minimum length.
class Reader : public internal::YamlReader {
 public:
  using YamlReader::YamlReader;

  void ExpectKeys(const YAML::Node& node, const std::vector<std::string>& keys,
                  const std::string& what) const {
    ExpectMap(node, what);
    YamlReader::ExpectKeys(node, keys, what);
  }
  std::vector<Vec2> Points(const YAML::Node& node, const std::string& what,
                           size_t minimum) const {
    std::vector<Vec2> points = YamlReader::Points(node, what);
    if (points.size() < minimum)
      Fail(node, what + " needs at least " + std::to_string(minimum) + " points");
    return points;
  }
};

class ConfigParser {
 public:
  explicit ConfigParser(const std::string& file) : reader_(file) {}

  SimulationConfig Parse(const YAML::Node& root, const std::string& file) {
    SimulationConfig config;
    config.file = file;
    reader_.ExpectKeys(root, {"name", "simulation", "controller", "vehicle_model", "vehicles",
                              "obstacles", "tasks", "monitoring"},
                       "the simulation file");
    ReadSimulation(reader_.Require(root, "simulation", "the simulation file"), &config);
    if (root["controller"].IsDefined()) ReadController(root["controller"], &config.controller);
    VehicleModel model;
    if (root["vehicle_model"].IsDefined()) model = ReadModel(root["vehicle_model"], model);
    ReadVehicles(reader_.Require(root, "vehicles", "the simulation file"), model, &config);
    if (root["obstacles"].IsDefined()) ReadObstacles(root["obstacles"], &config);
    if (root["tasks"].IsDefined()) ReadTasks(root["tasks"], &config);
    if (root["monitoring"].IsDefined()) ReadMonitoring(root["monitoring"], &config);
    return config;
  }

 private:
  void ReadSimulation(const YAML::Node& node, SimulationConfig* config) {
    reader_.ExpectKeys(node, {"time_step", "substeps", "duration", "area", "snapshots"},
                       "simulation");
    if (node["time_step"].IsDefined())
      config->time_step = reader_.Positive(node["time_step"], "time_step");
    if (node["substeps"].IsDefined()) {
      config->world_substeps = reader_.Integer(node["substeps"], "substeps");
      if (config->world_substeps < 1) reader_.Fail(node["substeps"], "substeps must be >= 1");
    }
    if (node["duration"].IsDefined())
      config->duration = reader_.Positive(node["duration"], "duration");
    const YAML::Node area = reader_.Require(node, "area", "simulation");
    reader_.ExpectKeys(area, {"min", "max"}, "area");
    config->area.min = reader_.Point(reader_.Require(area, "min", "area"), "min of area");
    config->area.max = reader_.Point(reader_.Require(area, "max", "area"), "max of area");
    if (!(config->area.min.x < config->area.max.x && config->area.min.y < config->area.max.y))
      reader_.Fail(area, "area: min must be below and left of max");
    if (node["snapshots"].IsDefined()) {
      const YAML::Node snapshots = node["snapshots"];
      if (!snapshots.IsSequence()) reader_.Fail(snapshots, "snapshots must be a list of times");
      for (const YAML::Node& t : snapshots)
        config->snapshot_times.push_back(reader_.NonNegative(t, "a snapshot time"));
    }
  }

  void ReadController(const YAML::Node& node, ControllerOptions* options) {
    reader_.ExpectKeys(node, {"range_plan_fraction", "tolerance_plan_fraction",
                              "reoffer_period", "numeric_offer_test", "obstacle_plan_margin",
                              "goal_rate", "goal_speed_fraction", "motion", "orbit_radius",
                              "orbit_speed", "orbit_gain", "adaptive_circling", "prediction_horizon",
                              "prediction_step", "prediction_centre_speed", "single_tasking",
                              "monitor_offer_range", "monitor_release_range", "goal_jump_speed",
                              "plan_centre_speed", "offer_max_starts",
                              "relaxed_range_plan_fraction", "relaxed_obstacle_plan_margin",
                              "slow_turn_angle", "free_orbit_radius", "free_orbit_speed", "transit_speed",
                              "offer_reach",
                              "avoidance",
                              "separation_distance", "avoidance_margin", "avoidance_horizon",
                              "avoidance_intruder_margin", "avoidance_intruder_turn_rate",
                              "avoidance_reciprocal"},
                       "controller");
    // An optional non-negative number, at most `max` (named `max_text`).
    auto non_negative = [&](const char* key, double* value,
                            double max = std::numeric_limits<double>::infinity(),
                            const char* max_text = "") {
      if (!node[key].IsDefined()) return;
      *value = reader_.NonNegative(node[key], key);
      if (*value > max) reader_.Fail(node[key], std::string(key) + " must be at most " + max_text);
    };
    if (node["motion"].IsDefined()) {
      const std::string motion = reader_.String(node["motion"], "motion");
      if (motion == "goals") {
        options->motion = Motion::kGoals;
      } else if (motion == "orbit") {
        options->motion = Motion::kOrbit;
      } else {
        reader_.Fail(node["motion"], "motion must be 'goals' or 'orbit', not '" + motion + "'");
      }
    }
    if (node["orbit_radius"].IsDefined())
      options->orbit_radius = reader_.Positive(node["orbit_radius"], "orbit_radius");
    if (node["orbit_speed"].IsDefined())
      options->orbit_speed = reader_.Positive(node["orbit_speed"], "orbit_speed");
    if (node["orbit_gain"].IsDefined())
      options->orbit_gain = reader_.Positive(node["orbit_gain"], "orbit_gain");
    auto fraction = [&](const char* key, double* value) {
      if (!node[key].IsDefined()) return;
      *value = reader_.Positive(node[key], key);
      if (*value > 1.0) reader_.Fail(node[key], std::string(key) + " must be at most 1");
    };
    fraction("range_plan_fraction", &options->range_plan_fraction);
    fraction("tolerance_plan_fraction", &options->tolerance_plan_fraction);
    non_negative("relaxed_range_plan_fraction", &options->relaxed_range_plan_fraction, 1.0, "1");
    if (node["reoffer_period"].IsDefined())
      options->reoffer_period = reader_.Positive(node["reoffer_period"], "reoffer_period");
    non_negative("free_orbit_radius", &options->free_orbit_radius);
    non_negative("free_orbit_speed", &options->free_orbit_speed);
    if ((options->free_orbit_radius > 0.0) != (options->free_orbit_speed > 0.0)) {
      const char* key = node["free_orbit_radius"].IsDefined() ? "free_orbit_radius" : "free_orbit_speed";
      reader_.Fail(node[key], "free_orbit_radius and free_orbit_speed must be set together");
    }
    non_negative("transit_speed", &options->transit_speed);
    non_negative("offer_reach", &options->offer_reach);
    non_negative("slow_turn_angle", &options->slow_turn_angle, 3.1415927, "pi");
    non_negative("relaxed_obstacle_plan_margin", &options->relaxed_obstacle_plan_margin);
    non_negative("obstacle_plan_margin", &options->obstacle_plan_margin);
    non_negative("goal_rate", &options->goal_rate);
    non_negative("goal_speed_fraction", &options->goal_speed_fraction, 1.0, "1");
    if (node["numeric_offer_test"].IsDefined())
      options->numeric_offer_test = reader_.Bool(node["numeric_offer_test"], "numeric_offer_test");
    if (node["single_tasking"].IsDefined())
      options->single_tasking = reader_.Bool(node["single_tasking"], "single_tasking");
    if (node["offer_max_starts"].IsDefined()) {
      options->offer_max_starts = reader_.Integer(node["offer_max_starts"], "offer_max_starts");
      if (options->offer_max_starts < 0)
        reader_.Fail(node["offer_max_starts"], "offer_max_starts must not be negative");
    }
    non_negative("plan_centre_speed", &options->plan_centre_speed);
    non_negative("goal_jump_speed", &options->goal_jump_speed);
    non_negative("monitor_offer_range", &options->monitor_offer_range);
    if (node["monitor_release_range"].IsDefined()) {
      options->monitor_release_range =
          reader_.NonNegative(node["monitor_release_range"], "monitor_release_range");
    }
    if (options->monitor_release_range > 0.0 &&
        options->monitor_release_range < options->monitor_offer_range) {
      const char* key =
          node["monitor_release_range"].IsDefined() ? "monitor_release_range" : "monitor_offer_range";
      reader_.Fail(node[key], "monitor_release_range must not be below monitor_offer_range");
    }
    non_negative("prediction_horizon", &options->prediction_horizon);
    if (node["prediction_step"].IsDefined())
      options->prediction_step = reader_.Positive(node["prediction_step"], "prediction_step");
    if (node["prediction_centre_speed"].IsDefined())
      options->prediction_centre_speed =
          reader_.Positive(node["prediction_centre_speed"], "prediction_centre_speed");
    if (node["avoidance"].IsDefined())
      options->avoidance = reader_.Bool(node["avoidance"], "avoidance");
    non_negative("separation_distance", &options->separation_distance);
    non_negative("avoidance_margin", &options->avoidance_margin);
    if (node["avoidance_reciprocal"].IsDefined())
      options->avoidance_reciprocal =
          reader_.Bool(node["avoidance_reciprocal"], "avoidance_reciprocal");
    non_negative("avoidance_intruder_margin", &options->avoidance_intruder_margin);
    non_negative("avoidance_intruder_turn_rate", &options->avoidance_intruder_turn_rate);
    if (node["avoidance_horizon"].IsDefined()) {
      options->avoidance_horizon = reader_.Positive(node["avoidance_horizon"], "avoidance_horizon");
      if (options->avoidance_horizon > 30.0)
        reader_.Fail(node["avoidance_horizon"], "avoidance_horizon must be at most 30 seconds");
    }
    if (node["adaptive_circling"].IsDefined())
      options->adaptive_circling = reader_.Bool(node["adaptive_circling"], "adaptive_circling");
  }

  VehicleModel ReadModel(const YAML::Node& node, VehicleModel model) {
    reader_.ExpectKeys(node, {"type", "max_speed", "min_speed", "max_turn_rate",
                              "max_acceleration", "loiter_radius", "approach_gain",
                              "nominal_speed", "max_bank", "command_delay"},
                       "vehicle model");
    auto positive = [&](const char* key, double* value) {
      if (node[key].IsDefined()) *value = reader_.Positive(node[key], key);
    };
    if (node["type"].IsDefined()) {
      const std::string type = reader_.String(node["type"], "type of the vehicle model");
      if (type == "agile") {
        model.kind = VehicleKind::kAgile;
      } else if (type == "amase") {
        model.kind = VehicleKind::kAmase;
      } else {
        reader_.Fail(node["type"], "vehicle model type must be 'agile' or 'amase', not '" + type + "'");
      }
    }
    const bool amase = model.kind == VehicleKind::kAmase;
    for (const char* key : {"max_turn_rate", "max_acceleration", "loiter_radius", "approach_gain"})
      if (amase && node[key].IsDefined())
        reader_.Fail(node[key], std::string(key) +
                                    " is not a parameter of the amase model (AMASE's aircraft "
                                    "turn at max_bank; see docs/simulation.md)");
    for (const char* key : {"nominal_speed", "max_bank", "command_delay"})
      if (!amase && node[key].IsDefined())
        reader_.Fail(node[key], std::string(key) + " is a parameter of the amase model only");
    positive("nominal_speed", &model.nominal_speed);
    positive("max_bank", &model.max_bank);
    if (node["command_delay"].IsDefined())
      model.command_delay = reader_.NonNegative(node["command_delay"], "command_delay");
    positive("max_speed", &model.max_speed);
    positive("min_speed", &model.min_speed);
    positive("max_turn_rate", &model.max_turn_rate);
    positive("max_acceleration", &model.max_acceleration);
    positive("loiter_radius", &model.loiter_radius);
    positive("approach_gain", &model.approach_gain);
    std::string error;
    if (!model.IsValid(&error)) reader_.Fail(node, "vehicle model: " + error);
    return model;
  }

  void ClaimId(const YAML::Node& node, const std::string& id, const std::string& what) {
    if (id.empty()) reader_.Fail(node, what + " id must not be empty");
    if (!ids_.insert(id).second) reader_.Fail(node, "id '" + id + "' is used twice");
  }

  void ReadVehicles(const YAML::Node& node, const VehicleModel& model,
                    SimulationConfig* config) {
    if (!node.IsSequence()) reader_.Fail(node, "vehicles must be a list");
    for (const YAML::Node& v : node) {
      reader_.ExpectKeys(v, {"id", "controlled", "radius", "colour", "start", "heading", "speed",
                             "model", "route", "appear", "vanish", "ground"},
                         "vehicle");
      VehicleSpec spec;
      spec.location = reader_.At(v);
      const YAML::Node id = reader_.Require(v, "id", "a vehicle");
      spec.id = reader_.Id(id, "vehicle id");
      ClaimId(id, spec.id, "vehicle");
      const std::string what = "vehicle " + spec.id;
      if (v["controlled"].IsDefined()) spec.controlled = reader_.Bool(v["controlled"], "controlled");
      if (v["radius"].IsDefined()) spec.radius = reader_.NonNegative(v["radius"], "radius of " + what);
      if (v["colour"].IsDefined()) spec.colour = reader_.String(v["colour"], "colour of " + what);
      if (v["heading"].IsDefined()) spec.heading = reader_.Number(v["heading"], "heading of " + what);
      if (v["ground"].IsDefined()) spec.ground = reader_.Bool(v["ground"], "ground of " + what);
      spec.model = model;
      if (spec.controlled) {
        spec.start = reader_.Point(reader_.Require(v, "start", what), "start of " + what);
        for (const char* key : {"route", "appear", "vanish", "ground"})
          if (v[key].IsDefined())
            reader_.Fail(v[key], what + ": '" + key + "' is for uncontrolled vehicles only");
        if (v["model"].IsDefined()) spec.model = ReadModel(v["model"], model);
        if (v["speed"].IsDefined()) spec.speed = reader_.NonNegative(v["speed"], "speed of " + what);
        if (spec.speed == 0.0)
          spec.speed = spec.model.kind == VehicleKind::kAmase ? spec.model.nominal_speed
                                                              : spec.model.min_speed;
        if (spec.speed < spec.model.min_speed || spec.speed > spec.model.max_speed)
          reader_.Fail(v["speed"], what + ": speed must lie between min_speed and max_speed");
      } else {
        if (v["model"].IsDefined())
          reader_.Fail(v["model"], what + ": 'model' is for controlled vehicles only");
        if (v["route"].IsDefined()) {
          const YAML::Node route = v["route"];
          reader_.ExpectKeys(route, {"speed", "waypoints"}, "route of " + what);
          Route r;
          r.speed = reader_.Positive(reader_.Require(route, "speed", "route of " + what),
                                     "speed of the route of " + what);
          r.waypoints = reader_.Points(reader_.Require(route, "waypoints", "route of " + what),
                                       "waypoints of " + what, 1);
          spec.route = r;
          spec.start = r.waypoints.front();
          if (v["start"].IsDefined())
            reader_.Fail(v["start"], what + ": a routed vehicle starts at its first waypoint");
          if (r.waypoints.size() >= 2) {
            const Vec2 d = r.waypoints[1] - r.waypoints[0];
            if (Norm(d) > 0.0) spec.heading = std::atan2(d.y, d.x);
          }
          spec.speed = r.speed;
        } else {
          spec.start = reader_.Point(reader_.Require(v, "start", what), "start of " + what);
          spec.speed = 0.0;
        }
        if (v["appear"].IsDefined())
          spec.appear_time = reader_.NonNegative(v["appear"], "appear of " + what);
        if (v["vanish"].IsDefined()) spec.vanish_at_end = reader_.Bool(v["vanish"], "vanish");
        if (v["speed"].IsDefined())
          reader_.Fail(v["speed"], what + ": an uncontrolled vehicle's speed is its route's");
      }
      config->vehicles.push_back(spec);
    }
    if (config->vehicles.empty()) reader_.Fail(node, "vehicles must not be empty");
  }

  void ReadObstacles(const YAML::Node& node, SimulationConfig* config) {
    if (!node.IsSequence()) reader_.Fail(node, "obstacles must be a list");
    for (const YAML::Node& o : node) {
      reader_.ExpectKeys(o, {"id", "polygon", "holes"}, "obstacle");
      Obstacle obstacle;
      obstacle.location = reader_.At(o);
      const YAML::Node id = reader_.Require(o, "id", "an obstacle");
      obstacle.id = reader_.String(id, "obstacle id");
      ClaimId(id, obstacle.id, "obstacle");
      const YAML::Node polygon = reader_.Require(o, "polygon", "obstacle " + obstacle.id);
      obstacle.polygon = reader_.Points(polygon, "polygon of " + obstacle.id, 3);
      if (o["holes"].IsDefined()) {
        if (!o["holes"].IsSequence()) reader_.Fail(o["holes"], "holes must be a list of rings");
        for (const YAML::Node& h : o["holes"])
          obstacle.holes.push_back(reader_.Points(h, "hole of " + obstacle.id, 3));
      }
      geometry::PolygonProblem problem;
      if (!geometry::ValidatePolygon({obstacle.polygon, obstacle.holes}, &problem))
        reader_.Fail(polygon, "obstacle " + obstacle.id + ": " + problem.message);
      config->obstacles.push_back(obstacle);
    }
  }

  // An id of a vehicle: controlled (want 1), uncontrolled (want 0), any (-1).
  std::string VehicleRef(const YAML::Node& node, const SimulationConfig& config,
                         const std::string& what, int want) {
    const std::string id = reader_.String(node, what);
    const int index = config.FindVehicle(id);
    if (index < 0) reader_.Fail(node, what + ": no vehicle '" + id + "'");
    const bool controlled = config.vehicles[index].controlled;
    if (want == 1 && !controlled) reader_.Fail(node, what + ": vehicle '" + id + "' is not controlled");
    if (want == 0 && controlled)
      reader_.Fail(node, what + ": vehicle '" + id + "' is controlled (expected an uncontrolled one)");
    return id;
  }

  void ReadTasks(const YAML::Node& node, SimulationConfig* config) {
    if (!node.IsSequence()) reader_.Fail(node, "tasks must be a list");
    for (const YAML::Node& t : node) {
      reader_.ExpectMap(t, "a task");
      TaskSpec spec;
      spec.location = reader_.At(t);
      const YAML::Node id = reader_.Require(t, "id", "a task");
      spec.id = reader_.Id(id, "task id");
      ClaimId(id, spec.id, "task");
      const std::string what = "task " + spec.id;
      const std::string type = reader_.String(reader_.Require(t, "type", what), "type of " + what);
      if (type == "centroid") {
        spec.type = TaskType::kCentroid;
        reader_.ExpectKeys(t, {"id", "type", "size", "robots", "at", "tolerance", "start", "end",
                               "priority"},
                           what);
        const YAML::Node at = reader_.Require(t, "at", what);
        if (at.IsSequence()) {
          spec.at_point = reader_.Point(at, "at of " + what);
        } else {
          spec.at_entity = VehicleRef(at, *config, "at of " + what, 0);
        }
        spec.tolerance = reader_.Positive(reader_.Require(t, "tolerance", what),
                                          "tolerance of " + what);
        spec.coalition_size = 3;
      } else if (type == "relay") {
        spec.type = TaskType::kRelay;
        reader_.ExpectKeys(t, {"id", "type", "robot", "between", "range", "line_of_sight", "start",
                               "end", "priority"},
                           what);
        const YAML::Node between = reader_.Require(t, "between", what);
        if (!between.IsSequence() || between.size() != 2)
          reader_.Fail(between, "between of " + what + " must list exactly two vehicles");
        spec.between = {VehicleRef(between[0], *config, "end of " + what, -1),
                        VehicleRef(between[1], *config, "end of " + what, -1)};
        if (spec.between[0] == spec.between[1])
          reader_.Fail(between, what + ": the two ends must differ");
        spec.range = reader_.Positive(reader_.Require(t, "range", what), "range of " + what);
        if (t["line_of_sight"].IsDefined())
          spec.line_of_sight = reader_.Bool(t["line_of_sight"], "line_of_sight of " + what);
        if (t["robot"].IsDefined())
          spec.robots = {VehicleRef(t["robot"], *config, "robot of " + what, 1)};
        spec.coalition_size = 1;
      } else {
        reader_.Fail(t["type"], "unknown task type '" + type + "' (expected centroid or relay; "
                                "monitoring tasks come from the 'monitoring' section)");
      }
      if (spec.type == TaskType::kCentroid) {
        if (t["robots"].IsDefined()) {
          const YAML::Node robots = t["robots"];
          if (!robots.IsSequence()) reader_.Fail(robots, "robots of " + what + " must be a list");
          std::set<std::string> seen;
          for (const YAML::Node& r : robots) {
            spec.robots.push_back(VehicleRef(r, *config, "robot of " + what, 1));
            if (!seen.insert(spec.robots.back()).second)
              reader_.Fail(r, what + ": robot '" + spec.robots.back() + "' is listed twice");
          }
          spec.coalition_size = static_cast<int>(spec.robots.size());
          if (t["size"].IsDefined() && reader_.Integer(t["size"], "size") != spec.coalition_size)
            reader_.Fail(t["size"], what + ": size differs from the number of robots");
        } else if (t["size"].IsDefined()) {
          spec.coalition_size = reader_.Integer(t["size"], "size of " + what);
        }
        if (spec.coalition_size != 2 && spec.coalition_size != 3)
          reader_.Fail(t["robots"].IsDefined() ? t["robots"] : t,
                       what + ": a centroid needs a coalition of 2 or 3 robots");
      }
      if (t["start"].IsDefined()) spec.start_time = reader_.NonNegative(t["start"], "start of " + what);
      if (t["end"].IsDefined()) {
        spec.end_time = reader_.NonNegative(t["end"], "end of " + what);
        if (*spec.end_time <= spec.start_time)
          reader_.Fail(t["end"], what + ": end must be after start");
      }
      if (t["priority"].IsDefined())
        spec.priority = reader_.Integer(t["priority"], "priority of " + what);
      config->tasks.push_back(spec);
    }
  }

  void ReadMonitoring(const YAML::Node& node, SimulationConfig* config) {
    reader_.ExpectKeys(node, {"targets", "detection_range", "range", "line_of_sight", "priority"},
                       "monitoring");
    const YAML::Node targets = reader_.Require(node, "targets", "monitoring");
    if (!targets.IsSequence()) reader_.Fail(targets, "targets of monitoring must be a list");
    std::set<std::string> seen;
    for (const YAML::Node& t : targets) {
      config->monitoring.targets.push_back(VehicleRef(t, *config, "monitoring target", 0));
      if (!seen.insert(config->monitoring.targets.back()).second)
        reader_.Fail(t, "monitoring target '" + config->monitoring.targets.back() +
                            "' is listed twice");
      if (ids_.count("monitor-" + config->monitoring.targets.back()))
        reader_.Fail(t, "the task id 'monitor-" + config->monitoring.targets.back() +
                            "' of this target is already used");
    }
    if (node["detection_range"].IsDefined())
      config->monitoring.detection_range =
          reader_.Positive(node["detection_range"], "detection_range");
    if (node["range"].IsDefined())
      config->monitoring.range = reader_.Positive(node["range"], "range of monitoring");
    if (node["line_of_sight"].IsDefined())
      config->monitoring.line_of_sight = reader_.Bool(node["line_of_sight"], "line_of_sight");
    if (node["priority"].IsDefined())
      config->monitoring.priority = reader_.Integer(node["priority"], "priority of monitoring");
  }

  Reader reader_;
  std::set<std::string> ids_;
};

}  // namespace

std::optional<SimulationConfig> ParseSimulationConfig(const std::string& yaml_text,
                                                      const std::string& file_name,
                                                      Error* error) {
  assert(error != nullptr);
  *error = Error{};
  try {
    ConfigParser parser(file_name);
    const YAML::Node root = internal::YamlReader(file_name).Parse(yaml_text);
    SimulationConfig config = parser.Parse(root, file_name);
    std::string message;
    if (!config.controller.IsValid(&message)) {
      error->location = {file_name, 0, 0};
      error->message = "controller: " + message;
      return std::nullopt;
    }
    return config;
  } catch (const internal::InputError& failure) {
    *error = failure.error;
  } catch (const YAML::Exception& e) {
    error->location = {file_name, e.mark.line + 1, e.mark.column + 1};
    error->message = e.msg;
  }
  return std::nullopt;
}

std::optional<SimulationConfig> LoadSimulationConfig(const std::string& path, Error* error) {
  assert(error != nullptr);
  const std::optional<std::string> text = internal::ReadFile(path);
  if (!text) {
    *error = Error{{path, 0, 0}, "cannot read the file"};
    return std::nullopt;
  }
  return ParseSimulationConfig(*text, path, error);
}

}  // namespace sim
}  // namespace mtmr
