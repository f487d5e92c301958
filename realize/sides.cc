#include "realize/sides.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "realize/solve.h"

namespace mtmr {
namespace realize_internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// An edge of a counter-clockwise convex ring: outward unit normal n and
// offset c, so that n . x - c is the signed distance to its line (> 0
// outside).
struct Edge {
  Vec2 n;
  double c;
};

std::vector<Edge> Edges(const geometry::Ring& ring) {
  std::vector<Edge> edges;
  for (size_t k = 0; k < ring.size(); ++k) {
    const Vec2 a = ring[k], b = ring[(k + 1) % ring.size()];
    const Vec2 d = b - a;
    const double len = Norm(d);
    if (!(len > 0.0)) continue;
    const Vec2 n{d.y / len, -d.x / len};
    edges.push_back({n, Dot(n, a)});
  }
  return edges;
}

// Lower bound of the distance from p to the piece (exact outside in an edge
// region, negative inside): max over edges of n . p - c.
double EdgeDistance(const std::vector<Edge>& edges, Vec2 p, int* best) {
  double value = -kInf;
  for (size_t e = 0; e < edges.size(); ++e) {
    const double s = Dot(edges[e].n, p) - edges[e].c;
    if (s > value) {
      value = s;
      *best = static_cast<int>(e);
    }
  }
  return value;
}

double PointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = Dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(Dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return Norm(p - (a + t * ab));
}

struct Piece {
  geometry::Ring ring;
  std::vector<Edge> edges;
  Vec2 lo, hi;  // Bounding box.
};

std::vector<Piece> Pieces(const geometry::ObstacleMap& map) {
  std::vector<Piece> pieces;
  for (int o = 0; o < map.size(); ++o) {
    for (const geometry::Ring& ring : map.ConvexPieces(o)) {
      Piece piece;
      piece.ring = ring;
      piece.edges = Edges(ring);
      piece.lo = {kInf, kInf};
      piece.hi = {-kInf, -kInf};
      for (Vec2 v : ring) {
        piece.lo = {std::min(piece.lo.x, v.x), std::min(piece.lo.y, v.y)};
        piece.hi = {std::max(piece.hi.x, v.x), std::max(piece.hi.y, v.y)};
      }
      pieces.push_back(std::move(piece));
    }
  }
  return pieces;
}

double BoxDistance(const Piece& piece, Vec2 p) {
  const double dx = std::max({piece.lo.x - p.x, 0.0, p.x - piece.hi.x});
  const double dy = std::max({piece.lo.y - p.y, 0.0, p.y - piece.hi.y});
  return std::hypot(dx, dy);
}

// Distance between segment a-b and the piece's boundary, a lower bound 0
// when they may meet (only used to decide which pieces are near).
double SegmentPieceDistance(const Piece& piece, Vec2 a, Vec2 b) {
  int unused = -1;
  if (EdgeDistance(piece.edges, a, &unused) <= 0.0) return 0.0;
  double best = kInf;
  for (size_t k = 0; k < piece.ring.size(); ++k) {
    const Vec2 c = piece.ring[k], d = piece.ring[(k + 1) % piece.ring.size()];
    best = std::min({best, PointSegmentDistance(c, a, b), PointSegmentDistance(a, c, d),
                     PointSegmentDistance(b, c, d)});
  }
  // A crossing segment has both ends outside yet meets the piece: its
  // distance from some vertex or edge is then 0 only in the limit, so test
  // crossing directly (the separating-axis test along the segment normal).
  const Vec2 d = b - a;
  const Vec2 normal{-d.y, d.x};
  double lo = kInf, hi = -kInf;
  for (Vec2 v : piece.ring) {
    const double s = Dot(normal, v - a);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  bool separated = lo >= 0.0 || hi <= 0.0;
  for (const Edge& e : piece.edges) {
    separated = separated || (Dot(e.n, a) - e.c >= 0.0 && Dot(e.n, b) - e.c >= 0.0);
  }
  return separated ? best : 0.0;
}

int RankOf(const std::vector<int>& rank, int robot) {
  return rank.empty() ? 0 : rank[robot];
}

// The point each robot should be near: the fixed point of its first range
// or sight constraint (a monitored target, a relay's fixed end), else its
// position in `at`.
std::vector<Vec2> Anchors(const Model& model, const std::vector<Vec2>& at) {
  std::vector<Vec2> anchor = at;
  std::vector<bool> set(at.size(), false);
  for (const TaskConstraint& c : model.constraints) {
    if (c.robot < 0 || c.other.is_robot() || set[c.robot] || c.kind == Kind::kCentroid ||
        c.kind == Kind::kValue) {
      continue;
    }
    anchor[c.robot] = c.other.point;
    set[c.robot] = true;
  }
  return anchor;
}

// Step: clearance sides: the edges of each piece near `at` ordered by how
// far out of them the robot's anchor is (best first: the side facing the
// target it watches, or where it is); robot i takes the rank-th.
void ClearanceSides(const Model& model, const std::vector<Piece>& pieces,
                    const std::vector<Vec2>& at, double cutoff, const std::vector<int>& rank,
                    std::vector<Side>* out) {
  const std::vector<Vec2> anchor = Anchors(model, at);
  for (size_t i = 0; i < model.ids.size(); ++i) {
    for (const Piece& piece : pieces) {
      if (BoxDistance(piece, at[i]) > model.radius[i] + cutoff) continue;
      int edge = -1;
      if (EdgeDistance(piece.edges, at[i], &edge) > model.radius[i] + cutoff || edge < 0) {
        continue;
      }
      // Where the robot is clear of the piece already, keep that side.
      const Vec2 ref = EdgeDistance(piece.edges, at[i], &edge) >= model.radius[i]
                           ? at[i]
                           : anchor[i];
      std::vector<int> order(piece.edges.size());
      for (size_t e = 0; e < order.size(); ++e) order[e] = static_cast<int>(e);
      auto out_by = [&](int e) { return Dot(piece.edges[e].n, ref) - piece.edges[e].c; };
      std::stable_sort(order.begin(), order.end(),
                       [&](int a, int b) { return out_by(a) > out_by(b); });
      edge = order[RankOf(rank, static_cast<int>(i)) % static_cast<int>(order.size())];
      out->push_back({{{static_cast<int>(i), piece.edges[edge].n}},
                      piece.edges[edge].c + model.radius[i]});
    }
  }
}

// Step: sight sides of a robot and a fixed point q for one piece: an edge
// with both ends outside, or the piece on one side of the line through them
// (one half-plane through q per vertex).  The least violated at p.
void SightSides(int robot, Vec2 p, Vec2 q, const Piece& piece, int rank,
                std::vector<Side>* out) {
  std::vector<std::pair<double, std::vector<Side>>> options;
  for (const Edge& e : piece.edges) {
    if (Dot(e.n, q) - e.c < 0.0) continue;  // q is not outside this edge.
    options.push_back({std::max(0.0, e.c - Dot(e.n, p)), {{{{robot, e.n}}, e.c}}});
  }
  for (double sign : {1.0, -1.0}) {  // The piece left or right of q -> p.
    std::vector<Side> sides;
    double violation = 0.0;
    for (Vec2 v : piece.ring) {
      // cross(p - q, v - q) * sign >= 0  <=>  w . p >= w . q.
      const Vec2 w = sign * Vec2{(v - q).y, -(v - q).x};
      const double norm = Norm(w);
      if (!(norm > 0.0)) continue;  // q is a vertex.
      const Vec2 unit = (1.0 / norm) * w;
      violation = std::max(violation, Dot(unit, q) - Dot(unit, p));
      sides.push_back({{{robot, unit}}, Dot(unit, q)});
    }
    if (!sides.empty()) options.push_back({violation, std::move(sides)});
  }
  if (options.empty()) return;
  std::stable_sort(options.begin(), options.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::vector<Side>& chosen = options[rank % options.size()].second;
  out->insert(out->end(), chosen.begin(), chosen.end());
}

// Step: sight sides of two robots a, b for one piece: an edge with both
// outside (linear in both; the line through them would be bilinear).
void SightSidesBetween(int a, int b, const std::vector<Vec2>& at, const Piece& piece, int rank,
                       std::vector<Side>* out) {
  std::vector<std::pair<double, int>> options;
  for (size_t e = 0; e < piece.edges.size(); ++e) {
    const Edge& edge = piece.edges[e];
    const double violation = std::max(0.0, edge.c - Dot(edge.n, at[a])) +
                             std::max(0.0, edge.c - Dot(edge.n, at[b]));
    options.push_back({violation, static_cast<int>(e)});
  }
  if (options.empty()) return;
  std::stable_sort(options.begin(), options.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  const Edge& edge = piece.edges[options[rank % options.size()].second];
  out->push_back({{{a, edge.n}}, edge.c, true});
  out->push_back({{{b, edge.n}}, edge.c, true});
}

// Step: sight sides of every sight constraint.
void SightLineSides(const Model& model, const std::vector<Piece>& pieces,
                    const std::vector<Vec2>& at, double cutoff, const std::vector<int>& rank,
                    bool between_robots, std::vector<Side>* out) {
  for (const TaskConstraint& c : model.constraints) {
    if (c.kind != Kind::kSight && c.kind != Kind::kRelaySight) continue;
    if (c.other.is_robot() && !between_robots) continue;
    const Vec2 end = c.other.is_robot() ? at[c.other.robot] : c.other.point;
    for (const Piece& piece : pieces) {
      if (SegmentPieceDistance(piece, at[c.robot], end) > cutoff) continue;
      if (c.other.is_robot()) {
        SightSidesBetween(c.robot, c.other.robot, at, piece,
                          std::max(RankOf(rank, c.robot), RankOf(rank, c.other.robot)), out);
      } else {
        SightSides(c.robot, at[c.robot], c.other.point, piece, RankOf(rank, c.robot), out);
      }
    }
  }
}

// Step: separation sides: close pairs ordered along their current
// direction, turned by a quarter per rank of the higher-ranked robot.
void SeparationSides(const Model& model, const std::vector<Vec2>& at, double cutoff,
                     const std::vector<int>& rank, std::vector<Side>* out) {
  for (const auto& [i, j] : NearPairs(at, model.radius, cutoff)) {
    Vec2 d = at[i] - at[j];
    const double norm = Norm(d);
    Vec2 n = norm > 0.0 ? (1.0 / norm) * d : Vec2{1.0, 0.0};
    for (int r = std::max(RankOf(rank, i), RankOf(rank, j)) % 4; r > 0; --r) n = {-n.y, n.x};
    out->push_back({{{i, n}, {j, -1.0 * n}}, model.radius[i] + model.radius[j]});
  }
}

}  // namespace

std::vector<Side> ChooseSides(const Model& model, const geometry::ObstacleMap& map,
                              const std::vector<Vec2>& at, double cutoff,
                              const std::vector<int>& rank, bool between_robots) {
  std::vector<Side> sides;
  const std::vector<Piece> pieces = Pieces(map);
  ClearanceSides(model, pieces, at, cutoff, rank, &sides);
  SightLineSides(model, pieces, at, cutoff, rank, between_robots, &sides);
  SeparationSides(model, at, cutoff, rank, &sides);
  return sides;
}

}  // namespace realize_internal
}  // namespace mtmr
