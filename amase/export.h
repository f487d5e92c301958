// Writes an mtmr scenario as an OpenAMASE scenario file: robots become
// controlled air vehicles (lmcp::AirVehicleConfiguration + initial lmcp::AirVehicleState),
// targets uncontrolled entities (lmcp::EntityConfiguration + lmcp::EntityState), obstacles
// keep-out zones and the workspace a keep-in zone, all at time 0.
//
// Coordinates: the scenario's metres (x east, y north) are scaled by
// `scale` and mapped to latitude/longitude on the plane tangent to the
// sphere of radius kEarthRadius at the origin (equirectangular
// approximation):
//   latitude  = origin_latitude  + degrees(scale * y / R)
//   longitude = origin_longitude + degrees(scale * x / (R * cos(origin_latitude)))
// Over a few kilometres its error is far below a metre's worth of the
// scenario's own tolerances.
//
// Vehicle ids: robots 1..n in file order, then targets n+1..n+m (AmaseIds).
#ifndef MTMR_LMCP_AMASE_EXPORT_H_
#define MTMR_LMCP_AMASE_EXPORT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "mtmr/error.h"
#include "mtmr/scenario.h"
#include "mtmr/simulation.h"
#include "mtmr/vec2.h"

namespace mtmr {
namespace amase {

// Equatorial radius of WGS 84, metres.
constexpr double kEarthRadius = 6378137.0;
// The default origin: the Dayton, Ohio area where AMASE's own example
// scenarios fly (near their SimulationView centre).
constexpr double kDefaultOriginLatitude = 39.78;
constexpr double kDefaultOriginLongitude = -84.09;

struct GeoPoint {
  double latitude = 0.0;   // Degrees.
  double longitude = 0.0;  // Degrees.
};

struct GeoFrame {
  double origin_latitude = kDefaultOriginLatitude;
  double origin_longitude = kDefaultOriginLongitude;
  double scale = 1.0;  // AMASE metres per scenario metre.

  GeoPoint ToGeo(Vec2 p) const;
  Vec2 FromGeo(GeoPoint g) const;  // The inverse of ToGeo.
};

struct AmaseExportOptions {
  GeoFrame frame;
  double duration = 600.0;  // Seconds of simulated time (ScenarioDuration).
  double altitude = 500.0;  // Metres MSL at which the robots fly.
  double speed = 25.0;      // Nominal airspeed of the robots, m/s.
  std::string name;         // ScenarioName; the scenario file's stem if empty.
};

// An exported entity and the AMASE id it gets.
struct AmaseEntity {
  int64_t id = 0;
  std::string name;            // The robot's or target's id in the scenario.
  bool controlled = false;     // A robot (air vehicle) rather than a target.
  Vec2 position;               // Scenario metres (before scaling).
  bool position_given = true;  // False: placed at the default (see notes).
};

// The entities in export order: robots then targets, ids from 1.
std::vector<AmaseEntity> AmaseEntities(const Scenario& scenario);

struct AmaseExport {
  std::string xml;
  std::vector<AmaseEntity> entities;
  std::vector<std::string> notes;  // Things the user should know (placements).
};

// Checks the options (origin latitude within +-80 degrees, longitude within
// +-180, positive finite scale, duration, speed, finite altitude) and writes
// the scenario.  On bad options returns false with *error naming the option.
bool ExportAmaseScenario(const Scenario& scenario, const AmaseExportOptions& options,
                         AmaseExport* out, Error* error);

// What a simulation file adds to an entity of its scenario (in
// AmaseEntities order): how it starts, flies or moves, and when it appears.
struct AmaseMotion {
  double heading = 0.0;  // Radians, counter-clockwise from +x (ours).
  double speed = 0.0;    // m/s; robots: airspeed; targets: the route's.
  const sim::VehicleModel* model = nullptr;  // Robots.
  const sim::Route* route = nullptr;         // Targets with a route.
  double appear_time = 0.0;                  // Targets: AMASE creates them then.
};

// ExportAmaseScenario plus what makes AMASE move what the simulation moves
// (docs/amase.md, "1. Export the scenario"), `motions` one per entity of
// AmaseEntities(scenario):
//   * a robot keeps its heading and speed; with a VehicleKind::kAmase model
//     its AirVehicleConfiguration carries the model's numbers explicitly
//     (NominalSpeed, MinimumSpeed, MaximumSpeed, every FlightProfile's
//     MaxBankAngle = max_bank), so AMASE flies exactly what `mtmr simulate`
//     simulates; otherwise they derive from options.speed as before;
//   * a target appears at its appear_time (its EntityConfiguration and
//     EntityState are events at that time) with its heading and speed, and
//     one with a route gets a FollowPathCommand (SinglePass; the last
//     waypoint's NextWaypoint is 0 so the path ends there and cannot loop).
// Asserts motions.size() == AmaseEntities(scenario).size().
bool ExportAmaseScenario(const Scenario& scenario, const std::vector<AmaseMotion>& motions,
                         const AmaseExportOptions& options, AmaseExport* out, Error* error);

}  // namespace amase
}  // namespace mtmr

#endif  // MTMR_LMCP_AMASE_EXPORT_H_
