// Velocities of observed entities from their successive positions (issue
// 28): the controller never reads an uncontrolled entity's reported speed or
// heading (AMASE fills Groundspeed only for aircraft, so the bridge reports
// the convoy and the intruders at speed 0), nor its scripted route.
//
// The estimate is the least-squares slope of position over time through the
// observations of the last `window` seconds (at least two), so one noisy
// position moves it little; an entity that was absent, or that jumped
// farther than max_speed allows, starts afresh.
//
// Example:
//   VelocityEstimator velocities;
//   velocities.Observe(observed);            // every tick
//   Vec2 v = velocities.Velocity("v5");      // {0, 0} until seen twice
#ifndef MTMR_SIM_VELOCITY_H_
#define MTMR_SIM_VELOCITY_H_

#include <deque>
#include <map>
#include <string>
#include <utility>

#include "mtmr/simulation.h"
#include "mtmr/vec2.h"

namespace mtmr {
namespace sim {

class VelocityEstimator {
 public:
  // `window`: seconds of history the slope is fitted over (default 2 s,
  // > 0).  `max_speed`: a step implying more than this (m/s) is a jump
  // (re-appearance, a new track) and restarts the entity's history.
  explicit VelocityEstimator(double window = 2.0, double max_speed = 200.0);
  // Adds one observation; entities absent from it (or not present) are
  // forgotten.  Times must not decrease.
  void Observe(const WorldState& state);
  // Adds one position of `id` at `time` (seconds), forgetting nothing else:
  // for sources that report entities one at a time at their own times (the
  // AMASE bridge feeds each state as it arrives, so an entity that stayed
  // silent in an instant is not taken to stand still).  A time earlier than
  // the entity's last one is ignored; the same time replaces the position.
  void ObserveOne(const std::string& id, double time, Vec2 position);
  // The estimated velocity of `id`, m/s; {0, 0} when it has been observed
  // fewer than twice since it last appeared.
  Vec2 Velocity(const std::string& id) const;
  // Whether `id` has an estimate (two observations or more).
  bool Known(const std::string& id) const;

 private:
  double window_;
  double max_speed_;
  std::map<std::string, std::deque<std::pair<double, Vec2>>> history_;
};

}  // namespace sim
}  // namespace mtmr

#endif  // MTMR_SIM_VELOCITY_H_
