// Orbits for aircraft that cannot stop (ControllerOptions::motion kOrbit,
// docs/simulation.md "Orbits"): Realize()'s goals become orbit centres and
// each tick every aircraft gets the heading and airspeed that keep it on its
// phase-locked reference point.  Internal to mtmr_sim.
#ifndef MTMR_SIM_ORBIT_H_
#define MTMR_SIM_ORBIT_H_

#include <map>
#include <string>
#include <vector>

#include <memory>

#include "geometry/geometry.h"
#include "mtmr/scenario.h"
#include "mtmr/simulation.h"

namespace mtmr {
namespace sim {

// The reference of one aircraft at time t: centre c(t) moving at w, phase
// omega t + theta.
struct OrbitReference {
  Vec2 centre;  // at time `time`
  double time = 0.0;
  Vec2 centre_velocity;
  double radius = 0.0;
  double omega = 0.0;  // rad/s, > 0 counter-clockwise
  double theta = 0.0;  // phase offset, rad
  Vec2 Position(double t) const;
  Vec2 Velocity(double t) const;
  Vec2 Acceleration(double t) const;
};

// The tracking law: the flight command that takes an AMASE aircraft at
// `state` onto `reference`, held for `hold` seconds (one tick).  Inverts
// AMASE's bank law (bank = max_bank (1 - exp(-8 |heading error|))) so that
// the aircraft banks as much as the turn needs.  With slow_turn_angle > 0
// (ControllerOptions::slow_turn_angle) a heading error beyond it lowers the
// airspeed towards min_speed, reached 60 degrees further.
FlightCommand TrackOrbit(const EntityState& state, const VehicleModel& model,
                         const OrbitReference& reference, double t, double hold,
                         double gain, double max_correction, double slow_turn_angle = 0.0);

// The speed relative to a centre moving at `centre_speed` at which an
// aircraft of `model` circles it, closest to `preferred`, with its airspeed
// inside [lo, hi] = [min_speed + margin, max_speed - margin]: the fast
// branch (min(preferred, hi - w), allowed to undershoot lo upwind by 5 m/s)
// while the centre is slow; the slow branch (min(preferred, w - lo, hi -
// w): it flies along with the centre and drifts round it) once the centre
// is faster than lo; between the two, the fast branch.
double CirclingSpeed(double centre_speed, const VehicleModel& model, double preferred,
                     double margin);

// The angles (relative to robot 0) at which vectors of lengths `radii`
// cancel, or come closest to: 2 pi k / n for equal radii, the triangle of
// the three for n = 3 (the longest opposite the others when it is longer
// than their sum), 2 pi k / n otherwise.
std::vector<double> CancellingSlots(std::vector<double> radii);

// `obstacle` grown outwards by `margin` (mitred corners, at most 3 margin
// out; the obstacle itself when the result would not be simple).  Holes are
// dropped.  Defined in controller.cc.
Obstacle Inflate(const Obstacle& obstacle, double margin);

// The first point to fly at from `from` to reach `to` without crossing the
// obstacles of `map` (the shortest path over the corners `corners`, each
// already pushed a little outside them): `to` itself when the segment is
// clear, or when no path exists (`from` or `to` inside an obstacle).
Vec2 TransitWaypoint(const geometry::ObstacleMap& map, const std::vector<Vec2>& corners, Vec2 from,
                     Vec2 to);

// What the tracking law of one aircraft follows on a tick: TrackOrbit(state,
// model, reference, t, time_step, gain, max_correction, slow_turn_angle)
// gives its command at any time t, so that a prediction can fly the
// guidance forward (sim/avoidance.h).
struct OrbitGuidance {
  OrbitReference reference;
  double gain = 0.0;
  double max_correction = 0.0;
  double slow_turn_angle = 0.0;
};

class OrbitPlanner {
 public:
  explicit OrbitPlanner(const SimulationConfig& config);
  // The commands of one tick: `centres` are the goals (by robot id), `plan`
  // the tasks they were planned for (centroid coalitions are phase-locked).
  std::map<std::string, FlightCommand> Commands(const WorldState& observed,
                                                const std::vector<Task>& tasks,
                                                const std::map<std::string, Vec2>& centres);
  // The guidance of each aircraft of the last Commands() (by id).
  const std::map<std::string, OrbitGuidance>& guidance() const { return guidance_; }

 private:
  struct Orbit {
    Vec2 centre;
    Vec2 velocity;
    double last_time = 0.0;
  };
  // A phase clock: the reference angle of a group's robot 0 (a centroid
  // coalition, phase-locked) or of one unlocked aircraft, advanced every
  // tick by the group's angular rate.
  struct Clock {
    double phase = 0.0;
    double last_time = 0.0;
  };
  const SimulationConfig& config_;
  std::map<std::string, Orbit> orbits_;
  std::map<std::string, Clock> clocks_;
  std::map<std::string, OrbitGuidance> guidance_;
  // Transits (an aircraft more than two radii from its centre) go round the
  // obstacles grown by obstacle_plan_margin, over the corners of those grown
  // a little more.
  geometry::ObstacleMap grown_;
  std::vector<Vec2> corners_;
};

}  // namespace sim
}  // namespace mtmr

#endif  // MTMR_SIM_ORBIT_H_
