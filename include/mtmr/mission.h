// Generated missions of the convoy family (issue 28, docs/missions.md), so
// that every figure of the simulation is a distribution over missions and
// not one scenario: a seeded generator of simulation files, the plausibility
// check every drawn mission passes, and the batch runner with its table.
//
//   * GenerateMission(seed, options) draws a convoy route with turns, 2 or 3
//     intruders from either side at varied times, speeds and closest
//     approaches, the ground station and obstacles at random and the relay
//     range, writes it as a simulation file (the text LoadSimulationConfig
//     reads) and redraws until CheckMission finds it plausible.  The same
//     seed and options give the same bytes.
//   * CheckMission(config, options) says why a mission is not plausible
//     (intruders flying inside or near obstacles, a station out of the
//     relay's reach, ...): an empty list means plausible.
//   * RunMissions(files, options) runs every file (in parallel with
//     options.jobs, the same results as one job), MissionTable the issue's
//     table over the runs, as text or CSV.
//
// Example:
//   mtmr::sim::MissionGeneratorOptions options;
//   std::string error;
//   auto mission = mtmr::sim::GenerateMission(7, options, &error);
//   if (!mission) { std::cerr << error << "\n"; return 1; }
//   mtmr::Error parse_error;
//   auto config = mtmr::sim::ParseSimulationConfig(mission->yaml, mission->name, &parse_error);
#ifndef MTMR_MISSION_H_
#define MTMR_MISSION_H_

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "mtmr/error.h"
#include "mtmr/simulation.h"

namespace mtmr {
namespace sim {

// What the generator draws and what CheckMission requires.  Lengths in
// metres, times in seconds, speeds in m/s, angles in radians.  The defaults
// are the issue reporter's family around data/scenarios/convoy.yaml.
struct MissionGeneratorOptions {
  // The area and duration.  Default 3000 x 2000 from (0, 0), 200 s, ticks
  // of 0.5 s with 5 substeps (convoy.yaml).
  Workspace area = {{0.0, 0.0}, {3000.0, 2000.0}};
  double duration = 200.0;
  double time_step = 0.5;
  int substeps = 5;

  // The convoy (v1): speed in [convoy_min_speed, convoy_max_speed] (default
  // 10 to 13), a route of legs of [min_leg, max_leg] (450 to 900) long
  // enough for the whole duration, each turn between min_turn and max_turn
  // (0.3 to 0.9, 17 to 52 degrees), and at least `min_turns` turns
  // (default 1); the route keeps route_margin (250) inside the area.
  double convoy_min_speed = 10.0;
  double convoy_max_speed = 13.0;
  double min_leg = 450.0;
  double max_leg = 900.0;
  double min_turn = 0.3;
  double max_turn = 0.9;
  int min_turns = 1;
  double route_margin = 250.0;

  // Intruders: min_intruders to max_intruders (2 to 3) at
  // [intruder_min_speed, intruder_max_speed] (12 to 18), their closest
  // approach to the convoy in [min_pass, max_pass] (150 to 450), at least
  // min_detected_seconds (40) inside the area and within detection_range of
  // the convoy, every leg of their routes at least intruder_clearance (120)
  // from every obstacle.
  int min_intruders = 2;
  int max_intruders = 3;
  double intruder_min_speed = 12.0;
  double intruder_max_speed = 18.0;
  double min_pass = 150.0;
  double max_pass = 450.0;
  double min_detected_seconds = 40.0;
  double intruder_clearance = 120.0;
  // Two intruders never come closer than intruder_separation (100) to each
  // other (they are scripted: the controller could not avoid it).
  double intruder_separation = 100.0;
  // The monitoring block (convoy.yaml): detection 600, camera range 400.
  double detection_range = 600.0;
  double monitor_range = 400.0;

  // The relay: range in [min_relay_range, max_relay_range] (950 to 1100).
  // The station stays at least station_clearance (300) from the route.
  double min_relay_range = 950.0;
  double max_relay_range = 1100.0;
  double station_clearance = 300.0;
  // At every 2 s of the convoy's route some point within the planned reach
  // of both ends (range * range_plan_fraction - orbit_radius) must see both
  // with its sight lines (and itself) this far from every obstacle.
  // Default 0: clear sight.  (The controller plans with obstacles grown by
  // obstacle_plan_margin, 90 m: with 90, 36 of the 100 evaluation missions
  // and convoy.yaml itself, at 186 s, fail; docs/missions.md.)  >= 0.
  double relay_sight_margin = 0.0;

  // Obstacles: `obstacles` (3) rectangles or triangles of [min_obstacle,
  // max_obstacle] (150 to 300) across, at least obstacle_clearance (150)
  // from the convoy's route and from the station.
  int obstacles = 3;
  double min_obstacle = 150.0;
  double max_obstacle = 300.0;
  double obstacle_clearance = 150.0;

  // The escort's centroid tolerance (50).
  double escort_tolerance = 50.0;

