#include "realize/planted.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "geometry/geometry.h"
#include "realize/generator_util.h"

namespace mtmr {
namespace {

using realize_internal::Random;
constexpr double kPi = realize_internal::kGeneratorPi;

// Coordinates are written with 4 decimals; every margin below is >= 0.02 m,
// so the rounding (<= 7.1e-5 m per point) keeps every constraint holding.
double Round(double v) { return realize_internal::Round4(v); }
Vec2 Round(Vec2 p) { return realize_internal::Round4(p); }
std::string Num(double v) { return realize_internal::Num4(v); }
std::string Pt(Vec2 p) { return realize_internal::Pt4(p); }

double SegmentPointDistance(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 ab = b - a;
  const double len2 = Dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(Dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return Norm(p - (a + t * ab));
}

double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

bool SegmentsCross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = Cross(b - a, c - a), d2 = Cross(b - a, d - a);
  const double d3 = Cross(d - c, a - c), d4 = Cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// Distance between segment a-b and a convex polygon's boundary (0 if they
// cross); `inside` tells whether a lies inside.
double SegmentPolygonDistance(Vec2 a, Vec2 b, const std::vector<Vec2>& poly) {
  double best = 1e300;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2 c = poly[i], d = poly[(i + 1) % poly.size()];
    if (SegmentsCross(a, b, c, d)) return 0.0;
    best = std::min({best, SegmentPointDistance(a, b, c), SegmentPointDistance(a, b, d),
                     SegmentPointDistance(c, d, a), SegmentPointDistance(c, d, b)});
  }
  return best;
}

bool InsideConvex(Vec2 p, const std::vector<Vec2>& poly) {  // poly CCW
  for (size_t i = 0; i < poly.size(); ++i) {
    if (Cross(poly[(i + 1) % poly.size()] - poly[i], p - poly[i]) <= 0) return false;
  }
  return true;
}

// A random convex obstacle around `centre`: a rotated rectangle or a
// triangle, counter-clockwise, rounded.
std::vector<Vec2> RandomObstacle(Random* rng, Vec2 centre, double size) {
  std::vector<Vec2> poly;
  const double angle = rng->Uniform(0.0, kPi);
  const Vec2 u{std::cos(angle), std::sin(angle)}, v{-u.y, u.x};
  if (rng->Chance(0.75)) {
    const double w = 0.5 * size * rng->Uniform(0.3, 1.0);
    const double h = 0.5 * size * rng->Uniform(0.1, 1.0);
    for (auto [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      poly.push_back(Round(centre + (sx * w) * u + (sy * h) * v));
    }
  } else {
    for (int k = 0; k < 3; ++k) {
      const double a = angle + k * 2.0 * kPi / 3.0 + rng->Uniform(-0.4, 0.4);
      poly.push_back(Round(centre + (0.5 * size) * Vec2{std::cos(a), std::sin(a)}));
    }
  }
  if (Cross(poly[1] - poly[0], poly[2] - poly[0]) < 0) std::reverse(poly.begin(), poly.end());
  return poly;
}

struct Sight {  // A sight line that must stay clear.
  Vec2 a, b;
};

}  // namespace

PlantedOptions PlantedMix(std::uint64_t seed, int index, int max_robots,
                          int max_obstacles, int min_robots) {
  Random rng(seed * 0x100000001B3ull + static_cast<std::uint64_t>(index) * 7919u + 17u);
  PlantedOptions o;
  o.robots = rng.Int(min_robots, std::max(min_robots, max_robots));
  o.obstacles = rng.Int(0, std::max(0, max_obstacles));
  o.seed = rng.Next();
  return o;
}

PlantedScenario GeneratePlanted(const PlantedOptions& options) {
  assert(options.robots >= 2 && options.obstacles >= 0);
  Random rng(options.seed);
  const int n = options.robots;
  const double side = Round(6.0 * std::sqrt(static_cast<double>(n)) + 14.0);
  const double tolerance = options.centroid_tolerance;

  // 1. Robot positions (and radii): inside the workspace, apart.
  std::vector<Vec2> p;
  std::vector<double> radius;
  for (int i = 0; i < n; ++i) {
    const double r = Round(rng.Uniform(0.25, 0.5));
    for (int attempt = 0;; ++attempt) {
      const Vec2 q = Round(Vec2{rng.Uniform(r + 0.1, side - r - 0.1),
                                rng.Uniform(r + 0.1, side - r - 0.1)});
      bool ok = true;
      for (int j = 0; j < i && ok; ++j) ok = Norm(q - p[j]) >= r + radius[j] + 0.1;
      if (ok || attempt > 1000) {
        p.push_back(q);
        radius.push_back(r);
        break;
      }
    }
  }
  auto id = [](int i) { return "v" + std::to_string(i); };

  // 2. Tasks that hold at p with margin; targets placed for them.
  std::vector<std::string> targets;   // YAML lines
  std::vector<Vec2> target_points;
  std::vector<std::string> tasks;
  std::vector<Sight> sights;
  auto add_target = [&](Vec2 q) {
    const std::string t = "t" + std::to_string(targets.size());
    targets.push_back("  - {id: " + t + ", position: " + Pt(q) + "}");
    target_points.push_back(q);
    return t;
  };
  auto in_workspace = [&](Vec2 q) {
    return q.x > 0.2 && q.y > 0.2 && q.x < side - 0.2 && q.y < side - 0.2;
  };
  const int num_tasks = std::max(2, static_cast<int>(std::lround(n * rng.Uniform(0.8, 1.3))));
  for (int k = 0; k < num_tasks; ++k) {
    const std::string task_id = "k" + std::to_string(k);
    const double kind = rng.Uniform(0.0, 1.0);
    if (kind < 0.5) {  // monitor
      const int v = rng.Int(0, n - 1);
      Vec2 q;
      do {
        q = Round(p[v] + rng.Uniform(0.8, 5.0) * rng.Direction());
      } while (!in_workspace(q));
      const double range = Round(Norm(q - p[v]) + rng.Uniform(0.05, 1.0));
      const bool los = rng.Chance(0.7);
      if (los) sights.push_back({p[v], q});
      tasks.push_back("  - {id: " + task_id + ", type: monitor, robot: " + id(v) +
                      ", target: " + add_target(q) + ", range: " + Num(range) +
                      ", line_of_sight: " + (los ? "true" : "false") + "}");
    } else if (kind < 0.8) {  // centroid of 2 or 3 nearby robots
      const int size = std::min(n, rng.Chance(0.5) ? 2 : 3);
      const int first = rng.Int(0, n - 1);
      std::vector<int> order(n);
      for (int i = 0; i < n; ++i) order[i] = i;
      std::sort(order.begin(), order.end(), [&](int a, int b) {
        const double da = Norm(p[a] - p[first]), db = Norm(p[b] - p[first]);
        return da != db ? da < db : a < b;
      });
      // The robot, then a random pick among its 6 nearest others.
      std::vector<int> members = {first};
      while (static_cast<int>(members.size()) < size) {
        const int pick = order[rng.Int(1, std::min(n - 1, 6))];
        if (std::find(members.begin(), members.end(), pick) == members.end()) {
          members.push_back(pick);
        }
      }
      Vec2 mean;
      std::string list;
      for (size_t m = 0; m < members.size(); ++m) {
        mean = mean + p[members[m]];
        list += (m ? ", " : "") + id(members[m]);
      }
      mean = (1.0 / members.size()) * mean;
      const Vec2 at = Round(mean + rng.Uniform(0.0, 0.75 * tolerance - 0.002) * rng.Direction());
      tasks.push_back("  - {id: " + task_id + ", type: centroid, robots: [" + list +
                      "], at: " + Pt(at) + ", tolerance: " + Num(tolerance) + "}");
    } else {  // relay between a robot and a robot or a new target
      const int c = rng.Int(0, n - 1);
      int a = rng.Int(0, n - 1);
      while (a == c) a = rng.Int(0, n - 1);
      Vec2 end_a = p[a], end_b;
      std::string b_name;
      if (rng.Chance(0.5) && n >= 3) {
        int b = rng.Int(0, n - 1);
        while (b == c || b == a) b = rng.Int(0, n - 1);
        end_b = p[b];
        b_name = id(b);
      } else {
        do {
          end_b = Round(p[c] + rng.Uniform(1.0, 8.0) * rng.Direction());
        } while (!in_workspace(end_b));
        b_name = add_target(end_b);
      }
      const double range =
          Round(std::max(Norm(p[c] - end_a), Norm(p[c] - end_b)) + rng.Uniform(0.1, 1.5));
      const bool los = rng.Chance(0.5);
      if (los) {
        sights.push_back({p[c], end_a});
        sights.push_back({p[c], end_b});
      }
      tasks.push_back("  - {id: " + task_id + ", type: relay, robot: " + id(c) + ", between: [" +
                      id(a) + ", " + b_name + "], range: " + Num(range) +
                      ", line_of_sight: " + (los ? "true" : "false") + "}");
    }
  }

  // 3. Obstacles near the robots and targets that touch no robot (clearance
  // radius + 0.05), contain no target and block no sight line (0.02 clear).
  std::vector<std::vector<Vec2>> obstacles;
  for (int attempt = 0; static_cast<int>(obstacles.size()) < options.obstacles && attempt < 400;
       ++attempt) {
    const bool near_target = !target_points.empty() && rng.Chance(0.5);
    const Vec2 anchor = near_target ? target_points[rng.Int(0, target_points.size() - 1)]
                                    : p[rng.Int(0, n - 1)];
    const double size = rng.Uniform(1.0, 2.0 + 0.12 * side);
    const Vec2 centre = anchor + rng.Uniform(1.0, 0.8 * size + 2.0) * rng.Direction();
    std::vector<Vec2> poly = RandomObstacle(&rng, centre, size);
    bool ok = true;
    for (Vec2 v : poly) ok = ok && in_workspace(v);
    for (int i = 0; i < n && ok; ++i) {
      ok = !InsideConvex(p[i], poly) &&
           SegmentPolygonDistance(p[i], p[i], poly) >= radius[i] + 0.05;
    }
    for (size_t t = 0; t < target_points.size() && ok; ++t) {
      ok = !InsideConvex(target_points[t], poly) &&
           SegmentPolygonDistance(target_points[t], target_points[t], poly) >= 0.02;
    }
    for (const Sight& s : sights) {
      if (!ok) break;
      ok = !InsideConvex(s.a, poly) && SegmentPolygonDistance(s.a, s.b, poly) >= 0.02;
    }
    for (const std::vector<Vec2>& other : obstacles) {
      if (!ok) break;
      for (Vec2 v : poly) ok = ok && !InsideConvex(v, other);
      for (Vec2 v : other) ok = ok && !InsideConvex(v, poly);
      for (size_t e = 0; e < poly.size() && ok; ++e) {
        ok = SegmentPolygonDistance(poly[e], poly[(e + 1) % poly.size()], other) >= 0.2;
      }
    }
    if (ok) obstacles.push_back(std::move(poly));
  }
  std::vector<geometry::PolygonWithHoles> polygons;
  for (const auto& poly : obstacles) polygons.push_back({poly, {}});
  const geometry::ObstacleMap map(polygons);

  // 4. Starts: the planted position moved up to 8 m, in the workspace and
  // clear of the obstacles (not necessarily of one another).
  std::ostringstream yaml;
  yaml << "# Planted-feasible scenario (realize/planted.cc): robots " << n << ", obstacles "
       << obstacles.size() << ", seed " << options.seed << "\n";
  yaml << "workspace: {min: [0, 0], max: [" << Num(side) << ", " << Num(side) << "]}\n";
  yaml << "robots:\n";
  PlantedScenario out;
  for (int i = 0; i < n; ++i) {
    Vec2 s = p[i];
    for (int attempt = 0; attempt < 200; ++attempt) {
      Vec2 q = p[i] + rng.Uniform(0.0, 8.0) * rng.Direction();
      q = Round(Vec2{std::clamp(q.x, radius[i] + 0.05, side - radius[i] - 0.05),
                     std::clamp(q.y, radius[i] + 0.05, side - radius[i] - 0.05)});
      if (map.empty() || map.SignedDistance(q, nullptr, nullptr) > radius[i] + 0.05) {
        s = q;
        break;
      }
    }
    yaml << "  - {id: " << id(i) << ", start: " << Pt(s) << ", radius: " << Num(radius[i])
         << "}\n";
    out.positions[id(i)] = p[i];
  }
  if (!targets.empty()) {
    yaml << "targets:\n";
    for (const std::string& t : targets) yaml << t << "\n";
  }
  if (!obstacles.empty()) {
    yaml << "obstacles:\n";
    for (size_t o = 0; o < obstacles.size(); ++o) {
      yaml << "  - {id: o" << o << ", polygon: [";
      for (size_t v = 0; v < obstacles[o].size(); ++v) {
        yaml << (v ? ", " : "") << Pt(obstacles[o][v]);
      }
      yaml << "]}\n";
    }
  }
  yaml << "tasks:\n";
  for (const std::string& t : tasks) yaml << t << "\n";
  out.yaml = yaml.str();
  Error error;
  std::optional<Scenario> scenario = ParseScenario(out.yaml, "<planted>", &error);
  if (!scenario) {
    std::fprintf(stderr, "planted scenario does not parse: %s\n%s", error.ToString().c_str(),
                 out.yaml.c_str());
    assert(false && "GeneratePlanted produced an invalid scenario");
  }
  out.scenario = std::move(*scenario);
  return out;
}

}  // namespace mtmr
