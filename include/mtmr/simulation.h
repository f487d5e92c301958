// The paper's convoy scenario as a simulation (issue 6, docs/simulation.md):
// tasks appear over time, robots multitask, and every tick the robots' goals
// come from Realize(), warm-started from the previous tick.
//
// Two halves, so that an external simulator (an OpenAMASE bridge) can reuse
// the per-tick loop:
//   * a World says where every entity is (WorldState) and moves the
//     controlled ones towards their goals: KinematicWorld integrates our own
//     fixed-wing model and the scripted paths; a bridge fills WorldState from
//     observed AirVehicleState messages instead;
//   * the Controller turns one observed WorldState into goals: it updates the
//     task set (standing tasks, monitoring tasks for detected intruders),
//     assigns new tasks with synergy (IncrementalChecker plus a numeric test),
//     builds a Scenario of the current tasks at the current positions, calls
//     Realize() warm-started from the last tick and returns the goals (the
//     last feasible ones when no realization exists); with orbit motion
//     (Motion::kOrbit) the goals are orbit centres and it also returns each
//     aircraft's heading and airspeed (FlightCommand) for phase-locked orbits.
//
// The vehicles: VehicleKind::kAmase is OpenAMASE's own flight model
// (KinematicFlight), so that `mtmr simulate` flies what OpenAMASE flies.
//
// Example:
//   mtmr::Error error;
//   auto config = mtmr::sim::LoadSimulationConfig("data/scenarios/convoy.yaml", &error);
//   if (!config) { std::cerr << error << "\n"; return 2; }
//   mtmr::sim::SimulationResult result = mtmr::sim::RunSimulation(*config, {});
//   std::cout << result.metrics << "\n";
#ifndef MTMR_SIMULATION_H_
#define MTMR_SIMULATION_H_

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "mtmr/error.h"
#include "mtmr/realize.h"
#include "mtmr/scenario.h"
#include "mtmr/vec2.h"

namespace mtmr {
namespace sim {

// ---------------------------------------------------------------- config --

// How a controlled vehicle moves.
enum class VehicleKind {
  // Our own guidance law (SteerTowards): bounded speed and turn rate, a goal
  // it flies to and circles on loiter_radius.  More agile than OpenAMASE's
  // aircraft.
  kAgile,
  // OpenAMASE's KinematicFlight module (src/Amase/avtas/amase/entity/modules/
  // KinematicFlight.java, docs/simulation.md "Vehicle model"): coordinated
  // turns at a bank angle that follows the heading error (bank = max_bank *
  // (1 - exp(-8 |heading error|)), at most 60 deg/s of roll), turn rate
  // g tan(bank) / airspeed, airspeed towards the commanded one at up to
  // 10 m/s^2, clamped to [min_speed, max_speed], integrated at AMASE's 30 Hz
  // frame.  It follows heading/airspeed commands (AMASE's FlightDirector) or,
  // given only a goal, AMASE's WaypointFollower on one waypoint that is its
  // own successor (flies at the goal, holds its heading within two turn radii
  // of it, so it circles back: the bridge's `--command waypoint`).
  kAmase,
};
const char* VehicleKindName(VehicleKind kind);  // "agile", "amase"

// A fixed-wing vehicle: bounded speed (it cannot hover) and turn rate.
// Defaults are those of a small fixed-wing UAV (ScanEagle class).
struct VehicleModel {
  VehicleKind kind = VehicleKind::kAgile;
  double max_speed = 20.0;        // m/s.  Must be > min_speed.
  double min_speed = 10.0;        // m/s, the stall margin.  Must be > 0.
  // kAgile only (kAmase: AMASE's own constants below).
  double max_turn_rate = 0.5;     // rad/s.  Must be > 0.
  double max_acceleration = 2.0;  // m/s^2 (speed changes).  Must be > 0.
  // Radius of the circle a vehicle flies around a goal it has reached when
  // the goal moves slower than min_speed.  Default 30 m.  Must be >=
  // min_speed / max_turn_rate (the tightest turn at min speed, 20 m).
  double loiter_radius = 30.0;
  // Closing speed per metre of distance to the goal, 1/s.  Default 0.15.
  // Must be > 0.
  double approach_gain = 0.15;
  // kAmase only.  The export writes these into every AirVehicleConfiguration
  // (NominalSpeed / MinimumSpeed / MaximumSpeed, and every level
  // FlightProfile's MaxBankAngle), so AMASE flies the same numbers.
  double nominal_speed = 25.0;    // m/s, the cruise airspeed.  In [min_speed, max_speed].
  double max_bank = 0.7853981633974483;  // rad (45 deg).  In (0, 1.4].
  // kAmase only.  Seconds from a tick's observation to the moment its
  // flight commands act (before that the aircraft keeps flying the previous
  // command): the latency between AMASE and its controller.  AMASE itself
  // applies a command from its next frame (1/30 s); a bridge adds its own
  // (`mtmr amase run --tick next` one state period, 0.5 s; the default
  // `--tick complete` a frame or less, docs/amase.md "Time and rate").  Not
  // exported (AMASE has no such parameter).  Default 0 (at once).  In
  // [0, 10].
  double command_delay = 0.0;
  // AMASE's constants (KinematicFlight.java), fixed there: kept here so
  // that the model states them.
  static constexpr double kAmaseMaxBankRate = 1.0471975511965976;  // rad/s (60 deg/s)
  static constexpr double kAmaseHeadingGain = 8.0;    // 1/rad
  static constexpr double kAmaseMaxAcceleration = 10.0;  // m/s^2
  static constexpr double kAmaseGravity = 9.8;        // m/s^2
  static constexpr double kAmaseFrame = 1.0 / 30.0;   // s (SimTimer FrameRate 30)

