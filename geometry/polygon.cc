// ValidatePolygon: structural checks of obstacle polygons with exact CGAL
// predicates (Kernel in kernel.h).
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <CGAL/Polygon_2_algorithms.h>

#include "geometry/geometry.h"
#include "geometry/kernel.h"

namespace mtmr {
namespace geometry {
namespace {

std::string RingName(int ring) {
  if (ring < 0) return "outer boundary";
  return "hole " + std::to_string(ring);
}

bool Fail(int ring, int vertex, const std::string& message,
          PolygonProblem* problem) {
  problem->ring = ring;
  problem->vertex = vertex;
  problem->message = message;
  return false;
}

std::string FormatPoint(const Vec2& v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::vector<Point_2> ToPoints(const Ring& ring) {
  std::vector<Point_2> points;
  points.reserve(ring.size());
  for (const Vec2& v : ring) points.emplace_back(v.x, v.y);
  return points;
}

// Checks one ring on its own: size, finiteness, non-zero area, simplicity.
// Returns false and fills *problem on the first failure.
bool ValidateRing(const Ring& ring, int ring_index, PolygonProblem* problem) {
  const std::string name = RingName(ring_index);
  const int n = static_cast<int>(ring.size());
  if (n < 3) {
    return Fail(ring_index, -1,
                name + " has " + std::to_string(n) +
                    " vertices; at least 3 are required",
                problem);
  }
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(ring[i].x) || !std::isfinite(ring[i].y)) {
      return Fail(ring_index, i,
                  name + " vertex " + std::to_string(i) +
                      " has a non-finite coordinate",
                  problem);
    }
  }
  const std::vector<Point_2> pts = ToPoints(ring);
  // Coincident consecutive vertices (zero-length edges).
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    if (pts[i] == pts[j]) {
      return Fail(ring_index, j,
                  name + " is not simple (vertices " + std::to_string(i) +
                      " and " + std::to_string(j) + " coincide at " +
                      FormatPoint(ring[i]) + ")",
                  problem);
    }
  }
  // Zero area: all vertices on one line.
  bool all_collinear = true;
  for (int i = 2; i < n && all_collinear; ++i) {
    if (CGAL::orientation(pts[0], pts[1], pts[i]) != CGAL::COLLINEAR) {
      all_collinear = false;
    }
  }
  if (all_collinear) {
    return Fail(ring_index, -1,
                name + " is degenerate (zero area: all vertices are collinear)",
                problem);
  }
  // Simplicity: adjacent edges may only share their common vertex (no
  // fold-back), non-adjacent edges must not meet at all.
  for (int i = 0; i < n; ++i) {
    const Segment_2 ei(pts[i], pts[(i + 1) % n]);
    for (int j = i + 1; j < n; ++j) {
      const Segment_2 ej(pts[j], pts[(j + 1) % n]);
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      bool bad = false;
      if (adjacent) {
        // Shared vertex s; the edges overlap iff the three points are
        // collinear and the far ends lie on the same side of s.
        const Point_2& s = (j == i + 1) ? pts[j] : pts[i];
        const Point_2& u = (j == i + 1) ? pts[i] : pts[j];
        const Point_2& w = (j == i + 1) ? pts[(j + 1) % n] : pts[(i + 1) % n];
        if (n == 3) {
          bad = false;  // Three distinct, non-collinear points: a triangle.
        } else if (CGAL::orientation(u, s, w) == CGAL::COLLINEAR &&
                   !CGAL::collinear_are_strictly_ordered_along_line(u, s, w)) {
          bad = true;
        }
      } else {
        bad = CGAL::do_intersect(ei, ej);
      }
      if (bad) {
        return Fail(ring_index, i,
                    name + " is not simple (edges " + std::to_string(i) +
                        " and " + std::to_string(j) + " " +
                        (adjacent ? "overlap" : "cross or touch") + ")",
                    problem);
      }
    }
  }
  // Belt and braces: CGAL's own test must agree.
  if (!CGAL::is_simple_2(pts.begin(), pts.end(), Kernel())) {
    return Fail(ring_index, -1, name + " is not simple", problem);
  }
  if (CGAL::orientation_2(pts.begin(), pts.end(), Kernel()) ==
      CGAL::COLLINEAR) {
    return Fail(ring_index, -1, name + " has zero area", problem);
  }
  return true;
}

// True when some edge of ring `a` meets some edge of ring `b`; reports the
// first pair through *edge_a / *edge_b.
bool RingsMeet(const std::vector<Point_2>& a, const std::vector<Point_2>& b,
               int* edge_a, int* edge_b) {
  const int na = static_cast<int>(a.size());
  const int nb = static_cast<int>(b.size());
  for (int i = 0; i < na; ++i) {
    const Segment_2 ea(a[i], a[(i + 1) % na]);
    for (int j = 0; j < nb; ++j) {
      if (CGAL::do_intersect(ea, Segment_2(b[j], b[(j + 1) % nb]))) {
        *edge_a = i;
        *edge_b = j;
        return true;
      }
    }
  }
  return false;
}

}  // namespace

