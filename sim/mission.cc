// The mission generator of the convoy family and its plausibility check
// (include/mtmr/mission.h, docs/missions.md).
#include "mtmr/mission.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>

namespace mtmr {
namespace sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Uniform draws from std::mt19937_64 (whose sequence the standard fixes),
// converted here rather than by <random>'s distributions (which it does not).
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  double Uniform(double low, double high) {
    return low + (high - low) * (static_cast<double>(engine_() >> 11) * 0x1.0p-53);
  }
  int Integer(int low, int high) {  // in [low, high]
    return low + static_cast<int>(engine_() % static_cast<uint64_t>(high - low + 1));
  }
  bool Coin() { return (engine_() >> 63) != 0; }
  double Sign() { return Coin() ? 1.0 : -1.0; }

 private:
  std::mt19937_64 engine_;
};

Vec2 Direction(double angle) { return {std::cos(angle), std::sin(angle)}; }
Vec2 Left(Vec2 d) { return {-d.y, d.x}; }
Vec2 Unit(Vec2 d) {
  const double n = Norm(d);
  return n > 0.0 ? (1.0 / n) * d : Vec2{1.0, 0.0};
}
double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

double PointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double l2 = Dot(d, d);
  const double t = l2 > 0.0 ? std::clamp(Dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return Norm(p - (a + t * d));
}

bool SegmentsCross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = Cross(b - a, c - a), d2 = Cross(b - a, d - a);
  const double d3 = Cross(d - c, a - c), d4 = Cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

double SegmentSegmentDistance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (SegmentsCross(a, b, c, d)) return 0.0;
  return std::min({PointSegmentDistance(a, c, d), PointSegmentDistance(b, c, d),
                   PointSegmentDistance(c, a, b), PointSegmentDistance(d, a, b)});
}

bool InsidePolygon(Vec2 p, const std::vector<Vec2>& polygon) {
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2 a = polygon[i], b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
      inside = !inside;
  }
  return inside;
}

// Distance from a polyline (or a point: one vertex) to a polygon's area: 0
// when they meet.
double PolylinePolygonDistance(const std::vector<Vec2>& line, const std::vector<Vec2>& polygon) {
  for (const Vec2& p : line)
    if (InsidePolygon(p, polygon)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 c = polygon[i], d = polygon[(i + 1) % polygon.size()];
    if (line.size() == 1) best = std::min(best, PointSegmentDistance(line[0], c, d));
    for (size_t k = 0; k + 1 < line.size(); ++k)
      best = std::min(best, SegmentSegmentDistance(line[k], line[k + 1], c, d));
  }
  return best;
}

double PolygonPolygonDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  std::vector<Vec2> ring = a;
  ring.push_back(a.front());
  return PolylinePolygonDistance(ring, b);
}

// Where a scripted entity is at `time` (sim/world.cc's Script): absent
// before it appears and, when it vanishes, after its route ends.
struct Track {
  Route route;
  double appear = 0.0;
  bool vanish = false;

  bool At(double time, Vec2* position, Vec2* direction = nullptr) const {
    if (time < appear - 1e-9) return false;
    double along = std::max(0.0, time - appear) * route.speed;
    for (size_t i = 0; i + 1 < route.waypoints.size(); ++i) {
      const Vec2 a = route.waypoints[i], b = route.waypoints[i + 1];
      const double length = Norm(b - a);
      if (along <= length && length > 0.0) {
        *position = a + (along / length) * (b - a);
        if (direction) *direction = Unit(b - a);
        return true;
      }
      along -= length;
    }
    *position = route.waypoints.back();
    if (direction) {
      const size_t n = route.waypoints.size();
      *direction = n >= 2 ? Unit(route.waypoints[n - 1] - route.waypoints[n - 2]) : Vec2{1, 0};
    }
    return !vanish;
  }
};

bool InArea(const Workspace& area, Vec2 p, double margin = 0.0) {
  return p.x >= area.min.x + margin && p.x <= area.max.x - margin && p.y >= area.min.y + margin &&
         p.y <= area.max.y - margin;
}

// The relay's reach from either end when planning: range * plan fraction,
// less the orbit it flies (sim/controller.cc plans ranges that short).
double PlannedReach(double range, const ControllerOptions& controller) {
  return range * controller.range_plan_fraction -
         (controller.motion == Motion::kOrbit ? controller.orbit_radius : 0.0);
}

// Whether some point within `reach` of both ends, inside the area, sees
// both with every sight line and the point itself at least `margin` from
// every obstacle (the controller plans around obstacles grown by
// obstacle_plan_margin): a grid across the lens between the ends.
bool RelayPointExists(Vec2 a, Vec2 b, double reach, const Workspace& area,
                      const std::vector<std::vector<Vec2>>& obstacles, double margin) {
  const Vec2 across = Left(Unit(b - a));
  auto clear = [&](const std::vector<Vec2>& line) {
    for (const auto& polygon : obstacles)
      if (PolylinePolygonDistance(line, polygon) < std::max(margin, 1e-6)) return false;
    return true;
  };
  for (int i = 1; i <= 9; ++i)
    for (int j = -8; j <= 8; ++j) {
      const Vec2 p = a + (i / 10.0) * (b - a) + (50.0 * j) * across;
      if (Norm(p - a) > reach || Norm(p - b) > reach || !InArea(area, p)) continue;
      if (clear({p, a}) && clear({p, b})) return true;
    }
  return false;
}