  // kAmase: the radius of the tightest turn at `speed` (speed^2 / (g tan
  // max_bank)); kAgile: speed / max_turn_rate.
  double TurnRadius(double speed) const;
  bool IsValid(std::string* error) const;
};
bool operator==(const VehicleModel& a, const VehicleModel& b);

// A scripted path: from waypoints[0] along the polyline at `speed`; the
// entity stays at the last waypoint (or disappears, see VehicleSpec).
struct Route {
  double speed = 0.0;  // m/s, > 0.
  std::vector<Vec2> waypoints;  // At least 1.
};
bool operator==(const Route& a, const Route& b);

struct VehicleSpec {
  std::string id;
  bool controlled = true;
  double radius = 3.0;  // Metres, >= 0.
  std::string colour;   // SVG colour; "" = from a fixed palette.
  // Controlled: initial state and model.
  Vec2 start;
  double heading = 0.0;  // Radians, counter-clockwise from +x.
  double speed = 0.0;    // Initial speed; 0 = model.min_speed (kAmase: nominal_speed).
  VehicleModel model;
  // Uncontrolled: a scripted path (none = stays at `start`), the time it
  // appears (before it the entity is absent), and whether it disappears at
  // the end of its route (intruders leave).
  std::optional<Route> route;
  double appear_time = 0.0;
  bool vanish_at_end = false;
  // Uncontrolled only: a ground entity (the convoy, the station), which the
  // aircraft fly over: the "separation" reports (and summary.json's closest
  // approach) are between aircraft only.  Default false.
  bool ground = false;
  Location location;
};
bool operator==(const VehicleSpec& a, const VehicleSpec& b);

// A task that exists from `start_time` to `end_time`: the escort (a centroid
// on an entity) and the relay.  `robots` empty = the assigner chooses a
// coalition of `coalition_size` (centroid: 2 or 3; relay: 1).
struct TaskSpec {
  std::string id;
  TaskType type = TaskType::kCentroid;  // kCentroid or kRelay.
  int coalition_size = 1;
  std::vector<std::string> robots;
  std::string at_entity;           // Centroid: held on this entity ...
  std::optional<Vec2> at_point;    // ... or on this point.
  double tolerance = 1.0;          // Centroid: metres.
  std::vector<std::string> between;  // Relay: the two ends.
  double range = 0.0;              // Relay: metres.
  bool line_of_sight = true;       // Relay.
  double start_time = 0.0;
  std::optional<double> end_time;
  // Precedence (docs/simulation.md, "Priorities"): a task of higher
  // priority keeps its coalition when a new task of lower priority would
  // make it stop holding; a new task of higher priority than a standing one
  // may displace it.  Default 1 (standing tasks); monitoring tasks have
  // MonitoringSpec::priority.
  int priority = 1;
  Location location;
};
bool operator==(const TaskSpec& a, const TaskSpec& b);

// Monitoring tasks: entity t of `targets` gets the task "monitor-t" once it
// is present, inside the area and within detection_range of a controlled
// vehicle; the task is removed when t leaves the area or disappears.
struct MonitoringSpec {
  std::vector<std::string> targets;
  double detection_range = 500.0;
  double range = 200.0;
  bool line_of_sight = true;
  // The priority of every monitoring task (see TaskSpec::priority).
  // Default 0: below the standing tasks.
  int priority = 0;
};
bool operator==(const MonitoringSpec& a, const MonitoringSpec& b);

// How the controller turns Realize()'s positions into motion.
enum class Motion {
  // Every vehicle is sent to its goal (World::Advance's goals).
  kGoals,
  // Aircraft that cannot stop orbit their goals (sim/orbit.cc,
  // docs/simulation.md "Orbits"): every vehicle flies a circle of
  // orbit_radius around its goal at orbit_speed relative to it, all
  // counter-clockwise on one clock, the robots of a centroid task phase-locked
  // at equal angles (so their orbit offsets cancel and the centroid of the
  // orbits is the centroid of the goals); a tracking law turns the reference
  // point into a heading and airspeed (FlightCommand) each tick.
  kOrbit,
};
const char* MotionName(Motion motion);  // "goals", "orbit"

// How the controller plans (not part of the file format except where noted).
struct ControllerOptions {
  // Default kGoals.
  Motion motion = Motion::kGoals;
  // kOrbit: the orbits' radius, metres, and speed relative to their centres,
  // m/s.  Realize() plans ranges this much shorter (range *
  // range_plan_fraction - orbit_radius), so that the range holds all round
  // the orbit.  Defaults 100 m, 26 m/s.  Positive.
  double orbit_radius = 100.0;
  double orbit_speed = 26.0;
  // kOrbit: the speed of each orbit relative to its centre adapts to the
  // centre's speed w (sim/orbit.h CirclingSpeed, docs/simulation.md
  // "Moving centres"): orbit_speed while the airspeed band allows it, at
  // most max_speed - 2 - w, and a slow drift round a centre faster than
  // min_speed + 2, which the aircraft flies along with; the radii of a
  // phase-locked coalition then differ and their slots are chosen so that
  // their offsets cancel.  Default false: orbit_speed always.
  bool adaptive_circling = false;
  // kOrbit: position gain of the tracking law, 1/s (desired velocity = the
  // reference's + gain x position error, the correction capped at
  // orbit_speed).  Default 0.25.  Positive.
  double orbit_gain = 0.25;
  // kOrbit: slow turns (docs/simulation.md, "Slow turns"): when the heading
  // the tracking law wants differs from the aircraft's by more than this
  // many radians, the commanded airspeed falls towards min_speed (reached
  // 60 degrees further), so that an aircraft turning round to a goal behind
  // it does so on a small circle.  Default 0 = off.  Must be >= 0.
  double slow_turn_angle = 0.0;
  // kOrbit: an aircraft in no centroid task (not phase-locked, e.g. the
  // relay aircraft) circles its centre on free_orbit_radius at
  // free_orbit_speed relative to it, so that it strays less from the centre
  // its sight lines were planned from (plans still keep orbit_radius of
  // margin).  Default 0 = orbit_radius and orbit_speed.  Both > 0 or both 0.
  double free_orbit_radius = 0.0;
  double free_orbit_speed = 0.0;
  // kOrbit: transits (docs/simulation.md, "Transits"): an aircraft more
  // than two radii of its orbit from its centre tracks it with a correction
  // capped at up to transit_speed instead of orbit_speed (the cap grows
  // linearly from two radii to three), so that a far goal, such as the
  // relay aircraft's after its link was cut, is reached at up to
  // transit_speed (the airspeed still within the model's band).  Default 0
  // = off; a value at or below orbit_speed changes nothing.  Must be >= 0.
  double transit_speed = 0.0;
  // Realize() plans with ranges times this fraction, so that the vehicles,
  // which lag their goals, still hold the real range.  Default 0.85.  In (0, 1].
  double range_plan_fraction = 0.85;
  // When no plan is found with it, a last plan of the tick with ranges times
  // this fraction (still less orbit_radius): a formation that holds on part
  // of its orbits rather than the last feasible goals.  With it on, the
  // numeric offer test of a standing task (the relay, the escort) that is
  // not realizable with the plan margins also tries the relaxed ones, so a
  // relay that only the relaxed plans reach is held there rather than never
  // accepted.  Default 0 = off.  In [0, 1].
  double relaxed_range_plan_fraction = 0.0;
  // ... and with obstacles grown by this many metres instead of
  // obstacle_plan_margin.  Default 0.  Must be >= 0.
  double relaxed_obstacle_plan_margin = 0.0;
  // ... and with centroid tolerances times this one.  Default 0.3.  In (0, 1].
  double tolerance_plan_fraction = 0.3;
  // Realize() plans with every obstacle grown by this many metres (holes
  // dropped), so that sight lines and clearances of the goals keep that far
  // from the real obstacles while the vehicles circle their goals.
  // Default 25.  Must be >= 0.
  double obstacle_plan_margin = 25.0;
  // Goal pacing (docs/simulation.md, "The tick"): when the plan jumps (a
  // task is added or removed), goals move from the previous goals to the
  // plan at this many m/s relative to the plan, by one common fraction for
  // the robots of each group of tasks sharing robots, so that a coalition
  // changes formation in step.  Default 8.  0 = off.  Must be >= 0.
  double goal_rate = 8.0;
  // ... and faster when the vehicles can follow: the common fraction of a
  // group may shrink further as long as no robot's goal moves faster than
  // this fraction of its vehicle's max_speed per tick (in the world frame),
  // so a robot whose own new task is far away is not held to goal_rate.
  // Default 0.9.  0 = pacing at goal_rate only.  In [0, 1].
  double goal_speed_fraction = 0.9;
  // Pacing also restarts when the plan jumps without a task change (a
  // re-plan that moves some robot's goal faster than this many m/s in the
  // world frame, e.g. to another local solution), so that goals never jump.
  // Default 0 = off (pacing restarts on task changes only).  Must be >= 0.
  double goal_jump_speed = 0.0;
  // Plans that the orbits can follow (docs/simulation.md, "Reachable
  // plans"): with plan_centre_speed > 0 each tick's plan first requires the
  // orbit centre of every robot of a centroid task to stay within
  // plan_centre_speed x time_step of its last goal; when no such plan
  // exists, the next try keeps that bound and drops the tasks below the
  // highest priority (they stay assigned but may fail on that tick; their
  // robots are pulled towards their targets), and only then is the
  // unbounded plan taken.  Goal pacing then also slows down so that no goal
  // moves faster than plan_centre_speed where it can, and when no plan is
  // found the robots of the tasks that did not fail follow a bounded plan
  // of those tasks.  Default 0 = off.  Must be >= 0.
  double plan_centre_speed = 0.0;
  // A declined task is offered again after this many seconds.  Default 5.
  // Must be > 0.
  double reoffer_period = 5.0;
  // Besides the symbolic test (IncrementalChecker), a candidate coalition
  // must be realizable at the current positions.  Default true.
  bool numeric_offer_test = true;
  // The numeric offer test's Realize() stops after this many starts instead
  // of realize.max_starts (a candidate wrongly judged unrealizable goes to
  // a busier robot, or waits reoffer_period).  Default 0 = realize's.
  // Must be >= 0.
  int offer_max_starts = 0;
  // The numeric offer test of a monitoring task also asks for its
  // formation within reach: realizable with the orbit centre of every robot
  // of a centroid task within offer_reach metres of its last goal (as the
  // reachable plans bind them, plan_centre_speed).  A formation farther
  // away is declined ("not reachable within R m") and offered again
  // reoffer_period later, when the intruder may be nearer.  Default 0 =
  // off.  Must be >= 0.
  double offer_reach = 0.0;
  // Single tasking, the baseline of the multitasking benefit
  // (docs/missions.md): every robot holds at most one task, so no escort
  // may monitor.  Default false.
  bool single_tasking = false;
  // Monitoring the intruders that matter (docs/simulation.md, "Monitoring
  // range").  The protected entities are the `at` entities of the
  // centroid tasks (the convoy); a file without centroid tasks protects
  // every controlled vehicle.  With monitor_offer_range > 0 a detected
  // target gets its monitoring task only once it is within this many metres
  // of a protected entity; with monitor_release_range > 0 the task is
  // removed (its robots freed) when the target is farther than this from
  // every protected entity, and created again if the target comes back
  // within the offer range.  The release range must not be below the offer
  // range (hysteresis).  Defaults 0 = off: a task from detection until its
  // target leaves the area.  Must be >= 0.
  double monitor_offer_range = 0.0;
  double monitor_release_range = 0.0;
  // Accept only what can be held (docs/simulation.md, "Acceptance"): a
  // candidate coalition that passes the numeric offer test must also be
  // realizable, with the standing tasks of equal or higher priority, at
  // every prediction_step over the next prediction_horizon seconds, the
  // uncontrolled entities extrapolated from their observed positions
  // (VelocityEstimator: never their routes) and each plan warm-started from
  // the one before; and no robot's planned centre may move faster than
  // prediction_centre_speed between two of those plans (an orbit cannot
  // follow a faster centre).  0 = off (the instant test only).  Default 0;
  // the convoy files set it.
  double prediction_horizon = 0.0;
  double prediction_step = 5.0;           // s, > 0
  double prediction_centre_speed = 14.0;  // m/s, > 0
  // Collision avoidance (sim/avoidance.h, docs/simulation.md
  // "Separation"): every tick the flight commands (kOrbit) are filtered so
  // that no two aircraft (vehicles not marked `ground`, the uncontrolled
  // ones included) are predicted closer than their radii plus
  // separation_distance plus avoidance_margin within avoidance_horizon
  // seconds: an aircraft predicted too close takes the sampled command
  // nearest the guidance's that keeps the separation (between two
  // controlled aircraft, see avoidance_reciprocal; against an uncontrolled
  // one, all of it).
  // Default true.
  bool avoidance = true;
  // The separation the avoidance keeps between two aircraft beyond their
  // radii, metres.  Default 10.  >= 0.
  double separation_distance = 10.0;
  // Added to separation_distance in the predictions, for what they get
  // wrong (an intruder turning, the guidance's next commands), metres.
  // Default 5.  >= 0.
  double avoidance_margin = 5.0;
  // How far ahead the avoidance predicts, seconds.  Default 6.  In (0, 30].
  double avoidance_horizon = 6.0;
  // Added to the predicted separation from an uncontrolled aircraft, which
  // may turn where its straight extrapolation does not, metres.  Default 0.
  // >= 0.
  double avoidance_intruder_margin = 0.0;
  // The turn rate, rad/s, an uncontrolled aircraft is also predicted to
  // turn at, right and left, from its last observed step (as well as
  // straight on and on at its observed turn rate); the avoidance keeps the
  // separation from these turns too when it can, after the straight
  // predictions.  0 = no such turns.  Default 0.2.  >= 0.
  double avoidance_intruder_turn_rate = 0.2;
  // How two controlled aircraft share an avoidance.  false: the one that
  // can keep the separation at the smaller deviation from its guidance
  // gives way, the other only when that is not enough.  true: both first
  // take half (reciprocal: each checks its own deviation doubled against the
  // other's guidance path), then as with false.  Default false.
  bool avoidance_reciprocal = false;
  // Options of every Realize() call.  Default: RealizeOptions{} with
  // symbolic_cross_check = false (the assigner already keeps the setting
  // compatible), hold_warm_start = false (the plan follows the orbit
  // centres) and max_starts = 4, so that the search stops by count, not by
  // time_limit, and a run does not depend on the machine's speed
  // (time_limit stays 1 s: it only bounds pathological solves).
  RealizeOptions realize = DefaultRealizeOptions();

