// Collision avoidance between aircraft at one altitude (issue 28, item 6;
// docs/simulation.md "Separation"): a filter between the guidance (the
// orbit tracking law, sim/orbit.cc) and the aircraft.  Internal to mtmr_sim.
//
// Every tick, for each controlled OpenAMASE aircraft with a flight command,
// the law predicts where the guidance takes it over the next
// `avoidance_horizon` seconds: its model (AmaseFrame: bank law, roll rate,
// speed lag, command_delay; the present bank estimated by flying the last
// tick again with the commands it was sent) flying the tracking law on its
// orbit reference tick after tick (OrbitGuidance).  Every other aircraft: a
// controlled one on its own guidance; an uncontrolled one (an intruder),
// known only by its observed positions (never its route, never its reported
// speed or heading), on several futures: straight on at the velocity
// VelocityEstimator fitted to them and at the velocity of its last step
// (the fit lags a turn by a second or more), and, over the first 4 s,
// turning at the rate its last two steps turned and at
// avoidance_intruder_turn_rate right and left (the turns it may be
// starting).  When its last two steps tell its velocity from now (a corner
// of its route solved from the last step's chord at constant speed, or a
// straight leg), it flies straight on at that one, and the other straight
// futures are only possible, as the turns are; and it may turn pi/2 right
// or left at once (a corner now), which only costs in the choice.  Vehicles marked `ground` are flown over and ignored.  When a
// predicted pair comes closer (against an intruder: on any of its futures)
// than their radii + separation_distance + avoidance_margin (+
// avoidance_intruder_margin against an uncontrolled one), the aircraft
// involved choose among sampled manoeuvres (a sampled velocity obstacle):
// the guidance's bank changed by 1/4, 1/2, 1 or 2 times max_bank either way
// (clamped), or a turn 0.6 or 1.2 rad right or left of the guidance's
// heading, each at the guidance's airspeed, 5 m/s slower or faster,
// min_speed or max_speed (and the guidance's heading at those speeds),
// flown for 1, 3 or 6 ticks before the guidance takes over again, each
// rolled forward the same way.  The one chosen is the nearest the
// guidance's (the smallest mean distance between its predicted path and the
// guidance's) among those that keep the predicted separation from every
// future; when none does, the one that comes least close to the straight
// futures and, among those, to the turning ones (a turn that cannot be
// escaped does not decide against the paths flown straight on).  Coming
// closer than required to an intruder's sharp turns adds the shortfall to
// the deviation.  Only the
// first tick of it is sent; the next tick chooses again.
//
// Responsibility: the aircraft of a conflict are taken in the order of the
// deviation their best candidate needs (against the others' guidance
// paths); each one still predicted too close to another's path (the
// guidance's, or the one it chose) chooses against them, at most three
// rounds: so between two controlled aircraft the one that can give way at
// less cost does, and the other only adds what is missing.  With
// avoidance_reciprocal both first take half, as in reciprocal velocity
// obstacles (each checks its own deviation doubled against the other's
// guidance path).  Against an uncontrolled aircraft, which does not
// cooperate, an aircraft takes all of it.  Ties go to the right turn, and
// avoiding to the other side than on the last tick costs 3 m of deviation.
// Deterministic: configuration order, no randomness, no clock.
//
// Inputs: the observation of the tick (WorldState), the velocities of the
// uncontrolled entities (VelocityEstimator), the orbit guidance of the tick
// and the guidance's commands.
// Output: the commands, changed only for aircraft predicted to come too
// close; the ids changed.  It never fails; nothing near: no change.
//
// Example:
//   CollisionAvoidance avoidance(config);            // config outlives it
//   velocities.Observe(observed);                    // every tick
//   std::vector<std::string> changed =
//       avoidance.Filter(observed, velocities, orbits.guidance(), &commands);
#ifndef MTMR_SIM_AVOIDANCE_H_
#define MTMR_SIM_AVOIDANCE_H_

#include <deque>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mtmr/simulation.h"
#include "sim/orbit.h"
#include "sim/velocity.h"

namespace mtmr {
namespace sim {

class CollisionAvoidance {
 public:
  // Reads the vehicles, the tick (time_step) and ControllerOptions'
  // separation_distance, avoidance_margin, avoidance_horizon,
  // avoidance_intruder_margin, avoidance_intruder_turn_rate and
  // avoidance_reciprocal from `config`, which must outlive the filter.
  explicit CollisionAvoidance(const SimulationConfig& config);

  // Filters the guidance's commands of the tick observed in `observed`
  // (times must increase from call to call): replaces the command of each
  // aircraft that must give way and returns their ids in configuration
  // order.  Remembers the commands it leaves, to estimate each aircraft's
  // bank on the next call, and the last three positions of each
  // uncontrolled aircraft (call it every tick, so that they are the last
  // ticks').
  // `guidance` (OrbitPlanner::guidance(), may be empty) is what the
  // tracking law of each aircraft follows: with it, a manoeuvre's prediction
  // hands back to the guidance after the manoeuvre, and the guidance's own
  // command is predicted as the guidance flown on; without it, a command is
  // predicted held.
  std::vector<std::string> Filter(const WorldState& observed, const VelocityEstimator& velocities,
                                  const std::map<std::string, OrbitGuidance>& guidance,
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

  // The futures of uncontrolled aircraft `id` besides straight on at its
  // fitted velocity, from its last observed positions (tracks_): appends
  // to *sure straight on at its last step's velocity, to *turning the
  // turns right and left at `turn_rate` (rad/s, 0: none) and on at the turn
  // rate of its last two steps, and to *sharp the turns of pi/2 right and
  // left at once; nothing before it was seen twice.  Sets *speed to its
  // last step's speed (0: not seen twice; after a corner, the speed before
  // it).  When the last two steps tell its velocity from now (a corner
  // solved from the last step's chord at constant speed, or a straight
  // leg), sets *known and *velocity, and the last step goes to *turning
  // instead (the caller moves the fitted velocity's path there too).
  void Futures(const std::string& id, int steps, double turn_rate,
               std::vector<std::vector<Vec2>>* sure, std::vector<std::vector<Vec2>>* turning,
               std::vector<std::vector<Vec2>>* sharp, double* speed, Vec2* velocity,
               bool* known) const;

  const SimulationConfig& config_;
  std::map<std::string, Memory> memory_;
  // The last three observations (time, position) of each uncontrolled
  // aircraft present.
  std::map<std::string, std::deque<std::pair<double, Vec2>>> tracks_;
};

}  // namespace sim
}  // namespace mtmr

#endif  // MTMR_SIM_AVOIDANCE_H_
