// Collision avoidance between aircraft at one altitude (issue 28, item 6;
// docs/simulation.md "Separation"): a filter between the guidance (the
// orbit tracking law, sim/orbit.cc) and the aircraft.  Internal to mtmr_sim.
//
// Every tick, for each controlled OpenAMASE aircraft with a flight command,
// the law predicts where the command takes it over the next
// `avoidance_horizon` seconds with the aircraft's own model (AmaseFrame:
// bank law, roll rate, speed lag, command_delay), and where every other
// aircraft goes: a controlled one on its own command, an uncontrolled one
// (an intruder) straight on at the velocity VelocityEstimator fitted to its
// observed positions (never its route, never its reported speed).  Vehicles
// marked `ground` are flown over and ignored.  When a predicted pair comes
// closer than their radii + separation_distance + avoidance_margin, the
// aircraft involved choose among sampled commands (a sampled velocity
// obstacle: seven bank levels from full right to full left, each at the
// guidance's airspeed, min_speed and max_speed, and the guidance's heading
// at those speeds), each rolled forward the same way, the one nearest the
// guidance's (the smallest mean distance between the two predicted paths)
// among those that keep the predicted separation; none does: the one that
// comes least close.
//
// Responsibility: between two controlled aircraft it is shared
// (reciprocal, as in reciprocal velocity obstacles: each checks its own
// deviation doubled against the other's guidance path, so that each takes
// half); then every aircraft still predicted too close to another's chosen
// path chooses again against the chosen paths (full responsibility), at
// most three rounds.  Against an uncontrolled aircraft, which does not
// cooperate, an aircraft takes all of it.  Ties go to the right turn.
// Deterministic: configuration order, no randomness, no clock.
//
// Inputs: the observation of the tick (WorldState), the velocities of the
// uncontrolled entities (VelocityEstimator) and the guidance's commands.
// Output: the commands, changed only for aircraft predicted to come too
// close; the ids changed.  It never fails; nothing near: no change.
//
// Example:
//   CollisionAvoidance avoidance(config);            // config outlives it
//   velocities.Observe(observed);                    // every tick
//   std::vector<std::string> changed =
//       avoidance.Filter(observed, velocities, &commands);
#ifndef MTMR_SIM_AVOIDANCE_H_
#define MTMR_SIM_AVOIDANCE_H_

#include <map>
#include <string>
#include <vector>

#include "mtmr/simulation.h"
#include "sim/velocity.h"

namespace mtmr {
namespace sim {

class CollisionAvoidance {
 public:
  // Reads the vehicles, the tick (time_step) and ControllerOptions'
  // separation_distance, avoidance_margin and avoidance_horizon from
  // `config`, which must outlive the filter.
  explicit CollisionAvoidance(const SimulationConfig& config);

  // Filters the guidance's commands of the tick observed in `observed`
  // (times must increase from call to call): replaces the command of each
  // aircraft that must give way and returns their ids in configuration
  // order.  Remembers the commands it leaves, to estimate each aircraft's
  // bank on the next call.
  std::vector<std::string> Filter(const WorldState& observed, const VelocityEstimator& velocities,
                                  std::map<std::string, FlightCommand>* commands);

 private:
  // What the filter knows of an aircraft from the last tick.
  struct Memory {
    EntityState state;
    double time = 0.0;
    double bank = 0.0;            // estimated at `time`
    FlightCommand acting;         // flying at `time` until command_delay passed
    FlightCommand sent;           // the command left at `time`
    int side = 0;                 // avoided to: -1 right, +1 left, 0 not
  };
  // The bank of aircraft `spec` now: its last state flown forward with the
  // commands it was sent (AmaseFrame), or 0 when first seen.  Sets *acting
  // to the command flying now.
  double EstimateBank(const VehicleSpec& spec, const EntityState& now, double time,
                      FlightCommand* acting) const;

  const SimulationConfig& config_;
  std::map<std::string, Memory> memory_;
};

}  // namespace sim
}  // namespace mtmr

#endif  // MTMR_SIM_AVOIDANCE_H_