  static RealizeOptions DefaultRealizeOptions();
  bool IsValid(std::string* error) const;
};

struct SimulationConfig {
  std::string file;          // Where it was loaded from.
  double time_step = 0.5;    // Seconds per control tick, > 0.
  int world_substeps = 5;    // Integration steps per tick, >= 1.
  double duration = 200.0;   // Seconds, > 0.
  Workspace area;            // The workspace; intruders outside it have left.
  std::vector<double> snapshot_times;  // Seconds: the pictures.
  std::vector<VehicleSpec> vehicles;   // Controlled and uncontrolled.
  std::vector<Obstacle> obstacles;     // Block sight lines (and goals).
  std::vector<TaskSpec> tasks;
  MonitoringSpec monitoring;
  ControllerOptions controller;

  int FindVehicle(const std::string& id) const;  // index or -1
};

// Loads and validates the simulation file (docs/simulation.md, "File
// format").  On bad input returns nullopt and fills *error (never null) with
// a FILE:LINE:COL message.
std::optional<SimulationConfig> LoadSimulationConfig(const std::string& path, Error* error);
std::optional<SimulationConfig> ParseSimulationConfig(const std::string& yaml_text,
                                                      const std::string& file_name,
                                                      Error* error);

// ----------------------------------------------------------------- world --

// One entity as observed at one instant.
struct EntityState {
  std::string id;
  Vec2 position;
  double heading = 0.0;  // Radians, counter-clockwise from +x.
  double speed = 0.0;    // m/s.
  bool present = true;   // False before an intruder appears / after it left.
};
bool operator==(const EntityState& a, const EntityState& b);
std::ostream& operator<<(std::ostream& os, const EntityState& state);

// Every entity of the configuration, in configuration order.
struct WorldState {
  double time = 0.0;
  std::vector<EntityState> entities;