std::string F(double v, int decimals = 1) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  std::string text = buffer;
  if (text.find_first_not_of("-0.") == std::string::npos)
    return decimals ? "0." + std::string(decimals, '0') : "0";
  return text;
}

std::string G(double v) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

std::string PointText(Vec2 p) { return "[" + F(p.x) + ", " + F(p.y) + "]"; }

std::string PointsText(const std::vector<Vec2>& points) {
  std::string text = "[";
  for (size_t i = 0; i < points.size(); ++i) text += (i ? ", " : "") + PointText(points[i]);
  return text + "]";
}

// What one draw places; written by MissionYaml.
struct Draw {
  double relay_range = 1000.0;
  Track convoy;
  Vec2 station;
  std::vector<std::vector<Vec2>> obstacles;
  std::vector<std::pair<Vec2, double>> escorts;  // start, heading
  std::pair<Vec2, double> relay;
  std::vector<Track> intruders;
};

std::string MissionYaml(uint64_t seed, const Draw& d, const MissionGeneratorOptions& o) {
  std::ostringstream os;
  const ControllerOptions& c = o.controller;
  const VehicleModel& m = o.aircraft;
  os << "# Generated: mtmr mission generate --seed " << seed
     << " (docs/missions.md), the convoy family of\n"
     << "# data/scenarios/convoy.yaml.  Format: docs/simulation.md, \"File format\".\n"
     << "name: mission-" << seed << "\n"
     << "simulation:\n"
     << "  time_step: " << G(o.time_step) << "\n"
     << "  substeps: " << o.substeps << "\n"
     << "  duration: " << G(o.duration) << "\n"
     << "  area: {min: " << PointText(o.area.min) << ", max: " << PointText(o.area.max) << "}\n"
     << "  snapshots: [0, " << G(o.duration / 4) << ", " << G(o.duration / 2) << ", "
     << G(3 * o.duration / 4) << ", " << G(o.duration) << "]\n"
     << "controller:\n"
     << "  motion: " << MotionName(c.motion) << "\n"
     << "  orbit_radius: " << G(c.orbit_radius) << "\n"
     << "  orbit_speed: " << G(c.orbit_speed) << "\n"
     << "  orbit_gain: " << G(c.orbit_gain) << "\n"
     << "  slow_turn_angle: " << G(c.slow_turn_angle) << "\n"
     << "  free_orbit_radius: " << G(c.free_orbit_radius) << "\n"
     << "  free_orbit_speed: " << G(c.free_orbit_speed) << "\n"
     << "  transit_speed: " << G(c.transit_speed) << "\n"
     << "  range_plan_fraction: " << G(c.range_plan_fraction) << "\n"
     << "  tolerance_plan_fraction: " << G(c.tolerance_plan_fraction) << "\n"
     << "  reoffer_period: " << G(c.reoffer_period) << "\n"
     << "  numeric_offer_test: " << (c.numeric_offer_test ? "true" : "false") << "\n"
     << "  obstacle_plan_margin: " << G(c.obstacle_plan_margin) << "\n"
     << "  goal_rate: " << G(c.goal_rate) << "\n"
     << "  goal_speed_fraction: " << G(c.goal_speed_fraction) << "\n"
     << "  goal_jump_speed: " << G(c.goal_jump_speed) << "\n"
     << "  plan_centre_speed: " << G(c.plan_centre_speed) << "\n"
     << "  offer_max_starts: " << c.offer_max_starts << "\n"
     << "  offer_reach: " << G(c.offer_reach) << "\n"
     << "  monitor_offer_range: " << G(c.monitor_offer_range) << "\n"
     << "  monitor_release_range: " << G(c.monitor_release_range) << "\n"
     << "  relaxed_range_plan_fraction: " << G(c.relaxed_range_plan_fraction) << "\n"
     << "  relaxed_obstacle_plan_margin: " << G(c.relaxed_obstacle_plan_margin) << "\n"
     << "vehicle_model:\n"
     << "  type: " << VehicleKindName(m.kind) << "\n"
     << "  min_speed: " << G(m.min_speed) << "\n"
     << "  max_speed: " << G(m.max_speed) << "\n";
  if (m.kind == VehicleKind::kAmase) {
    os << "  nominal_speed: " << G(m.nominal_speed) << "\n"
       << "  max_bank: " << G(m.max_bank) << "\n"
       << "  command_delay: " << G(m.command_delay) << "\n";
  } else {
    os << "  max_turn_rate: " << G(m.max_turn_rate) << "\n"
       << "  max_acceleration: " << G(m.max_acceleration) << "\n"
       << "  loiter_radius: " << G(m.loiter_radius) << "\n"
       << "  approach_gain: " << G(m.approach_gain) << "\n";
  }
  const double speed = m.kind == VehicleKind::kAmase ? m.nominal_speed : m.min_speed;
  auto aircraft = [&](const std::string& id, const std::pair<Vec2, double>& start) {
    os << "  - {id: " << id << ", start: " << PointText(start.first)
       << ", heading: " << F(start.second, 4) << ", speed: " << G(speed) << ", radius: 3}\n";
  };
  os << "vehicles:\n"
     << "  - id: v1              # the convoy\n"
     << "    controlled: false\n"
     << "    ground: true        # flown over: no separation from it\n"
     << "    radius: 5\n"
     << "    route: {speed: " << F(d.convoy.route.speed, 2)
     << ", waypoints: " << PointsText(d.convoy.route.waypoints) << "}\n";
  int next = 2;
  for (const auto& escort : d.escorts) aircraft("v" + std::to_string(next++), escort);
  std::vector<std::string> targets;
  for (const Track& intruder : d.intruders) {
    targets.push_back("v" + std::to_string(next++));
    os << "  - id: " << targets.back() << "\n"
       << "    controlled: false\n"
       << "    radius: 3\n"
       << "    appear: " << F(intruder.appear) << "\n"
       << "    vanish: true\n"
       << "    route: {speed: " << F(intruder.route.speed, 2)
       << ", waypoints: " << PointsText(intruder.route.waypoints) << "}\n";
  }
  const std::string relay = "v" + std::to_string(next++);
  const std::string station = "v" + std::to_string(next++);
  aircraft(relay, d.relay);
  os << "  - {id: " << station
     << ", controlled: false, ground: true, start: " << PointText(d.station)
     << ", radius: 5}   # ground station\n";
  os << "obstacles:\n";
  for (size_t i = 0; i < d.obstacles.size(); ++i)
    os << "  - {id: o" << i + 1 << ", polygon: " << PointsText(d.obstacles[i]) << "}\n";
  if (d.obstacles.empty()) os << "  []\n";
  os << "tasks:\n"
     << "  - {id: escort, type: centroid, size: 3, at: v1, tolerance: " << G(o.escort_tolerance)
     << "}\n"
     << "  - {id: relay, type: relay, between: [v1, " << station << "], range: " << F(d.relay_range)
     << ", line_of_sight: true}\n"
     << "monitoring:\n"
     << "  targets: [";
  for (size_t i = 0; i < targets.size(); ++i) os << (i ? ", " : "") << targets[i];
  os << "]\n"
     << "  detection_range: " << G(o.detection_range) << "\n"
     << "  range: " << G(o.monitor_range) << "\n"
     << "  line_of_sight: true\n";
  return os.str();
}

