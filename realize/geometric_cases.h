// Scenarios infeasible only through geometry, for testing and measuring the
// geometric certificates (docs/realize.md, "Geometric certificates"): the
// kinds the realize issue (24) found unproven, each drawn at random sizes,
// positions and rotations, every one infeasible by construction with a
// margin far above the 4-decimal rounding of its file.  The convex part
// (ranges, workspace) of each holds, so no convex certificate applies.
//
// Example:
//   mtmr::GeometricCase c = mtmr::GenerateGeometricCase(mtmr::GeometricKind::kSealedRoom, 3);
//   mtmr::Realization r = mtmr::Realize(c.scenario, {}, nullptr);
//   // r.status == kProvenInfeasible, r.certificate == c.expected_certificate
#ifndef MTMR_REALIZE_GEOMETRIC_CASES_H_
#define MTMR_REALIZE_GEOMETRIC_CASES_H_

#include <cstdint>
#include <string>

#include "mtmr/scenario.h"

namespace mtmr {

enum class GeometricKind {
  // A monitor with a sight line to a target in a closed room (a polygon with
  // a hole, or four overlapping walls): the robot is wider than the room, or
  // a second monitor keeps it outside.  One robot.
  kSealedRoom,
  // A target at the end of a pocket narrower than the robot, the range too
  // short to reach out of it.  One robot.
  kNarrowPocket,
  // A target 50 to 60 m down a corridor narrower than the robot, seen only
  // along the corridor; the range reaches less than the robot's radius out
  // of its mouth.  One robot.
  kCorridorSight,
  // A relay with sight lines between two targets on either side of a wall
  // that spans the workspace.  One robot.
  kRelayAcrossWall,
  // A target in the strip between the workspace's west edge and an obstacle,
  // narrower than the robot, the range too short to leave it.  One robot.
  kStrip,
  // 3 to 6 robots, all within range of one target, one more than fit there
  // pairwise separated.
  kPacking,
  // Two monitors on either side of a wall that spans the workspace and a
  // relay with sight lines between them (sight_separation).  Three robots;
  // the monitors see their targets on even seeds, on odd ones they have only
  // ranges, too short to reach the wall.
  kMonitorsAcrossWall,
  // 6 to 14 robots within range of a target at the bottom of a pocket a
  // little wider than a robot, the range too short to leave it: more than
  // fit in the pocket (by the area bound on the rectangle of the centres,
  // with 10 % to spare), far fewer than fit in the range disk
  // (region_packing).
  kPocketPacking,
};
constexpr int kGeometricKindCount = 8;
// "sealed_room", "narrow_pocket", "corridor_sight", "relay_across_wall",
// "strip", "packing", "monitors_across_wall", "pocket_packing".
const char* GeometricKindName(GeometricKind kind);

struct GeometricCase {
  GeometricKind kind = GeometricKind::kSealedRoom;
  bool single_robot = true;  // Infeasible through one robot's own constraints.
  // The certificate that proves it ("empty_region", "disk_packing",
  // "sight_separation", "region_packing").
  std::string expected_certificate;
  std::string yaml;   // The scenario file (ParseScenario).
  Scenario scenario;  // yaml, parsed.
};

// Deterministic in (kind, seed) (its own generator, no global state).
// Aborts (asserts) if the generated text does not parse: a bug here.
GeometricCase GenerateGeometricCase(GeometricKind kind, std::uint64_t seed);

}  // namespace mtmr

#endif  // MTMR_REALIZE_GEOMETRIC_CASES_H_