  const EntityState* Find(const std::string& id) const;  // null when absent
};
bool operator==(const WorldState& a, const WorldState& b);

// A flight-director command (AMASE's FlightDirectorAction): hold this
// heading and airspeed until the next one.
struct FlightCommand {
  double heading = 0.0;  // Radians, counter-clockwise from +x.
  double speed = 0.0;    // Airspeed, m/s.
};
bool operator==(const FlightCommand& a, const FlightCommand& b);
std::ostream& operator<<(std::ostream& os, const FlightCommand& command);

// Where positions come from.
class World {
 public:
  virtual ~World() = default;
  virtual WorldState State() const = 0;
  // Moves time forward by `seconds`: a controlled vehicle with a command
  // flies it, one with only a goal flies towards it (kAgile: SteerTowards;
  // kAmase: AMASE's waypoint follower), one with neither keeps its course.
  virtual void Advance(const std::map<std::string, Vec2>& goals,
                       const std::map<std::string, FlightCommand>& commands,
                       double seconds) = 0;
  void Advance(const std::map<std::string, Vec2>& goals, double seconds) {
    Advance(goals, {}, seconds);
  }
};

// OpenAMASE's aircraft (VehicleKind::kAmase) between two frames: the
// autopilot's commanded heading and airspeed and the bank angle.
struct AmaseFlight {
  double bank = 0.0;             // Radians, positive turning left (counter-clockwise).
  double command_heading = 0.0;  // Radians, counter-clockwise from +x.
  double command_speed = 0.0;    // m/s.
  bool initialized = false;      // False until the first command or frame.
};

// One AMASE frame (KinematicFlight.step) of `seconds` (AMASE: 1/30 s) for
// `state` flying `flight`'s commands.  Exposed for tests.
EntityState AmaseFrame(const EntityState& state, const VehicleModel& model, AmaseFlight* flight,
                       double seconds);

// Our own world: scripted uncontrolled entities and the fixed-wing model
// (docs/simulation.md, "Vehicle model").  Deterministic.
class KinematicWorld : public World {
 public:
  explicit KinematicWorld(const SimulationConfig& config);
  WorldState State() const override;
  using World::Advance;
  void Advance(const std::map<std::string, Vec2>& goals,
               const std::map<std::string, FlightCommand>& commands, double seconds) override;

