// ObstacleMap::SeparatingBarrier and ConvexHull: the finders' geometry of
// realize/'s sight_separation and region_packing certificates (docs/realize.md,
// "Geometric certificates").  Nothing here is a proof: realize/
// region_verifier.cc re-verifies every certificate built on it and shares no
// code with this file.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <list>
#include <optional>
#include <vector>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/convex_hull_2.h>

#include "geometry/exact_visibility.h"
#include "geometry/geometry.h"
#include "geometry/obstacle_map_impl.h"

namespace mtmr {
namespace geometry {
namespace {

using ExactPolygon = CGAL::Polygon_2<ExactKernel>;
using ExactPolygonWithHoles = CGAL::Polygon_with_holes_2<ExactKernel>;

struct Piece {
  int obstacle = -1;
  Ring ring;  // Convex, counter-clockwise.
  Vec2 centre;
  Vec2 lo, hi;  // Bounding box.
};

// An edge of the piece graph: pieces a and b (b == -1: the outside of the
// box), joined through `joint` (a point in both interiors, on their shared
// diagonal, or the exit point outside the box); `odd` says whether its curve
// (centre(a), joint, centre(b); or centre(a), joint for an exit) crosses x-y
// an odd number of times.
struct Link {
  int a = -1, b = -1;
  Vec2 joint;
  bool odd = false;
};

// A point inside a convex ring: its vertex centroid moved a little toward
// its first vertex (so that symmetric scenes do not put it on the line
// between the two points to separate, where no side could be told).
Vec2 Average(const Ring& ring) {
  Vec2 sum{0.0, 0.0};
  for (const Vec2& v : ring) sum = sum + v;
  const Vec2 centre = (1.0 / static_cast<double>(ring.size())) * sum;
  return centre + 0.1237 * (ring[0] - centre);
}

ExactPolygon ToExact(const Ring& ring) {
  ExactPolygon p;
  for (const Vec2& v : ring) p.push_back(ExactPoint(v.x, v.y));
  return p;
}

// A point in the interiors of both convex pieces: the vertex centroid of
// their intersection when it has an area.
std::optional<Vec2> Overlap(const Piece& a, const Piece& b) {
  if (a.hi.x <= b.lo.x || b.hi.x <= a.lo.x || a.hi.y <= b.lo.y || b.hi.y <= a.lo.y) {
    return std::nullopt;
  }
  std::list<ExactPolygonWithHoles> parts;
  CGAL::intersection(ToExact(a.ring), ToExact(b.ring), std::back_inserter(parts));
  for (const ExactPolygonWithHoles& part : parts) {
    const ExactPolygon& outer = part.outer_boundary();
    if (outer.size() < 3 || outer.area() <= 0) continue;
    Ring ring;
    for (auto v = outer.vertices_begin(); v != outer.vertices_end(); ++v) {
      ring.push_back({CGAL::to_double(v->x()), CGAL::to_double(v->y())});
    }
    return Average(ring);
  }
  return std::nullopt;
}

// A point of an edge the two pieces of one obstacle share (not its
// midpoint, for the reason of Average).
std::optional<Vec2> SharedEdge(const Piece& a, const Piece& b) {
  for (size_t i = 0; i < a.ring.size(); ++i) {
    const Vec2 p = a.ring[i], q = a.ring[(i + 1) % a.ring.size()];
    for (size_t j = 0; j < b.ring.size(); ++j) {
      const Vec2 r = b.ring[j], s = b.ring[(j + 1) % b.ring.size()];
      if ((p == s && q == r) || (p == r && q == s)) return p + 0.4321 * (q - p);
    }
  }
  return std::nullopt;
}

bool Outside(Vec2 p, Vec2 lo, Vec2 hi, double margin) {
  return p.x < lo.x - margin || p.y < lo.y - margin || p.x > hi.x + margin ||
         p.y > hi.y + margin;
}

// Whether segment p-q crosses x-y (filtered exact predicates), a collinear
// orientation counted as a left turn: the parity this gives along a closed
// curve is that of x-y moved a little (consistent, as in ray casting).
bool Crosses(Vec2 p, Vec2 q, Vec2 x, Vec2 y) {
  const Point_2 a(p.x, p.y), b(q.x, q.y), c(x.x, x.y), d(y.x, y.y);
  auto left = [](CGAL::Orientation o) { return o != CGAL::RIGHT_TURN; };
  return left(CGAL::orientation(a, b, c)) != left(CGAL::orientation(a, b, d)) &&
         left(CGAL::orientation(c, d, a)) != left(CGAL::orientation(c, d, b));
}

}  // namespace

Ring ConvexHull(const std::vector<Vec2>& points) {
  std::vector<Point_2> in, out;
  for (const Vec2& p : points) in.emplace_back(p.x, p.y);
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out));
  Ring hull;
  for (const Point_2& p : out) hull.push_back({p.x(), p.y()});
  return hull;
}