// The convoy route: legs with turns, long enough for the duration, inside
// the area by route_margin; sometimes from east to west.
bool DrawConvoy(Rng& rng, const MissionGeneratorOptions& o, Track* convoy) {
  const Workspace& area = o.area;
  for (int attempt = 0; attempt < 50; ++attempt) {
    const double speed = rng.Uniform(o.convoy_min_speed, o.convoy_max_speed);
    const double need = speed * o.duration;
    const double height = area.max.y - area.min.y;
    std::vector<Vec2> points = {
        {area.min.x + o.route_margin + rng.Uniform(0.0, 200.0),
         rng.Uniform(area.min.y + 0.3 * height, area.max.y - 0.3 * height)}};
    double heading = rng.Uniform(-0.35, 0.35), length = 0.0;
    int turns = 0;
    bool inside = true;
    while (length < need - 1e-6 && inside) {
      if (points.size() > 1) {
        double turn = rng.Uniform(o.min_turn, o.max_turn) * rng.Sign();
        if (std::abs(heading + turn) > 1.0) turn = -turn;
        heading += turn;
        ++turns;
      }
      double leg = std::min(rng.Uniform(o.min_leg, o.max_leg), need - length);
      if (need - length - leg < 0.5 * o.min_leg) leg = need - length;
      points.push_back(points.back() + leg * Direction(heading));
      length += leg;
      inside = InArea(area, points.back(), o.route_margin);
    }
    if (!inside || turns < o.min_turns) continue;
    if (rng.Coin())
      for (Vec2& p : points) p.x = area.min.x + area.max.x - p.x;
    convoy->route = {speed, points};
    convoy->appear = 0.0;
    convoy->vanish = false;
    return true;
  }
  return false;
}

std::vector<Vec2> Sampled(const Track& track, double duration, double step) {
  std::vector<Vec2> points;
  Vec2 p;
  for (double t = 0.0; t <= duration + 1e-9; t += step)
    if (track.At(t, &p)) points.push_back(p);
  return points;
}

bool DrawStation(Rng& rng, const MissionGeneratorOptions& o, const Draw& d, Vec2* station) {
  const double reach = PlannedReach(d.relay_range, o.controller);
  const std::vector<Vec2> track = Sampled(d.convoy, o.duration, 5.0);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const Vec2 s{rng.Uniform(o.area.min.x + 100, o.area.max.x - 100),
                 rng.Uniform(o.area.min.y + 100, o.area.max.y - 100)};
    if (PolylinePolygonDistance(d.convoy.route.waypoints, {s}) < o.station_clearance) continue;
    bool near = true;
    for (const Vec2& c : track) near = near && Norm(c - s) <= 2.0 * reach * 0.97;
    if (!near) continue;
    *station = s;
    return true;
  }
  return false;
}