 private:
  struct Vehicle {
    const VehicleSpec* spec;
    EntityState state;
    std::optional<Vec2> last_goal;
    Vec2 goal_velocity;
    AmaseFlight flight;  // kAmase: the autopilot's state
    // kAmase: commands not acting yet (model.command_delay), with the time
    // they act from, in time order.
    std::deque<std::pair<double, FlightCommand>> pending;
  };
  void Script(Vehicle* vehicle) const;
  std::optional<Vec2> Evasion(const Vehicle& vehicle) const;
  const SimulationConfig* config_;
  double time_ = 0.0;
  std::vector<Vehicle> vehicles_;
};

// One step of the fixed-wing guidance law: the new state after `seconds`
// flying towards `goal`, which moves at `goal_velocity`.  Exposed for tests
// and for bridges that simulate their own vehicles.
EntityState SteerTowards(const EntityState& state, const VehicleModel& model, Vec2 goal,
                         Vec2 goal_velocity, double seconds);

// ------------------------------------------------------------ controller --

// A current task and who holds it.
struct TaskStatus {
  std::string id;
  std::string type;                 // "centroid", "relay", "monitor"
  std::vector<std::string> robots;  // empty: not assigned (declined so far)
  std::string target;               // monitor: the intruder
  double since = 0.0;               // when the task appeared
};
bool operator==(const TaskStatus& a, const TaskStatus& b);

// A task the controller did not accept on this tick, and why (the log's
// "declined" and summary.json's).  It is offered again later.
struct DeclinedTask {
  std::string task;
  std::string reason;
};
bool operator==(const DeclinedTask& a, const DeclinedTask& b);

// Everything the controller decided in one tick: the log line.
struct TickRecord {
  int tick = 0;
  double time = 0.0;
  std::vector<TaskStatus> tasks;     // in creation order
  std::vector<std::string> events;   // "detected v5", "assigned monitor-v5 to v2", ...
  std::vector<DeclinedTask> declined;  // the offers declined on this tick
  bool compatible = true;            // symbolic verdict of the assigned setting
  std::string realize_status;        // RealizeStatusName, "none" without tasks
  std::vector<std::string> violated; // the plan's violated constraints
  std::string reason;                // Realize's reason when not realized
  bool goals_kept = false;           // not realized: the last feasible goals ...
  std::vector<std::string> goals_kept_by;  // ... of these vehicles (others: the attempt)
  // ControllerOptions::plan_centre_speed: which plan was taken, "reachable"
  // (every task, every centre within reach), "standing" (within reach,
  // without the tasks of lower priority) or "unbounded"; "" when off.
  std::string plan_bound;
  std::map<std::string, Vec2> goals;
  // Orbit motion (ControllerOptions::motion): each vehicle's flight command.
  std::map<std::string, FlightCommand> commands;
  // The vehicles whose command the collision avoidance changed on this
  // tick (ControllerOptions::avoidance), in configuration order.
  std::vector<std::string> avoided;
  WorldState observed;               // the positions the tick started from
  // The tasks' constraints evaluated at the observed positions (what holds
  // now), then one "separation" report per present vehicle.
  std::vector<ConstraintReport> holds;
  int realize_solves = 0;            // Ceres solves (deterministic)
};
bool operator==(const TickRecord& a, const TickRecord& b);

// The per-tick loop without the world: feed observations, read goals.
class Controller {
 public:
  // `config` must outlive the controller; asserts config.controller.IsValid().
  explicit Controller(const SimulationConfig& config);
  ~Controller();
  Controller(Controller&&) noexcept;
  Controller& operator=(Controller&&) noexcept;