std::optional<Barrier> ObstacleMap::SeparatingBarrier(Vec2 x, Vec2 y, const Vec2* box_min,
                                                      const Vec2* box_max) const {
  const bool open = box_min != nullptr && box_max != nullptr;
  std::vector<Piece> pieces;
  for (int o = 0; o < size(); ++o) {
    for (const Ring& ring : ConvexPieces(o)) {
      Piece piece;
      piece.obstacle = o;
      piece.ring = ring;
      piece.centre = Average(ring);
      piece.lo = piece.hi = ring[0];
      for (const Vec2& v : ring) {
        piece.lo = {std::min(piece.lo.x, v.x), std::min(piece.lo.y, v.y)};
        piece.hi = {std::max(piece.hi.x, v.x), std::max(piece.hi.y, v.y)};
      }
      pieces.push_back(std::move(piece));
    }
  }
  const int n = static_cast<int>(pieces.size());
  std::vector<Link> links;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const std::optional<Vec2> joint = pieces[a].obstacle == pieces[b].obstacle
                                            ? SharedEdge(pieces[a], pieces[b])
                                            : Overlap(pieces[a], pieces[b]);
      if (!joint) continue;
      Link link{a, b, *joint, false};
      link.odd = Crosses(pieces[a].centre, *joint, x, y) != Crosses(*joint, pieces[b].centre, x, y);
      links.push_back(link);
    }
    if (!open) continue;
    const double margin = 1e-9 * impl_->scale;
    for (const Vec2& v : pieces[a].ring) {
      if (!Outside(v, *box_min, *box_max, margin)) continue;
      // Just inside the piece from the vertex, still outside the box.
      for (double t : {1e-3, 1e-6}) {
        const Vec2 exit = v + t * (pieces[a].centre - v);
        if (!Outside(exit, *box_min, *box_max, margin)) continue;
        links.push_back({a, -1, exit, Crosses(pieces[a].centre, exit, x, y)});
        break;
      }
    }
  }
  // Nodes 0..n-1 are the pieces, n the outside.  A spanning forest with the
  // parity of the curve from its root; a link closing an odd cycle is a
  // barrier.
  const int nodes = n + 1;
  auto node = [&](int piece) { return piece < 0 ? n : piece; };
  std::vector<std::vector<int>> at(nodes);
  for (size_t k = 0; k < links.size(); ++k) {
    at[node(links[k].a)].push_back(static_cast<int>(k));
    at[node(links[k].b)].push_back(static_cast<int>(k));
  }
  std::vector<int> parity(nodes, -1), via(nodes, -1), depth(nodes, 0);
  std::vector<bool> tree(links.size(), false);
  for (int root = 0; root < nodes; ++root) {
    if (parity[root] >= 0) continue;
    parity[root] = 0;
    std::vector<int> queue = {root};
    for (size_t head = 0; head < queue.size(); ++head) {
      const int u = queue[head];
      for (int k : at[u]) {
        const int v = node(links[k].a) == u ? node(links[k].b) : node(links[k].a);
        if (parity[v] >= 0) continue;
        parity[v] = parity[u] ^ static_cast<int>(links[k].odd);
        via[v] = k;
        depth[v] = depth[u] + 1;
        tree[k] = true;
        queue.push_back(v);
      }
    }
  }
  for (size_t k = 0; k < links.size(); ++k) {
    if (tree[k]) continue;
    const int u = node(links[k].a), v = node(links[k].b);
    if ((parity[u] ^ parity[v] ^ static_cast<int>(links[k].odd)) == 0) continue;
    // The cycle: u up to the common ancestor, down to v, back by link k.
    std::vector<int> up, down;  // Links from u and from v toward the ancestor.
    int a = u, b = v;
    auto parent = [&](int w) {
      const Link& l = links[via[w]];
      return node(l.a) == w ? node(l.b) : node(l.a);
    };
    while (a != b) {
      if (depth[a] >= depth[b]) {
        up.push_back(via[a]);
        a = parent(a);
      } else {
        down.push_back(via[b]);
        b = parent(b);
      }
    }
    std::vector<int> cycle_links = up;  // u -> ancestor -> v -> u.
    for (auto it = down.rbegin(); it != down.rend(); ++it) cycle_links.push_back(*it);
    cycle_links.push_back(static_cast<int>(k));
    std::vector<int> cycle_nodes = {u};
    for (int l : cycle_links) {
      const int w = cycle_nodes.back();
      cycle_nodes.push_back(node(links[l].a) == w ? node(links[l].b) : node(links[l].a));
    }
    cycle_nodes.pop_back();  // Back at u.
    // Rotate so that the outside (if on the cycle) comes first.
    const int m = static_cast<int>(cycle_links.size());
    int start = 0;
    for (int i = 0; i < m; ++i) {
      if (cycle_nodes[i] == n) start = i;
    }
    Barrier barrier;
    barrier.closed = cycle_nodes[start] != n;
    for (int s = 0; s < m; ++s) {
      const int i = (start + s) % m;
      const int w = cycle_nodes[i], next = cycle_nodes[(i + 1) % m];
      const Link& l = links[cycle_links[i]];
      if (w == n) {  // Leaving the outside: exit point, then the piece.
        barrier.points.push_back(l.joint);
        barrier.obstacles.push_back(pieces[next].obstacle);
      } else if (next == n) {  // Into the outside: centre, exit point.
        barrier.points.push_back(pieces[w].centre);
        barrier.obstacles.push_back(pieces[w].obstacle);
        barrier.points.push_back(l.joint);
      } else {
        barrier.points.push_back(pieces[w].centre);
        barrier.obstacles.push_back(pieces[w].obstacle);
        barrier.points.push_back(l.joint);
        barrier.obstacles.push_back(pieces[next].obstacle);
      }
    }
    return barrier;
  }
  return std::nullopt;
}

}  // namespace geometry
}  // namespace mtmr