std::vector<Vec2> Shape(Rng& rng, Vec2 centre, const MissionGeneratorOptions& o) {
  const double a = rng.Uniform(o.min_obstacle, o.max_obstacle);
  const double b = a * rng.Uniform(0.35, 1.0);
  const double angle = rng.Uniform(0.0, kPi);
  const Vec2 u = Direction(angle), v = Left(u);
  if (rng.Coin())
    return {centre - (a / 2) * u - (b / 2) * v, centre + (a / 2) * u - (b / 2) * v,
            centre + (a / 2) * u + (b / 2) * v, centre - (a / 2) * u + (b / 2) * v};
  const double apex = rng.Uniform(-0.4, 0.4) * a;
  return {centre - (a / 2) * u - (b / 2) * v, centre + (a / 2) * u - (b / 2) * v,
          centre + apex * u + (b / 2) * v};
}

bool DrawObstacles(Rng& rng, const MissionGeneratorOptions& o, Draw* d) {
  for (int k = 0; k < o.obstacles; ++k) {
    bool placed = false;
    for (int attempt = 0; attempt < 300 && !placed; ++attempt) {
      Vec2 c, direction;
      d->convoy.At(rng.Uniform(0.15, 0.85) * o.duration, &c, &direction);
      Vec2 centre;
      if (k == 0) {  // between the station and the road, like convoy.yaml's ridge
        centre = d->station + rng.Uniform(0.35, 0.65) * (c - d->station) +
                 rng.Uniform(-150.0, 150.0) * Left(Unit(c - d->station));
      } else {
        centre = c +
                 rng.Sign() * rng.Uniform(o.obstacle_clearance + o.max_obstacle / 2, 650.0) *
                     Left(direction) +
                 rng.Uniform(-150.0, 150.0) * direction;
      }
      const std::vector<Vec2> polygon = Shape(rng, centre, o);
      bool ok = true;
      for (const Vec2& p : polygon) ok = ok && InArea(o.area, p, 20.0);
      ok =
          ok && PolylinePolygonDistance(d->convoy.route.waypoints, polygon) >= o.obstacle_clearance;
      ok = ok && PolylinePolygonDistance({d->station}, polygon) >= o.obstacle_clearance;
      for (const auto& other : d->obstacles)
        ok = ok && PolygonPolygonDistance(polygon, other) >= 60.0;
      if (!ok) continue;
      d->obstacles.push_back(polygon);
      placed = true;
    }
    if (!placed) return false;
  }
  return true;
}

bool DrawRelayStart(Rng& rng, const MissionGeneratorOptions& o, Draw* d) {
  const double reach = PlannedReach(d->relay_range, o.controller);
  const Vec2 c0 = d->convoy.route.waypoints.front(), s = d->station;
  const double radius = o.controller.orbit_radius;
  const double margin = std::max(o.relay_sight_margin, 1e-6);
  for (int attempt = 0; attempt < 300; ++attempt) {
    const Vec2 p =
        s + rng.Uniform(0.3, 0.7) * (c0 - s) + rng.Uniform(-200.0, 200.0) * Left(Unit(c0 - s));
    if (Norm(p - s) > reach || Norm(p - c0) > reach || !InArea(o.area, p, radius)) continue;
    bool clear = true;
    for (const auto& polygon : d->obstacles)
      clear = clear && PolylinePolygonDistance({p}, polygon) >= radius + 30.0 &&
              PolylinePolygonDistance({p, s}, polygon) >= margin &&
              PolylinePolygonDistance({p, c0}, polygon) >= margin;
    if (!clear) continue;
    const double phase = rng.Uniform(0.0, 2 * kPi);
    d->relay = {p + radius * Direction(phase), std::remainder(phase + kPi / 2, 2 * kPi)};
    return true;
  }
  return false;
}

// The point where the ray from `from` along `direction` leaves the area
// grown by `outside`.
Vec2 LeaveArea(const Workspace& area, Vec2 from, Vec2 direction, double outside) {
  double t = std::numeric_limits<double>::infinity();
  if (direction.x > 1e-9) t = std::min(t, (area.max.x + outside - from.x) / direction.x);
  if (direction.x < -1e-9) t = std::min(t, (area.min.x - outside - from.x) / direction.x);
  if (direction.y > 1e-9) t = std::min(t, (area.max.y + outside - from.y) / direction.y);
  if (direction.y < -1e-9) t = std::min(t, (area.min.y - outside - from.y) / direction.y);
  return from + std::max(t, 0.0) * direction;
}

