#include "realize/geometric_cases.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "geometry/geometry.h"
#include "realize/generator_util.h"

namespace mtmr {
namespace {

using realize_internal::Num4;
using realize_internal::Pt4;
using realize_internal::Random;
constexpr double kPi = realize_internal::kGeneratorPi;

// A scene in its own frame; Write() turns it by `turn` and moves it by
// `shift` (both identity for scenes with a workspace, which is a box).
struct Scene {
  std::optional<std::pair<Vec2, Vec2>> workspace;
  struct Body {
    std::string id;
    double radius;
    Vec2 start;
  };
  std::vector<Body> robots;
  std::vector<std::pair<std::string, Vec2>> targets;
  std::vector<std::pair<std::string, geometry::PolygonWithHoles>> obstacles;
  std::vector<std::string> tasks;
  double turn = 0.0;
  Vec2 shift;

  Vec2 Map(Vec2 p) const {
    const double c = std::cos(turn), s = std::sin(turn);
    return Vec2{c * p.x - s * p.y, s * p.x + c * p.y} + shift;
  }
  std::string Ring(const geometry::Ring& ring) const {
    std::string out = "[";
    for (size_t i = 0; i < ring.size(); ++i) out += (i ? ", " : "") + Pt4(Map(ring[i]));
    return out + "]";
  }
  std::string Write() const {
    std::ostringstream os;
    if (workspace) {
      os << "workspace: {min: " << Pt4(workspace->first) << ", max: " << Pt4(workspace->second)
         << "}\n";
    }
    os << "robots:\n";
    for (const Body& b : robots) {
      os << "  - {id: " << b.id << ", start: " << Pt4(Map(b.start)) << ", radius: " << Num4(b.radius)
         << "}\n";
    }
    if (!targets.empty()) os << "targets:\n";
    for (const auto& [id, p] : targets) os << "  - {id: " << id << ", position: " << Pt4(Map(p)) << "}\n";
    if (!obstacles.empty()) os << "obstacles:\n";
    for (const auto& [id, polygon] : obstacles) {
      os << "  - {id: " << id << ", polygon: " << Ring(polygon.outer);
      if (!polygon.holes.empty()) {
        os << ", holes: [";
        for (size_t h = 0; h < polygon.holes.size(); ++h) os << (h ? ", " : "") << Ring(polygon.holes[h]);
        os << "]";
      }
      os << "}\n";
    }
    os << "tasks:\n";
    for (const std::string& t : tasks) os << "  - " << t << "\n";
    return os.str();
  }
};

geometry::Ring Rect(Vec2 lo, Vec2 hi) { return {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}; }

std::string Monitor(const std::string& id, const std::string& robot, const std::string& target,
                    double range, bool sight) {
  return "{id: " + id + ", type: monitor, robot: " + robot + ", target: " + target +
         ", range: " + Num4(range) + ", line_of_sight: " + (sight ? "true" : "false") + "}";
}

void Place(Random& rng, Scene* s) {
  s->turn = rng.Uniform(0.0, 2.0 * kPi);
  s->shift = {rng.Uniform(-100.0, 100.0), rng.Uniform(-100.0, 100.0)};
}

// The room's inner half side a, walls w thick, centred at the origin.
void SealedRoom(Random& rng, std::uint64_t seed, Scene* s) {
  const double a = rng.Uniform(1.0, 3.0), w = rng.Uniform(0.4, 1.5), o = a + w;
  if (seed % 2 == 0) {
    s->obstacles.push_back({"house", {Rect({-o, -o}, {o, o}), {Rect({-a, -a}, {a, a})}}});
  } else {
    s->obstacles.push_back({"north", {Rect({-o, a}, {o, o}), {}}});
    s->obstacles.push_back({"south", {Rect({-o, -o}, {o, -a}), {}}});
    s->obstacles.push_back({"east", {Rect({a, -o}, {o, o}), {}}});
    s->obstacles.push_back({"west", {Rect({-o, -o}, {-a, o}), {}}});
  }
  const Vec2 t{rng.Uniform(-0.5 * a, 0.5 * a), rng.Uniform(-0.5 * a, 0.5 * a)};
  s->targets.push_back({"t1", t});
  const Vec2 start = (o + rng.Uniform(2.0, 6.0)) * rng.Direction();
  if ((seed / 2) % 2 == 0) {
    // Wider than the room: every place that sees t1 is within a < r of a wall.
    s->robots.push_back({"v1", a * rng.Uniform(1.1, 1.5), start});
    s->tasks.push_back(Monitor("m1", "v1", "t1", rng.Uniform(5.0, 30.0), true));
  } else {
    // Small enough for the room, but m2 keeps it outside.
    const double far = o * std::sqrt(2.0) + rng.Uniform(3.0, 8.0);
    s->targets.push_back({"t2", far * rng.Direction()});
    s->robots.push_back({"v1", rng.Uniform(0.2, 0.6), start});
    s->tasks.push_back(Monitor("m1", "v1", "t1", far + a + 5.0, true));
    s->tasks.push_back(
        Monitor("m2", "v1", "t2", rng.Uniform(1.0, far - o * std::sqrt(2.0) - 1.0), false));
  }
  Place(rng, s);
}

// A block with a pocket along +x from its face x = 0: width wp < 2r, depth L.
void NarrowPocket(Random& rng, Scene* s) {
  const double r = rng.Uniform(0.3, 1.0), wp = 2.0 * r * rng.Uniform(0.5, 0.85);
  const double depth = rng.Uniform(3.0, 8.0), range = depth * rng.Uniform(0.4, 0.7);
  const double thick = range + rng.Uniform(1.0, 3.0), h = 0.5 * wp + thick;
  s->obstacles.push_back({"block",
                          {{{0, -h}, {depth + thick, -h}, {depth + thick, h}, {0, h},
                            {0, 0.5 * wp}, {depth, 0.5 * wp}, {depth, -0.5 * wp}, {0, -0.5 * wp}},
                           {}}});
  s->targets.push_back({"t1", {depth - 0.25 * wp, 0.0}});
  s->robots.push_back({"v1", r, {-rng.Uniform(3.0, 8.0), rng.Uniform(-5.0, 5.0)}});
  s->tasks.push_back(Monitor("m1", "v1", "t1", range, rng.Chance(0.5)));
  Place(rng, s);
}

// A U of walls `thick` thick around a corridor of width wc < 2r along +x from
// its mouth at x = 0; the target 50 to 60 m in, the range reaching e < r out.
void CorridorSight(Random& rng, Scene* s) {
  const double r = rng.Uniform(0.3, 1.0), wc = 2.0 * r * rng.Uniform(0.4, 0.6);
  const double deep = rng.Uniform(50.0, 60.0), end = deep + 0.25 * wc;
  const double thick = std::max(wc, 0.5) * rng.Uniform(1.0, 2.0), h = 0.5 * wc + thick;
  s->obstacles.push_back({"corridor",
                          {{{0, -h}, {end + thick, -h}, {end + thick, h}, {0, h},
                            {0, 0.5 * wc}, {end, 0.5 * wc}, {end, -0.5 * wc}, {0, -0.5 * wc}},
                           {}}});
  s->targets.push_back({"t1", {deep, 0.0}});
  s->robots.push_back({"v1", r, {-rng.Uniform(3.0, 10.0), rng.Uniform(-10.0, 10.0)}});
  s->tasks.push_back(Monitor("m1", "v1", "t1", deep + r * rng.Uniform(0.1, 0.3), true));
  Place(rng, s);
}

// A workspace W x H and a wall from below it to above it, T thick.
double SpanningWall(Random& rng, Scene* s, double* width, double* height) {
  const double w = rng.Uniform(20.0, 60.0), h = rng.Uniform(20.0, 60.0);
  s->workspace = std::make_pair(Vec2{0, 0}, Vec2{w, h});
  const double thick = rng.Uniform(0.5, 2.0);
  const double x1 = rng.Uniform(0.35, 0.6) * w, x2 = rng.Uniform(0.35, 0.6) * w;
  s->obstacles.push_back(
      {"wall", {{{x1, -1.0}, {x1 + thick, -1.0}, {x2 + thick, h + 1.0}, {x2, h + 1.0}}, {}}});
  *width = w;
  *height = h;
  return thick;
}

void RelayAcrossWall(Random& rng, Scene* s) {
  double w = 0, h = 0;
  SpanningWall(rng, s, &w, &h);
  s->targets.push_back({"a", {rng.Uniform(2.0, 0.3 * w), rng.Uniform(2.0, h - 2.0)}});
  s->targets.push_back({"b", {rng.Uniform(0.7 * w, w - 2.0), rng.Uniform(2.0, h - 2.0)}});
  s->robots.push_back({"v1", rng.Uniform(0.2, 0.5), {rng.Uniform(1.0, w - 1.0), rng.Uniform(1.0, h - 1.0)}});
  s->tasks.push_back("{id: r1, type: relay, robot: v1, between: [a, b], range: " + Num4(w + h) +
                     ", line_of_sight: true}");
}

// The wall's x range is within [0.35 w, 0.6 w + 2]; a is at most 0.3 w, b
// at least 0.7 w, so each target is at least 0.05 w >= 1 from it (and
// the monitors without sight lines get at most 0.8 of that).
void MonitorsAcrossWall(Random& rng, std::uint64_t seed, Scene* s) {
  double w = 0, h = 0;
  SpanningWall(rng, s, &w, &h);
  const geometry::Ring& wall = s->obstacles.back().second.outer;
  const double west = std::min(wall[0].x, wall[3].x), east = std::max(wall[1].x, wall[2].x);
  s->targets.push_back({"a", {rng.Uniform(4.0, 0.3 * w), rng.Uniform(4.0, h - 4.0)}});
  s->targets.push_back({"b", {rng.Uniform(0.7 * w, w - 4.0), rng.Uniform(4.0, h - 4.0)}});
  for (const char* id : {"v1", "v2", "v3"}) {
    s->robots.push_back({id, rng.Uniform(0.2, 0.5), {rng.Uniform(1.0, w - 1.0), rng.Uniform(1.0, h - 1.0)}});
  }
  const bool sight = seed % 2 == 0;
  double range_a = rng.Uniform(1.0, 3.0), range_b = rng.Uniform(1.0, 3.0);
  if (!sight) {
    range_a = std::min(range_a, 0.8 * (west - s->targets[0].second.x));
    range_b = std::min(range_b, 0.8 * (s->targets[1].second.x - east));
  }
  s->tasks.push_back(Monitor("m1", "v1", "a", range_a, sight));
  s->tasks.push_back(Monitor("m2", "v2", "b", range_b, sight));
  s->tasks.push_back("{id: r1, type: relay, robot: v3, between: [v1, v2], range: " + Num4(w + h) +
                     ", line_of_sight: true}");
}

// The strip 0 <= x <= g (g < 2r) between the west edge and a block.
void Strip(Random& rng, Scene* s) {
  const double w = rng.Uniform(20.0, 40.0), h = rng.Uniform(20.0, 40.0);
  s->workspace = std::make_pair(Vec2{0, 0}, Vec2{w, h});
  const double r = rng.Uniform(0.3, 1.0), gap = 2.0 * r * rng.Uniform(0.4, 0.85);
  const double length = rng.Uniform(8.0, 16.0), y0 = rng.Uniform(2.0, h - length - 2.0);
  const double range = length * rng.Uniform(0.3, 0.45), thick = range + rng.Uniform(1.0, 3.0);
  s->obstacles.push_back({"block", {Rect({gap, y0}, {gap + thick, y0 + length}), {}}});
  s->targets.push_back({"t1", {0.5 * gap, y0 + 0.5 * length}});
  s->robots.push_back({"v1", r, {rng.Uniform(gap + thick + 1.0, w - 1.0), rng.Uniform(1.0, h - 1.0)}});
  s->tasks.push_back(Monitor("m1", "v1", "t1", range, rng.Chance(0.5)));
}

// n robots of radius r within R of one target: n - 1 of them fit there
// pairwise 2r apart, n do not (2r / spread(n - 1) < R < 2r / spread(n), with
// spread(n) the largest smallest distance of n points in a unit disk).
void Packing(Random& rng, std::uint64_t seed, Scene* s) {
  const int n = 3 + static_cast<int>(seed % 4);
  const double spread[] = {2.0, std::sqrt(3.0), std::sqrt(2.0), 2.0 * std::sin(kPi / 5.0), 1.0};
  const double r = rng.Uniform(0.3, 1.0);
  const double fits = 2.0 * r / spread[n - 3], too_many = 2.0 * r / spread[n - 2];
  const double range = fits + (too_many - fits) * rng.Uniform(0.1, 0.9);
  s->targets.push_back({"t1", {0.0, 0.0}});
  for (int i = 0; i < n; ++i) {
    const std::string id = "v" + std::to_string(i + 1);
    s->robots.push_back({id, r, rng.Uniform(3.0, 10.0) * rng.Direction()});
    s->tasks.push_back(Monitor("m" + std::to_string(i + 1), id, "t1", range, false));
  }
  Place(rng, s);
}

// A block with a pocket along +x from its face x = 0, wp = a + 2r wide (a
// left to the centres, 0.2r to 0.8r) and depth = range + r + 1..3 deep; the
// target r from its bottom, every robot within `range` of it.  The walls
// are range + r + 1..2 thick, so every centre within range that clears the
// block lies in the pocket, in the rectangle a x range before the bottom:
// n = 1 + floor(1.1 x the area bound of that rectangle) robots do not fit.
void PocketPacking(Random& rng, Scene* s) {
  const double r = rng.Uniform(0.3, 1.0), a = 2.0 * r * rng.Uniform(0.1, 0.4);
  const double wp = a + 2.0 * r, range = 2.0 * r * rng.Uniform(3.0, 6.0);
  const double depth = range + r + rng.Uniform(1.0, 3.0);
  const double thick = range + r + rng.Uniform(1.0, 2.0), h = 0.5 * wp + thick;
  s->obstacles.push_back({"block",
                          {{{0, -h}, {depth + thick, -h}, {depth + thick, h}, {0, h},
                            {0, 0.5 * wp}, {depth, 0.5 * wp}, {depth, -0.5 * wp}, {0, -0.5 * wp}},
                           {}}});
  s->targets.push_back({"t1", {depth - r, 0.0}});
  const double d = 2.0 * r;
  const double bound = (a * range + (a + range) * d + kPi * d * d / 4.0) / (kPi * d * d / 4.0);
  const int n = 1 + static_cast<int>(std::floor(1.1 * bound));
  for (int i = 0; i < n; ++i) {
    const std::string id = "v" + std::to_string(i + 1);
    s->robots.push_back({id, r, {-rng.Uniform(3.0, 10.0), rng.Uniform(-10.0, 10.0)}});
    s->tasks.push_back(Monitor("m" + std::to_string(i + 1), id, "t1", range, false));
  }
  Place(rng, s);
}

}  // namespace

const char* GeometricKindName(GeometricKind kind) {
  switch (kind) {
    case GeometricKind::kSealedRoom: return "sealed_room";
    case GeometricKind::kNarrowPocket: return "narrow_pocket";
    case GeometricKind::kCorridorSight: return "corridor_sight";
    case GeometricKind::kRelayAcrossWall: return "relay_across_wall";
    case GeometricKind::kStrip: return "strip";
    case GeometricKind::kPacking: return "packing";
    case GeometricKind::kMonitorsAcrossWall: return "monitors_across_wall";
    case GeometricKind::kPocketPacking: return "pocket_packing";
  }
  return "?";
}

GeometricCase GenerateGeometricCase(GeometricKind kind, std::uint64_t seed) {
  Random rng(seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(kind) * 1000003u + 11u);
  Scene scene;
  GeometricCase out;
  out.kind = kind;
  out.expected_certificate = "empty_region";
  switch (kind) {
    case GeometricKind::kSealedRoom: SealedRoom(rng, seed, &scene); break;
    case GeometricKind::kNarrowPocket: NarrowPocket(rng, &scene); break;
    case GeometricKind::kCorridorSight: CorridorSight(rng, &scene); break;
    case GeometricKind::kRelayAcrossWall: RelayAcrossWall(rng, &scene); break;
    case GeometricKind::kStrip: Strip(rng, &scene); break;
    case GeometricKind::kPacking:
      Packing(rng, seed, &scene);
      out.single_robot = false;
      out.expected_certificate = "disk_packing";
      break;
    case GeometricKind::kMonitorsAcrossWall:
      MonitorsAcrossWall(rng, seed, &scene);
      out.single_robot = false;
      out.expected_certificate = "sight_separation";
      break;
    case GeometricKind::kPocketPacking:
      PocketPacking(rng, &scene);
      out.single_robot = false;
      out.expected_certificate = "region_packing";
      break;
  }
  out.yaml = "# " + std::string(GeometricKindName(kind)) + ", seed " + std::to_string(seed) +
             " (realize/geometric_cases.h): infeasible by construction\n" + scene.Write();
  Error error;
  std::optional<Scenario> parsed = ParseScenario(out.yaml, "<geometric>", &error);
  assert(parsed && "generated geometric case does not parse");
  if (parsed) out.scenario = std::move(*parsed);
  return out;
}

}  // namespace mtmr