bool ValidatePolygon(const PolygonWithHoles& polygon, PolygonProblem* problem) {
  if (!ValidateRing(polygon.outer, -1, problem)) return false;
  const int num_holes = static_cast<int>(polygon.holes.size());
  for (int h = 0; h < num_holes; ++h) {
    if (!ValidateRing(polygon.holes[h], h, problem)) return false;
  }
  const std::vector<Point_2> outer = ToPoints(polygon.outer);
  std::vector<std::vector<Point_2>> holes;
  holes.reserve(num_holes);
  for (const Ring& hole : polygon.holes) holes.push_back(ToPoints(hole));

  // Holes strictly inside the outer boundary.
  for (int h = 0; h < num_holes; ++h) {
    const std::string name = RingName(h);
    for (int i = 0; i < static_cast<int>(holes[h].size()); ++i) {
      const CGAL::Bounded_side side = CGAL::bounded_side_2(
          outer.begin(), outer.end(), holes[h][i], Kernel());
      if (side != CGAL::ON_BOUNDED_SIDE) {
        return Fail(h, i,
                    name + " is not inside the outer boundary (vertex " +
                        std::to_string(i) + " at " +
                        FormatPoint(polygon.holes[h][i]) + " lies " +
                        (side == CGAL::ON_BOUNDARY ? "on the outer boundary"
                                                   : "outside") +
                        ")",
                    problem);
      }
    }
    int eh = -1, eo = -1;
    if (RingsMeet(holes[h], outer, &eh, &eo)) {
      return Fail(h, eh,
                  name + " is not inside the outer boundary (edge " +
                      std::to_string(eh) + " meets outer edge " +
                      std::to_string(eo) + ")",
                  problem);
    }
  }
  // Holes pairwise disjoint (neither touching nor nested).
  for (int h = 0; h < num_holes; ++h) {
    for (int k = h + 1; k < num_holes; ++k) {
      int eh = -1, ek = -1;
      if (RingsMeet(holes[h], holes[k], &eh, &ek)) {
        return Fail(k, -1,
                    "holes " + std::to_string(h) + " and " +
                        std::to_string(k) + " overlap (edge " +
                        std::to_string(eh) + " of hole " + std::to_string(h) +
                        " meets edge " + std::to_string(ek) + " of hole " +
                        std::to_string(k) + ")",
                    problem);
      }
      // No edge contact: overlap can only be nesting.
      const bool k_in_h =
          CGAL::bounded_side_2(holes[h].begin(), holes[h].end(), holes[k][0],
                               Kernel()) != CGAL::ON_UNBOUNDED_SIDE;
      const bool h_in_k =
          CGAL::bounded_side_2(holes[k].begin(), holes[k].end(), holes[h][0],
                               Kernel()) != CGAL::ON_UNBOUNDED_SIDE;
      if (k_in_h || h_in_k) {
        return Fail(k, 0,
                    "holes " + std::to_string(h) + " and " +
                        std::to_string(k) + " overlap (hole " +
                        std::to_string(k_in_h ? k : h) +
                        " lies inside hole " + std::to_string(k_in_h ? h : k) +
                        ")",
                    problem);
      }
    }
  }
  *problem = PolygonProblem();
  return true;
}

}  // namespace geometry
}  // namespace mtmr