// The intruder's closest approach to the convoy and its seconds within
// detection range of it, both while inside the area.
void Encounter(const Track& intruder, const Track& convoy, const MissionGeneratorOptions& o,
               double step, double* closest, double* detected) {
  *closest = std::numeric_limits<double>::infinity();
  *detected = 0.0;
  Vec2 p, c;
  const int ticks = static_cast<int>(std::floor(o.duration / step + 1e-9));
  for (int k = 0; k <= ticks; ++k) {
    const double t = k * step;
    if (!intruder.At(t, &p) || !InArea(o.area, p) || !convoy.At(t, &c)) continue;
    const double distance = Norm(p - c);
    *closest = std::min(*closest, distance);
    if (distance <= o.detection_range) *detected += step;
  }
}

// The closest two scripted tracks come while both are present.
double TrackSeparation(const Track& a, const Track& b, double duration, double step) {
  double best = std::numeric_limits<double>::infinity();
  Vec2 p, q;
  const int ticks = static_cast<int>(std::floor(duration / step + 1e-9));
  for (int k = 0; k <= ticks; ++k)
    if (a.At(k * step, &p) && b.At(k * step, &q)) best = std::min(best, Norm(p - q));
  return best;
}

bool DrawIntruder(Rng& rng, const MissionGeneratorOptions& o, const Draw& d, Track* intruder) {
  for (int attempt = 0; attempt < 300; ++attempt) {
    const double side = rng.Sign();
    const double speed = rng.Uniform(o.intruder_min_speed, o.intruder_max_speed);
    const double t_near = rng.Uniform(5.0, o.duration - o.min_detected_seconds - 20.0);
    const double t_far = std::min(o.duration, t_near + rng.Uniform(40.0, 90.0));
    Vec2 c1, u1, c2, u2;
    d.convoy.At(t_near, &c1, &u1);
    d.convoy.At(t_far, &c2, &u2);
    const Vec2 a = c1 + side * rng.Uniform(o.min_pass, o.max_pass) * Left(u1);
    const Vec2 b = c2 + side * rng.Uniform(o.min_pass, o.max_pass) * Left(u2);
    const double in = rng.Uniform(0.0, 1.1), out = rng.Uniform(0.0, 1.1);
    const Vec2 w_in = Unit(side * std::cos(in) * Left(u1) + rng.Sign() * std::sin(in) * u1);
    const Vec2 w_out = Unit(side * std::cos(out) * Left(u2) + rng.Sign() * std::sin(out) * u2);
    const Vec2 entry = LeaveArea(o.area, a, w_in, 50.0), exit = LeaveArea(o.area, b, w_out, 50.0);
    // Gentle routes: no leg shorter than 200 m, no turn sharper than 100 deg.
    auto turn = [](Vec2 p, Vec2 q, Vec2 r) {
      return std::acos(std::clamp(Dot(Unit(q - p), Unit(r - q)), -1.0, 1.0));
    };
    if (Norm(b - a) < 200.0 || turn(entry, a, b) > 1.75 || turn(a, b, exit) > 1.75) continue;
    Track track;
    track.route = {speed, {entry, a, b, exit}};
    track.vanish = true;
    track.appear = t_near + rng.Uniform(-15.0, 15.0) - Norm(a - entry) / speed;
    if (track.appear < 0.0 || track.appear > o.duration - o.min_detected_seconds) continue;
    bool clear = true;
    for (const auto& polygon : d.obstacles)
      clear =
          clear && PolylinePolygonDistance(track.route.waypoints, polygon) >= o.intruder_clearance;
    for (const Track& other : d.intruders)
      clear =
          clear && TrackSeparation(track, other, o.duration, o.time_step) >= o.intruder_separation;
    if (!clear) continue;
    double closest, detected;
    Encounter(track, d.convoy, o, o.time_step, &closest, &detected);
    if (closest < o.min_pass || closest > o.max_pass || detected < o.min_detected_seconds) continue;
    *intruder = track;
    return true;
  }
  return false;
}

// One draw: nullopt when a part found no place.  The draw's own tests use
// unrounded numbers; CheckMission on the written file decides.
std::optional<Draw> DrawMission(Rng& rng, const MissionGeneratorOptions& o) {
  Draw d;
  d.relay_range = rng.Uniform(o.min_relay_range, o.max_relay_range);
  if (!DrawConvoy(rng, o, &d.convoy)) return std::nullopt;
  if (!DrawStation(rng, o, d, &d.station)) return std::nullopt;
  if (!DrawObstacles(rng, o, &d)) return std::nullopt;
  const Vec2 c0 = d.convoy.route.waypoints.front();
  const double phase = rng.Uniform(0.0, 2 * kPi);
  for (int k = 0; k < 3; ++k) {
    const double angle = phase + k * 2 * kPi / 3;
    d.escorts.push_back({c0 + o.controller.orbit_radius * Direction(angle),
                         std::remainder(angle + kPi / 2, 2 * kPi)});
  }
  if (!DrawRelayStart(rng, o, &d)) return std::nullopt;
  const int count = rng.Integer(o.min_intruders, o.max_intruders);
  for (int k = 0; k < count; ++k) {
    Track intruder;
    if (!DrawIntruder(rng, o, d, &intruder)) return std::nullopt;
    d.intruders.push_back(intruder);
  }
  return d;
}