  // One tick: update tasks, assign, realize, choose goals.  Entities missing
  // from `observed` count as absent.
  const TickRecord& Step(const WorldState& observed);
  // The goals of the last Step (by controlled vehicle id).
  const std::map<std::string, Vec2>& goals() const;
  // Its flight commands (empty unless ControllerOptions::motion is kOrbit).
  const std::map<std::string, FlightCommand>& commands() const;
  // The scenario handed to Realize in the last Step (for pictures).
  const Scenario& scenario() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Evaluates the constraints of `scenario`'s tasks (with their real ranges and
// tolerances) at `state`, plus separation of the present entities.
std::vector<ConstraintReport> EvaluateConstraints(const Scenario& scenario,
                                                  const SimulationConfig& config,
                                                  const WorldState& state);

// ------------------------------------------------------------ simulation --

struct SimulationOptions {
  // Simulated seconds; <= 0 = the configuration's duration.  Default 0.
  double seconds = 0.0;
  bool IsValid(std::string* error) const;
};

// Figures of merit of a run (docs/simulation.md, "Tests").
struct SimulationMetrics {
  int ticks = 0;
  // Ticks with at least one intruder present and in the area, and among them
  // those in which two different vehicles each hold a centroid task and a
  // monitoring task.
  int intruder_ticks = 0;
  int multitask_ticks = 0;
  std::vector<std::string> multitaskers;  // vehicles that did so, sorted
  // After the escort first holds at the observed positions: ticks, and ticks
  // it holds.  Same for the relay (range and sight, both ends).
  int escort_ticks = 0;
  int escort_hold_ticks = 0;
  int relay_ticks = 0;
  int relay_hold_ticks = 0;
  double min_separation_margin = 0.0;  // metres; < 0 = a collision
  int not_realized_ticks = 0;

