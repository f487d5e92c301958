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

}  // namespace amase
}  // namespace mtmr

#endif  // MTMR_LMCP_AMASE_EXPORT_H_