std::string Reason(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Reason(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

Track TrackOf(const VehicleSpec& v) {
  Track track;
  if (v.route)
    track.route = *v.route;
  else
    track.route = {1.0, {v.start}};
  track.appear = v.appear_time;
  track.vanish = v.vanish_at_end;
  return track;
}

}  // namespace

ControllerOptions MissionGeneratorOptions::ConvoyController() {
  ControllerOptions c;
  c.motion = Motion::kOrbit;
  c.orbit_radius = 100;
  c.orbit_speed = 25;
  c.orbit_gain = 0.25;
  c.slow_turn_angle = 0.2618;  // 15 degrees
  c.free_orbit_radius = 50;
  c.free_orbit_speed = 18;
  c.transit_speed = 40;  // the model's max_speed
  c.range_plan_fraction = 0.9;
  c.tolerance_plan_fraction = 0.3;
  c.reoffer_period = 5;
  c.numeric_offer_test = true;
  c.obstacle_plan_margin = 90;
  c.goal_rate = 16;
  c.goal_speed_fraction = 0.3;
  c.goal_jump_speed = 10;
  c.plan_centre_speed = 16;
  c.offer_max_starts = 16;
  c.offer_reach = 350;
  c.monitor_offer_range = 600;
  c.monitor_release_range = 650;
  c.relaxed_range_plan_fraction = 1;
  c.relaxed_obstacle_plan_margin = 30;
  return c;
}

VehicleModel MissionGeneratorOptions::ConvoyAircraft() {
  VehicleModel m;
  m.kind = VehicleKind::kAmase;
  m.min_speed = 15;
  m.nominal_speed = 25;
  m.max_speed = 40;
  m.max_bank = 0.7853982;
  m.command_delay = 0.0667;
  return m;
}

bool MissionGeneratorOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  auto range = [](double low, double high) {
    return std::isfinite(low) && std::isfinite(high) && 0.0 < low && low <= high;
  };
  if (!(area.min.x < area.max.x && area.min.y < area.max.y))
    return fail("area: min must be below and left of max");
  if (!(duration > 0.0) || !std::isfinite(duration)) return fail("duration must be positive");
  if (!(time_step > 0.0) || substeps < 1) return fail("time_step must be positive, substeps >= 1");
  if (!range(convoy_min_speed, convoy_max_speed)) return fail("convoy speeds: 0 < min <= max");
  if (!range(min_leg, max_leg)) return fail("legs: 0 < min_leg <= max_leg");
  if (!range(min_turn, max_turn) || max_turn >= kPi / 2)
    return fail("turns: 0 < min_turn <= max_turn < pi/2");
  if (min_turns < 0) return fail("min_turns must not be negative");
  if (!(route_margin >= 0.0)) return fail("route_margin must not be negative");
  if (min_intruders < 0 || max_intruders < min_intruders)
    return fail("intruders: 0 <= min_intruders <= max_intruders");
  if (!range(intruder_min_speed, intruder_max_speed))
    return fail("intruder speeds: 0 < min <= max");
  if (!range(min_pass, max_pass)) return fail("passes: 0 < min_pass <= max_pass");
  if (!(min_detected_seconds >= 0.0) || !(intruder_clearance >= 0.0) ||
      !(intruder_separation >= 0.0))
    return fail(
        "min_detected_seconds, intruder_clearance and intruder_separation must not be "
        "negative");
  if (!(detection_range > 0.0) || !(monitor_range > 0.0))
    return fail("detection_range and monitor_range must be positive");
  if (!range(min_relay_range, max_relay_range)) return fail("relay ranges: 0 < min <= max");
  if (!(station_clearance >= 0.0) || !(obstacle_clearance >= 0.0) || !(relay_sight_margin >= 0.0))
    return fail("clearances must not be negative");
  if (obstacles < 0 || !range(min_obstacle, max_obstacle))
    return fail("obstacles >= 0 and 0 < min_obstacle <= max_obstacle");
  if (!(escort_tolerance > 0.0)) return fail("escort_tolerance must be positive");
  std::string message;
  if (!controller.IsValid(&message)) return fail("controller: " + message);
  if (!aircraft.IsValid(&message)) return fail("aircraft: " + message);
  if (max_attempts < 1) return fail("max_attempts must be >= 1");
  return true;
}

bool operator==(const GeneratedMission& a, const GeneratedMission& b) {
  return a.seed == b.seed && a.name == b.name && a.yaml == b.yaml && a.attempts == b.attempts;
}

std::ostream& operator<<(std::ostream& os, const GeneratedMission& m) {
  return os << m.name << " (draw " << m.attempts << ", " << m.yaml.size() << " bytes)";
}