  // The controller block and the aircraft written into every file: those
  // of convoy.yaml (ConvoyController(), ConvoyAircraft()).  Only the keys
  // convoy.yaml sets are written (docs/missions.md).
  ControllerOptions controller = ConvoyController();
  VehicleModel aircraft = ConvoyAircraft();

  // Draws before GenerateMission gives up.  Default 200.  >= 1.
  int max_attempts = 200;

  static ControllerOptions ConvoyController();
  static VehicleModel ConvoyAircraft();
  bool IsValid(std::string* error) const;
};

// One generated mission.
struct GeneratedMission {
  uint64_t seed = 0;
  std::string name;  // "mission-<seed>", the file's `name:`
  std::string yaml;  // the simulation file
  int attempts = 0;  // draws it took (1 = the first was plausible)
};
bool operator==(const GeneratedMission& a, const GeneratedMission& b);
std::ostream& operator<<(std::ostream& os,
                         const GeneratedMission& m);  // "mission-7 (draw 1, 2874 bytes)"

// Draws a plausible mission from `seed` (std::mt19937_64, so the same bytes
// on every platform).  Returns nullopt and sets *error (never null) when
// options are invalid or max_attempts draws were all implausible.
std::optional<GeneratedMission> GenerateMission(uint64_t seed,
                                                const MissionGeneratorOptions& options,
                                                std::string* error);

// Why `config` is not a plausible mission of the family (docs/missions.md,
// "Plausible"): one sentence per failed requirement, empty = plausible.
// The convoy is the `at` entity of the first centroid task, the station the
// other end of the first relay task.
std::vector<std::string> CheckMission(const SimulationConfig& config,
                                      const MissionGeneratorOptions& options);

// ---------------------------------------------------------------- batch --

struct BatchOptions {
  // Missions run at once (threads; each mission is deterministic, so the
  // results do not depend on it).  Default 1.  >= 1.
  int jobs = 1;
  // A YAML text whose only key is `controller:` (a mapping): its keys
  // replace those of every mission's controller block before the file is
  // parsed.  Default "" = none.
  std::string controller_yaml;
  std::string controller_file;  // its name, for error messages
  SimulationOptions simulation;
  bool IsValid(std::string* error) const;
};

// One mission's run.
struct MissionRun {
  std::string file;
  std::string name;    // the file name without directory and extension
  RunSummary summary;  // summary.json's content
};
bool operator==(const MissionRun& a, const MissionRun& b);
std::ostream& operator<<(std::ostream& os, const MissionRun& run);  // name, then the summary

// Reads a mission file with options.controller_yaml merged in.  Bad input
// (in either file): nullopt and *error (never null), FILE:LINE:COL.
std::optional<SimulationConfig> LoadMission(const std::string& path, const BatchOptions& options,
                                            Error* error);

// The *.yaml files of `directory`, sorted by name; a file path is itself.
// Empty with *error set when it cannot be read or holds none.
std::vector<std::string> MissionFiles(const std::string& directory, std::string* error);

// Loads every file (stopping at the first bad one: nullopt, *error), then
// runs them, options.jobs at a time; results in the order of `files`.
std::optional<std::vector<MissionRun>> RunMissions(const std::vector<std::string>& files,
                                                   const BatchOptions& options, Error* error);

// The table over a batch (docs/missions.md, "The table").
struct MissionTable {
  int missions = 0;
  // Missions whose escort (the centroid task) / relay held at least
  // kHeldGoal of its ticks, the median and the worst held fraction (0 for
  // a task never met).
  int escort_held = 0;
  double escort_median = 0.0, escort_worst = 0.0;
  int relay_held = 0;
  double relay_median = 0.0, relay_worst = 0.0;
  // Monitoring tasks ever accepted (accepted_at set), and those that held
  // at least kMonitorGoal of their ticks.
  int monitors_accepted = 0;
  int monitors_held = 0;
  // Pooled over missions and intruders: monitorable and monitored ticks.
  int monitorable_ticks = 0;
  int monitored_ticks = 0;
  // Missions whose closest approach of two aircraft
  // (RunSummary::closest_aircraft_approach) is below kCloseClearance, and
  // the smallest such approach of all (+inf when none).
  int close_missions = 0;
  double closest = 0.0;

  static constexpr double kHeldGoal = 0.90;
  static constexpr double kMonitorGoal = 0.85;
  static constexpr double kCloseClearance = 10.0;  // metres beyond both radii

  double coverage() const;  // monitored / monitorable; 0 when none
};
bool operator==(const MissionTable& a, const MissionTable& b);
std::ostream& operator<<(std::ostream& os, const MissionTable& table);  // the Markdown table

MissionTable Tabulate(const std::vector<MissionRun>& runs);
// The table as CSV: a header line and one row.
std::string MissionTableCsv(const MissionTable& table);
// One row per mission: name, escort and relay held fractions, accepted and
// held monitoring tasks, monitorable and monitored ticks, closest approach.
std::string MissionRunsCsv(const std::vector<MissionRun>& runs);

}  // namespace sim
}  // namespace mtmr

#endif  // MTMR_MISSION_H_