  double multitask_fraction() const;
  double escort_fraction() const;
  double relay_fraction() const;
};
std::ostream& operator<<(std::ostream& os, const SimulationMetrics& metrics);

struct SimulationResult {
  std::vector<TickRecord> ticks;
  // The scenario of each tick (Controller::scenario()), for the pictures.
  std::vector<Scenario> scenarios;
  SimulationMetrics metrics;
};

// Runs the configuration in a KinematicWorld.  Deterministic.
SimulationResult RunSimulation(const SimulationConfig& config, const SimulationOptions& options);
// The same loop on any world.
SimulationResult RunSimulation(const SimulationConfig& config, const SimulationOptions& options,
                               World* world);

SimulationMetrics ComputeMetrics(const SimulationConfig& config,
                                 const std::vector<TickRecord>& ticks);

// --------------------------------------------------------------- outputs --

// One JSON object on one line (no newline), deterministic.
std::string TickToJson(const TickRecord& record);
// The whole log: one line per tick.
std::string LogJsonl(const SimulationResult& result);
// A Fig. 4 style picture of tick `index`.
std::string SnapshotSvg(const SimulationConfig& config, const SimulationResult& result,
                        int index);
// An animated SVG (SMIL) of the whole run, `speedup` simulated seconds per
// second of playback.
std::string AnimationSvg(const SimulationConfig& config, const SimulationResult& result,
                         double speedup);
// time, then one column per task constraint (margin at the observed
// positions, empty while the task does not exist).
std::string MarginsCsv(const SimulationResult& result);

// How well one task held (summary.json, docs/simulation.md "Outputs"):
// counted from the first tick on which its coalition met all its
// constraints at the observed positions, the ticks it existed and, among
// them, those on which all its constraints held there.
struct TaskHeld {
  std::string id;
  std::string type;  // "centroid", "relay", "monitor"
  int ticks = 0;     // 0 = never met
  int held = 0;
  // The time of the first tick on which the task had a coalition (it was
  // accepted); nullopt = never accepted.
  std::optional<double> accepted_at;
  double held_fraction() const;  // held / ticks; 0 when ticks == 0
};
bool operator==(const TaskHeld& a, const TaskHeld& b);
std::ostream& operator<<(std::ostream& os, const TaskHeld& task);  // "escort (centroid) held 401/401 ticks"

// How long one intruder (a MonitoringSpec target) was monitored while it
// mattered (summary.json's "intruders").  monitorable_ticks: ticks on which
// it is present, inside the area and within monitoring.detection_range of
// the convoy (the `at` entity of the first centroid task on an entity);
// monitored_ticks: those among them on which its monitoring task
// ("monitor-" + target) exists, has a coalition and every constraint of it
// holds at the observed positions.  Unlike TaskHeld::held_fraction it counts
// from the first monitorable tick, so a late or lost task shows.
struct IntruderCoverage {
  std::string target;
  int monitorable_ticks = 0;
  int monitored_ticks = 0;
  double coverage() const;  // monitored / monitorable; 0 when monitorable == 0
};
bool operator==(const IntruderCoverage& a, const IntruderCoverage& b);
// "v5 monitored 120/134 monitorable ticks"
std::ostream& operator<<(std::ostream& os, const IntruderCoverage& c);

// The closest two present vehicles came: over all ticks and pairs, the
// smallest distance between their observed positions minus both radii.
struct ClosestApproach {
  double clearance = 0.0;  // metres; < 0 = they overlapped
  std::string first, second;  // the pair, in configuration order
  double time = 0.0;          // seconds, the first tick it happened
};
bool operator==(const ClosestApproach& a, const ClosestApproach& b);
std::ostream& operator<<(std::ostream& os, const ClosestApproach& c);  // "v2-v3 12.5 m at 31 s"

// A declined offer with the time of its tick (summary.json's "declined").
struct DeclinedAt {
  std::string task;
  double time = 0.0;
  std::string reason;
};
bool operator==(const DeclinedAt& a, const DeclinedAt& b);
std::ostream& operator<<(std::ostream& os, const DeclinedAt& d);  // "monitor-v5 at 40 s: reason"

// Everything summary.json holds.
struct RunSummary {
  std::vector<TaskHeld> tasks;             // in order of first appearance
  std::vector<IntruderCoverage> intruders;  // in MonitoringSpec::targets order
  std::optional<ClosestApproach> closest_approach;  // nullopt: never two present
  // The same between aircraft only: vehicles not marked `ground` (the
  // convoy on the road and the station are), as the "separation" reports.
  std::optional<ClosestApproach> closest_aircraft_approach;
  std::vector<DeclinedAt> declined;        // in tick order
};
bool operator==(const RunSummary& a, const RunSummary& b);
// One line per task and intruder, then the closest approaches and the
// number of declined offers.
std::ostream& operator<<(std::ostream& os, const RunSummary& summary);

// Accumulates the summary tick by tick (the bridge counts as it goes).
// Default-constructed it counts the tasks and the declined offers only;
// given the configuration (which must outlive it) also the intruders'
// coverage and the closest approach.
class HeldCounter {
 public:
  HeldCounter() = default;
  explicit HeldCounter(const SimulationConfig& config);
  void Add(const TickRecord& record);
  const std::vector<TaskHeld>& tasks() const { return summary_.tasks; }
  const RunSummary& summary() const { return summary_; }