std::optional<GeneratedMission> GenerateMission(uint64_t seed,
                                                const MissionGeneratorOptions& options,
                                                std::string* error) {
  assert(error != nullptr);
  if (!options.IsValid(error)) return std::nullopt;
  Rng rng(seed);
  std::vector<std::string> last;
  for (int attempt = 1; attempt <= options.max_attempts; ++attempt) {
    const std::optional<Draw> draw = DrawMission(rng, options);
    if (!draw) {
      last = {"a part could not be placed"};
      continue;
    }
    GeneratedMission mission;
    mission.seed = seed;
    mission.name = "mission-" + std::to_string(seed);
    mission.yaml = MissionYaml(seed, *draw, options);
    mission.attempts = attempt;
    Error parse_error;
    const std::optional<SimulationConfig> config =
        ParseSimulationConfig(mission.yaml, mission.name + ".yaml", &parse_error);
    if (!config) {  // the writer and the loader disagree: a programming error
      std::ostringstream os;
      os << parse_error;
      *error = "generated file does not load: " + os.str();
      return std::nullopt;
    }
    last = CheckMission(*config, options);
    if (last.empty()) return mission;
  }
  *error = "seed " + std::to_string(seed) + ": no plausible mission in " +
           std::to_string(options.max_attempts) + " draws (last: " + last.front() + ")";
  return std::nullopt;
}

std::vector<std::string> CheckMission(const SimulationConfig& config,
                                      const MissionGeneratorOptions& o) {
  std::vector<std::string> reasons;
  const TaskSpec* escort = nullptr;
  const TaskSpec* relay = nullptr;
  for (const TaskSpec& t : config.tasks) {
    if (!escort && t.type == TaskType::kCentroid && !t.at_entity.empty()) escort = &t;
    if (!relay && t.type == TaskType::kRelay && t.between.size() == 2) relay = &t;
  }
  if (!escort) return {"no escort: a centroid task on an entity"};
  const int convoy_index = config.FindVehicle(escort->at_entity);
  if (convoy_index < 0) return {"the escort's entity " + escort->at_entity + " is not a vehicle"};
  const VehicleSpec& convoy_spec = config.vehicles[convoy_index];
  if (convoy_spec.controlled || !convoy_spec.route || convoy_spec.route->waypoints.size() < 2)
    return {"the convoy " + convoy_spec.id + " has no scripted route"};
  const Track convoy = TrackOf(convoy_spec);
  const std::vector<Vec2>& route = convoy.route.waypoints;
  const double duration = config.duration;

  // The convoy.
  if (convoy.route.speed < o.convoy_min_speed - 1e-6 ||
      convoy.route.speed > o.convoy_max_speed + 1e-6)
    reasons.push_back(Reason("convoy: speed %.2f m/s outside [%.2f, %.2f]", convoy.route.speed,
                             o.convoy_min_speed, o.convoy_max_speed));
  for (const Vec2& p : route)
    if (!InArea(config.area, p, o.route_margin - 1.0)) {
      reasons.push_back(
          Reason("convoy: waypoint (%.1f, %.1f) closer than %.0f m to the area's edge", p.x, p.y,
                 o.route_margin));
      break;
    }
  int turns = 0;
  for (size_t i = 1; i + 1 < route.size(); ++i) {
    const double turn = std::abs(
        std::remainder(std::atan2(route[i + 1].y - route[i].y, route[i + 1].x - route[i].x) -
                           std::atan2(route[i].y - route[i - 1].y, route[i].x - route[i - 1].x),
                       2 * kPi));
    if (turn >= o.min_turn - 1e-3) ++turns;
    if (turn > o.max_turn + 1e-3)
      reasons.push_back(Reason("convoy: a turn of %.2f rad at waypoint %zu, more than %.2f", turn,
                               i, o.max_turn));
  }
  if (turns < o.min_turns)
    reasons.push_back(Reason("convoy: %d turns of at least %.2f rad, fewer than %d", turns,
                             o.min_turn, o.min_turns));

  // The escorts start on their orbit around the convoy's start.
  const double radius = config.controller.orbit_radius;
  int on_orbit = 0;
  for (const VehicleSpec& v : config.vehicles)
    if (v.controlled && std::abs(Norm(v.start - route.front()) - radius) <= 1.0) ++on_orbit;
  if (on_orbit < escort->coalition_size)
    reasons.push_back(
        Reason("escort: %d aircraft start on the %.0f m orbit around the convoy, "
               "fewer than %d",
               on_orbit, radius, escort->coalition_size));

  // Obstacles: inside the area, clear of the road and the station; no
  // vehicle starts inside one.
  std::vector<std::vector<Vec2>> polygons;
  for (const Obstacle& obstacle : config.obstacles) {
    polygons.push_back(obstacle.polygon);
    for (const Vec2& p : obstacle.polygon)
      if (!InArea(config.area, p)) {
        reasons.push_back("obstacle " + obstacle.id + ": outside the area");
        break;
      }
    const double road = PolylinePolygonDistance(route, obstacle.polygon);
    if (road < o.obstacle_clearance - 1e-6)
      reasons.push_back(Reason("obstacle %s: %.1f m from the convoy's route, less than %.0f",
                               obstacle.id.c_str(), road, o.obstacle_clearance));
    for (const VehicleSpec& v : config.vehicles)
      if (!v.route && InsidePolygon(v.start, obstacle.polygon))
        reasons.push_back("obstacle " + obstacle.id + ": " + v.id + " starts inside it");
  }

  // The relay: the station within reach of the convoy all along, and some
  // point within the planned range of both that sees both.
  if (!relay) {
    reasons.push_back("no relay task");
  } else {
    const std::string& other =
        relay->between[0] == convoy_spec.id ? relay->between[1] : relay->between[0];
    const int station_index = config.FindVehicle(other);
    if (relay->between[0] != convoy_spec.id && relay->between[1] != convoy_spec.id) {
      reasons.push_back("relay: not between the convoy and a station");
    } else if (station_index < 0 || config.vehicles[station_index].controlled ||
               config.vehicles[station_index].route) {
      reasons.push_back("relay: its other end " + other + " is not a static station");
    } else {
      const Vec2 station = config.vehicles[station_index].start;
      if (relay->range < o.min_relay_range - 1e-6 || relay->range > o.max_relay_range + 1e-6)
        reasons.push_back(Reason("relay: range %.1f m outside [%.0f, %.0f]", relay->range,
                                 o.min_relay_range, o.max_relay_range));
      if (PolylinePolygonDistance(route, {station}) < o.station_clearance - 1e-6)
        reasons.push_back(
            Reason("station: closer than %.0f m to the convoy's route", o.station_clearance));
      for (const Obstacle& obstacle : config.obstacles)
        if (PolylinePolygonDistance({station}, obstacle.polygon) < o.obstacle_clearance - 1e-6)
          reasons.push_back(Reason("obstacle %s: closer than %.0f m to the station",
                                   obstacle.id.c_str(), o.obstacle_clearance));
      const double reach = PlannedReach(relay->range, config.controller);
      Vec2 c;
      for (double t = 0.0; t <= duration + 1e-9; t += 2.0) {
        convoy.At(t, &c);
        const double distance = Norm(c - station);
        if (distance > 2.0 * reach) {
          reasons.push_back(
              Reason("relay: at %.0f s the convoy is %.0f m from the station, beyond "
                     "twice the planned reach (%.0f m)",
                     t, distance, reach));
          break;
        }
        if (!RelayPointExists(c, station, reach, config.area, polygons, o.relay_sight_margin)) {
          reasons.push_back(
              Reason("relay: at %.0f s no point within %.0f m of the convoy and the "
                     "station sees both, %.0f m clear of the obstacles",
                     t, reach, o.relay_sight_margin));
          break;
        }
      }
    }
  }

  // The intruders.
  std::vector<std::pair<std::string, Track>> tracks;
  const int count = static_cast<int>(config.monitoring.targets.size());
  if (count < o.min_intruders || count > o.max_intruders)
    reasons.push_back(
        Reason("%d intruders, not in [%d, %d]", count, o.min_intruders, o.max_intruders));
  for (const std::string& id : config.monitoring.targets) {
    const int index = config.FindVehicle(id);
    if (index < 0 || config.vehicles[index].controlled || !config.vehicles[index].route) {
      reasons.push_back("intruder " + id + ": not a scripted vehicle");
      continue;
    }
    const Track intruder = TrackOf(config.vehicles[index]);
    for (const auto& [other, track] : tracks) {
      const double separation = TrackSeparation(intruder, track, duration, config.time_step);
      if (separation < o.intruder_separation - 1e-6)
        reasons.push_back(Reason("intruders %s and %s: %.1f m apart, less than %.0f", other.c_str(),
                                 id.c_str(), separation, o.intruder_separation));
    }
    tracks.push_back({id, intruder});
    if (intruder.route.speed < o.intruder_min_speed - 1e-6 ||
        intruder.route.speed > o.intruder_max_speed + 1e-6)
      reasons.push_back(Reason("intruder %s: speed %.2f m/s outside [%.2f, %.2f]", id.c_str(),
                               intruder.route.speed, o.intruder_min_speed, o.intruder_max_speed));
    for (const Obstacle& obstacle : config.obstacles) {
      const double clearance = PolylinePolygonDistance(intruder.route.waypoints, obstacle.polygon);
      if (clearance < o.intruder_clearance - 1e-6)
        reasons.push_back(
            Reason("intruder %s: its route passes %.1f m from obstacle %s, less "
                   "than %.0f",
                   id.c_str(), clearance, obstacle.id.c_str(), o.intruder_clearance));
    }
    MissionGeneratorOptions in_file = o;
    in_file.area = config.area;
    in_file.duration = duration;
    double closest, detected;
    Encounter(intruder, convoy, in_file, config.time_step, &closest, &detected);
    if (closest < o.min_pass - 1e-6 || closest > o.max_pass + 1e-6)
      reasons.push_back(
          Reason("intruder %s: closest approach %.1f m to the convoy, not in "
                 "[%.0f, %.0f]",
                 id.c_str(), closest, o.min_pass, o.max_pass));
    if (detected < o.min_detected_seconds - 1e-6)
      reasons.push_back(Reason("intruder %s: %.1f s within %.0f m of the convoy, less than %.0f",
                               id.c_str(), detected, o.detection_range, o.min_detected_seconds));
  }
  return reasons;
}

}  // namespace sim
}  // namespace mtmr