 private:
  const SimulationConfig* config_ = nullptr;
  std::string convoy_;  // the centroid task's entity, "" = none
  std::vector<bool> aircraft_;  // by vehicle index: not VehicleSpec::ground
  RunSummary summary_;
  std::vector<bool> met_;
};
std::vector<TaskHeld> HeldFractions(const std::vector<TickRecord>& ticks);
// The whole summary of a run (HeldCounter over its ticks, with `config`).
RunSummary Summarize(const SimulationConfig& config, const std::vector<TickRecord>& ticks);
// {"tasks": [{"id", "type", "held_fraction", "ticks", "held", "accepted_at"},
// ...], "intruders": [{"target", "monitorable_ticks", "monitored_ticks",
// "coverage"}, ...], "closest_approach" and "closest_aircraft_approach":
// {"clearance", "between", "time"} or null, "declined": [{"task", "time",
// "reason"}, ...]}, keys sorted, one line, deterministic (docs/simulation.md
// "Outputs").
std::string SummaryJson(const RunSummary& summary);
// The same with the tasks only (empty intruders and declined, no closest
// approach).
std::string SummaryJson(const std::vector<TaskHeld>& tasks);

struct OutputOptions {
  std::string prefix;          // File name prefix ("convoy-").  Default "".
  bool log = true;             // Write PREFIXlog.jsonl.
  // PREFIXsummary.json (SummaryJson) is always written.
  bool animation = true;       // Write PREFIXanimation.svg.
  bool plot = true;            // Run the plot script (PNG + SVG).
  std::string python = "/usr/bin/python3";
  std::string plot_script;     // Default: sim/plot_margins.py of the source tree.
  double animation_speedup = 10.0;
};
// Writes every output into `directory` (created if missing), each through a
// temporary file renamed into place.  Returns false and sets *error on an
// I/O failure; *notes receives the names written and "plot skipped: ..."
// messages.
bool WriteOutputs(const SimulationConfig& config, const SimulationResult& result,
                  const std::string& directory, const OutputOptions& options,
                  std::vector<std::string>* notes, std::string* error);

}  // namespace sim
}  // namespace mtmr

#endif  // MTMR_SIMULATION_H_
