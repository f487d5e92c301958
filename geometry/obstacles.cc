// ObstacleMap: signed distance, exact segment blocking and the continuous
// sight-violation measure.  Distances and gradients use doubles; every yes/no
// answer (inside, blocked) uses CGAL's filtered exact predicates.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <CGAL/Polygon_2_algorithms.h>

#include "geometry/geometry.h"
#include "geometry/kernel.h"
#include "geometry/obstacle_map_impl.h"

namespace mtmr {
namespace geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Point_2 ToPoint(Vec2 v) { return Point_2(v.x, v.y); }
Vec2 Perp(Vec2 v) { return {-v.y, v.x}; }  // rotated +90 degrees

// Signed area (shoelace), only used to decide the ring orientation of
// validated (simple, non-degenerate) rings.
bool IsCounterClockwise(const std::vector<Point_2>& ring) {
  return CGAL::orientation_2(ring.begin(), ring.end(), Kernel()) ==
         CGAL::COUNTERCLOCKWISE;
}

// True when the direction from v towards x lies strictly inside the material
// wedge at vertex v, whose material is to the left of u->v and of v->w.  The
// wedge is swept counter-clockwise from w - v to u - v.  Exact.
bool InMaterialWedge(const Point_2& u, const Point_2& v, const Point_2& w,
                     const Point_2& x) {
  const CGAL::Orientation turn = CGAL::orientation(v, w, u);
  if (turn == CGAL::LEFT_TURN) {  // convex vertex
    return CGAL::orientation(v, w, x) == CGAL::LEFT_TURN &&
           CGAL::orientation(v, x, u) == CGAL::LEFT_TURN;
  }
  if (turn == CGAL::COLLINEAR) {  // straight vertex: a half-plane
    return CGAL::orientation(v, w, x) == CGAL::LEFT_TURN;
  }
  // Reflex vertex: the complement (from u - v ccw to w - v) is convex.
  const bool in_closed_complement =
      CGAL::orientation(v, u, x) != CGAL::RIGHT_TURN &&
      CGAL::orientation(v, x, w) != CGAL::RIGHT_TURN;
  return !in_closed_complement;
}

// Distance from p to the boundary of `obstacle`, nearest boundary point in
// *nearest and the index of the nearest edge in *edge.
double BoundaryDistance(const Obstacle& obstacle, Vec2 p, Vec2* nearest,
                        int* edge) {
  double best_d2 = kInf;
  const int num_edges = static_cast<int>(obstacle.edges.size());
  for (int k = 0; k < num_edges; ++k) {
    const BoundaryEdge& e = obstacle.edges[k];
    double t = Dot(p - e.p, e.d) * e.inv_len2;
    t = std::clamp(t, 0.0, 1.0);
    const Vec2 c = e.p + t * e.d;
    const Vec2 r = p - c;
    const double d2 = r.x * r.x + r.y * r.y;
    if (d2 < best_d2) {
      best_d2 = d2;
      *nearest = c;
      *edge = k;
    }
  }
  return std::sqrt(best_d2);
}

// A value with its gradient w.r.t. both segment endpoints.
struct Term {
  double value = kInf;
  Vec2 ga;
  Vec2 gb;
};

// A point where the segment enters or leaves an obstacle ring, at distance t
// from a along the segment.  kind: 0 = crossing of an edge whose direction in
// segment-local coordinates has slope m = dt/ds, 1 = through a vertex.
struct Breakpoint {
  double t;
  int kind;
  double m;
};

}  // namespace

bool ObstacleMap::Impl::StrictlyInside(int i, const Point_2& p) const {
  const Obstacle& o = obstacles[i];
  const double x = p.x(), y = p.y();
  if (x <= o.min_x || x >= o.max_x || y <= o.min_y || y >= o.max_y) {
    return false;
  }
  if (CGAL::bounded_side_2(o.rings[0].begin(), o.rings[0].end(), p,
                           Kernel()) != CGAL::ON_BOUNDED_SIDE) {
    return false;
  }
  for (size_t k = 1; k < o.rings.size(); ++k) {
    if (CGAL::bounded_side_2(o.rings[k].begin(), o.rings[k].end(), p,
                             Kernel()) != CGAL::ON_UNBOUNDED_SIDE) {
      return false;
    }
  }
  return true;
}

// The closed segment a-b meets the open interior iff one of:
//  1. an endpoint lies strictly inside;
//  2. it crosses an edge properly (interiors meet transversally);
//  3. an endpoint lies in the relative interior of an edge and the other
//     endpoint is strictly on the material side of that edge;
//  4. it passes through (or ends at) a vertex and leaves it, towards a or b,
//     strictly inside the vertex's material wedge.
// Every component of (segment ∩ interior) starts at an endpoint (case 1) or
// at a boundary point, which is an edge point (2, 3) or a vertex (4).
bool ObstacleMap::Impl::Blocks(int i, const Point_2& a, const Point_2& b) const {
  const Obstacle& o = obstacles[i];
  // Bounding boxes (comparisons of input doubles are exact).
  if (std::max(a.x(), b.x()) < o.min_x || std::min(a.x(), b.x()) > o.max_x ||
      std::max(a.y(), b.y()) < o.min_y || std::min(a.y(), b.y()) > o.max_y) {
    return false;
  }
  if (StrictlyInside(i, a)) return true;
  if (a == b) return false;
  if (StrictlyInside(i, b)) return true;
  for (const BoundaryEdge& e : o.edges) {
    const CGAL::Orientation oa = CGAL::orientation(e.cp, e.cq, a);
    const CGAL::Orientation ob = CGAL::orientation(e.cp, e.cq, b);
    if (oa != CGAL::COLLINEAR && ob != CGAL::COLLINEAR && oa != ob) {
      const CGAL::Orientation op = CGAL::orientation(a, b, e.cp);
      const CGAL::Orientation oq = CGAL::orientation(a, b, e.cq);
      if (op != CGAL::COLLINEAR && oq != CGAL::COLLINEAR && op != oq) {
        return true;
      }
    }
    if (oa == CGAL::COLLINEAR && ob == CGAL::LEFT_TURN &&
        CGAL::collinear_are_strictly_ordered_along_line(e.cp, a, e.cq)) {
      return true;
    }
    if (ob == CGAL::COLLINEAR && oa == CGAL::LEFT_TURN &&
        CGAL::collinear_are_strictly_ordered_along_line(e.cp, b, e.cq)) {
      return true;
    }
  }
  for (const std::vector<Point_2>& ring : o.rings) {
    const int n = static_cast<int>(ring.size());
    for (int k = 0; k < n; ++k) {
      const Point_2& v = ring[k];
      if (CGAL::orientation(a, b, v) != CGAL::COLLINEAR ||
          !CGAL::collinear_are_ordered_along_line(a, v, b)) {
        continue;
      }
      const Point_2& u = ring[(k + n - 1) % n];
      const Point_2& w = ring[(k + 1) % n];
      if (v != a && InMaterialWedge(u, v, w, a)) return true;
      if (v != b && InMaterialWedge(u, v, w, b)) return true;
    }
  }
  return false;
}

ObstacleMap::ObstacleMap(const std::vector<PolygonWithHoles>& obstacles)
    : impl_(std::make_unique<Impl>()) {
  impl_->obstacles.reserve(obstacles.size());
  double extent = 0.0;
  for (const PolygonWithHoles& polygon : obstacles) {
#ifndef NDEBUG
    PolygonProblem problem;
    assert(ValidatePolygon(polygon, &problem) && "invalid obstacle polygon");
#endif
    Obstacle o;
    std::vector<const Ring*> inputs = {&polygon.outer};
    for (const Ring& hole : polygon.holes) inputs.push_back(&hole);
    for (size_t r = 0; r < inputs.size(); ++r) {
      std::vector<Point_2> ring;
      ring.reserve(inputs[r]->size());
      for (const Vec2& v : *inputs[r]) ring.push_back(ToPoint(v));
      const bool want_ccw = (r == 0);
      if (ring.size() >= 3 && IsCounterClockwise(ring) != want_ccw) {
        std::reverse(ring.begin(), ring.end());
      }
      std::vector<Vec2> ring_d;
      ring_d.reserve(ring.size());
      for (const Point_2& p : ring) ring_d.push_back({p.x(), p.y()});
      o.rings.push_back(std::move(ring));
      o.rings_d.push_back(std::move(ring_d));
    }
    o.min_x = o.min_y = kInf;
    o.max_x = o.max_y = -kInf;
    for (const Vec2& v : o.rings_d[0]) {
      o.min_x = std::min(o.min_x, v.x);
      o.max_x = std::max(o.max_x, v.x);
      o.min_y = std::min(o.min_y, v.y);
      o.max_y = std::max(o.max_y, v.y);
      extent = std::max({extent, std::abs(v.x), std::abs(v.y)});
    }
    for (size_t r = 0; r < o.rings.size(); ++r) {
      const int n = static_cast<int>(o.rings[r].size());
      for (int k = 0; k < n; ++k) {
        BoundaryEdge e;
        e.p = o.rings_d[r][k];
        e.q = o.rings_d[r][(k + 1) % n];
        e.d = e.q - e.p;
        const double len2 = Dot(e.d, e.d);
        e.inv_len2 = len2 > 0 ? 1.0 / len2 : 0.0;
        const double len = std::sqrt(len2);
        e.outward_normal = len > 0 ? Vec2{e.d.y / len, -e.d.x / len} : Vec2{};
        e.cp = o.rings[r][k];
        e.cq = o.rings[r][(k + 1) % n];
        e.ring = static_cast<int>(r);
        o.edges.push_back(e);
      }
    }
    impl_->obstacles.push_back(std::move(o));
  }
  impl_->scale = std::max(1.0, extent);
}

ObstacleMap::~ObstacleMap() = default;
ObstacleMap::ObstacleMap(ObstacleMap&&) noexcept = default;
ObstacleMap& ObstacleMap::operator=(ObstacleMap&&) noexcept = default;

int ObstacleMap::size() const {
  return impl_ ? static_cast<int>(impl_->obstacles.size()) : 0;
}

double ObstacleMap::SignedDistance(Vec2 p, Vec2* gradient,
                                   int* obstacle) const {
  double best = kInf;
  int best_index = -1;
  Vec2 best_grad{0.0, 0.0};
  const int num = size();
  for (int i = 0; i < num; ++i) {
    const Obstacle& o = impl_->obstacles[i];
    const double dx = std::max({o.min_x - p.x, 0.0, p.x - o.max_x});
    const double dy = std::max({o.min_y - p.y, 0.0, p.y - o.max_y});
    const bool in_box = dx == 0.0 && dy == 0.0;
    // Outside the box the signed distance is at least the box distance.
    if (!in_box && (best <= 0.0 || dx * dx + dy * dy >= best * best)) continue;
    Vec2 nearest;
    int edge = -1;
    const double dist = BoundaryDistance(o, p, &nearest, &edge);
    const bool inside = in_box && impl_->StrictlyInside(i, ToPoint(p));
    const double sd = inside ? -dist : dist;
    if (sd < best) {
      best = sd;
      best_index = i;
      if (dist > 0.0) {
        const double sign = inside ? -1.0 : 1.0;
        best_grad = (sign / dist) * (p - nearest);
      } else {
        best_grad = o.edges[edge].outward_normal;
      }
    }
  }
  if (gradient != nullptr) *gradient = best_grad;
  if (obstacle != nullptr) *obstacle = best_index;
  return best;
}

bool ObstacleMap::SegmentBlocked(Vec2 a, Vec2 b, int* obstacle) const {
  const Point_2 pa = ToPoint(a), pb = ToPoint(b);
  const int num = size();
  for (int i = 0; i < num; ++i) {
    if (impl_->Blocks(i, pa, pb)) {
      if (obstacle != nullptr) *obstacle = i;
      return true;
    }
  }
  if (obstacle != nullptr) *obstacle = -1;
  return false;
}

// SightViolation, per blocking obstacle O (exact test), in segment-local
// coordinates t = u.(x - a) along the segment (u = (b - a)/L) and
// s = n.(x - a) across it (n = u rotated +90 degrees):
//
//   S+ = max s over (outer ring of O) ∩ slab{0 <= t <= L}
//   S- = max -s over the same set
//        Shifting the segment sideways by S+ along +n (or S- along -n) makes
//        it a supporting line of the part of O it spans, so it no longer meets
//        O's interior.  The maximum is attained at an outer vertex inside the
//        slab or where an outer edge crosses the slab lines t = 0 or t = L.
//   Ab = L - t_first   (pull b back to where the segment first enters O)
//   Aa = t_last        (pull a forward to where the segment last leaves O)
//
//   violation(O) = min(S+, S-, Aa, Ab).
//
// The sideways terms alone jump when an endpoint slips into an obstacle (the
// segment is then blocked with S± large); the axial terms make the measure go
// to 0 there.  The total is continuous for convex obstacles; for non-convex
// ones it can jump when the segment grazes a reflex part tangentially.  It is
// 0 exactly when SegmentBlocked is false (gated by the exact test).
// Gradients are the analytic derivatives of the active (minimal) term.
// A degenerate segment (|b - a| ~ 0) scores the depth of a inside obstacles.
namespace {

// The segment a-b in its local frame: t = u.(x - a) along, s = n.(x - a)
// across.
struct SegmentFrame {
  Vec2 a;
  Vec2 u;
  Vec2 n;
  double len;
};

// Step: a degenerate segment scores the depth of a inside obstacle o, its
// gradient shared by both ends.
Term DegenerateDepth(const Obstacle& o, Vec2 a) {
  Vec2 nearest;
  int edge = -1;
  const double depth = BoundaryDistance(o, a, &nearest, &edge);
  const Vec2 g = depth > 0 ? (1.0 / depth) * (a - nearest) : Vec2{0.0, 0.0};
  return Term{depth, 0.5 * g, 0.5 * g};
}

// Step: S+ and S- (as -S+ and -S- maxima: value = the largest s, resp. -s,
// over the outer ring inside the slab 0 <= t <= L), from the outer vertices
// in the slab and the outer edges' crossings of the slab lines.
void SidewaysTerms(const Obstacle& o, const SegmentFrame& f, Term* plus, Term* minus) {
  plus->value = minus->value = -kInf;
  auto offer = [](Term* term, double value, Vec2 ga, Vec2 gb) {
    if (value > term->value) *term = Term{value, ga, gb};
  };
  const double len = f.len;
  const std::vector<Vec2>& outer = o.rings_d[0];
  const int n_outer = static_cast<int>(outer.size());
  for (int k = 0; k < n_outer; ++k) {
    const Vec2 r = outer[k] - f.a;
    const double t = Dot(f.u, r), s = Dot(f.n, r);
    if (t >= 0.0 && t <= len) {
      const Vec2 ga = (-(1.0 - t / len)) * f.n;
      const Vec2 gb = (-(t / len)) * f.n;
      offer(plus, s, ga, gb);
      offer(minus, -s, -1.0 * ga, -1.0 * gb);
    }
    const Vec2 r2 = outer[(k + 1) % n_outer] - f.a;
    const double t2 = Dot(f.u, r2), s2 = Dot(f.n, r2);
    for (int end = 0; end < 2; ++end) {
      const double c = end == 0 ? 0.0 : len;
      if (!((t - c) * (t2 - c) < 0.0)) continue;
      const double lambda = (c - t) / (t2 - t);
      const double sc = s + lambda * (s2 - s);
      const double slope = (s2 - s) / (t2 - t);  // ds/dt along the edge
      const double fc = c / len + slope * sc / len;
      Vec2 ga = (fc - 1.0) * f.n;
      Vec2 gb = (-fc) * f.n;
      if (end == 0) {
        ga = ga + slope * f.u;
      } else {
        gb = gb + slope * f.u;
      }
      offer(plus, sc, ga, gb);
      offer(minus, -sc, -1.0 * ga, -1.0 * gb);
    }
  }
}

// Step: where the segment crosses the rings of o (all rings), sorted by t.
void Breakpoints(const Obstacle& o, const SegmentFrame& f, std::vector<Breakpoint>* breaks) {
  breaks->clear();
  for (const BoundaryEdge& e : o.edges) {
    const Vec2 rp = e.p - f.a, rq = e.q - f.a;
    const double tp = Dot(f.u, rp), sp = Dot(f.n, rp);
    const double tq = Dot(f.u, rq), sq = Dot(f.n, rq);
    if (sp == 0.0 && tp > 0.0 && tp < f.len) breaks->push_back({tp, 1, 0.0});
    if ((sp > 0.0 && sq < 0.0) || (sp < 0.0 && sq > 0.0)) {
      const double lambda = sp / (sp - sq);
      const double t = tp + lambda * (tq - tp);
      if (t > 0.0 && t < f.len) breaks->push_back({t, 0, (tq - tp) / (sq - sp)});
    }
  }
  std::sort(breaks->begin(), breaks->end(),
            [](const Breakpoint& x, const Breakpoint& y) { return x.t < y.t; });
}

// t of breakpoint index idx: -1 stands for t = 0, breaks.size() for t = L.
double BreakT(const std::vector<Breakpoint>& breaks, const SegmentFrame& f, int idx) {
  const int num = static_cast<int>(breaks.size());
  return idx < 0 ? 0.0 : (idx >= num ? f.len : breaks[idx].t);
}

// d(t_break)/da, d(t_break)/db of a breakpoint index.
void BreakGradient(const std::vector<Breakpoint>& breaks, const SegmentFrame& f, int idx,
                   Vec2* ga, Vec2* gb) {
  const int num = static_cast<int>(breaks.size());
  if (idx < 0) {  // t = 0, measured from a
    *ga = {0.0, 0.0};
    *gb = {0.0, 0.0};
  } else if (idx >= num) {  // t = L
    *ga = -1.0 * f.u;
    *gb = f.u;
  } else if (breaks[idx].kind == 1) {  // through a fixed vertex
    *ga = -1.0 * f.u;
    *gb = {0.0, 0.0};
  } else {
    const double t = breaks[idx].t, m = breaks[idx].m;
    *ga = (m * (1.0 - t / f.len)) * f.n - f.u;
    *gb = (m * t / f.len) * f.n;
  }
}

// Step: the axial terms Ab (pull b back to where the segment first enters
// obstacle o) and Aa (pull a forward to where it last leaves it);
// inside(x) tells whether x is strictly inside o (exact).
template <typename Inside>
void AxialTerms(const Obstacle& o, const SegmentFrame& f, Inside inside, Term* pull_a,
                Term* pull_b) {
  thread_local std::vector<Breakpoint> breaks;
  Breakpoints(o, f, &breaks);
  const int num_breaks = static_cast<int>(breaks.size());
  int first = -2, last = -2;  // breakpoint index of first entry / last exit
  for (int j = -1; j < num_breaks; ++j) {
    const double t0 = BreakT(breaks, f, j), t1 = BreakT(breaks, f, j + 1);
    if (!(t1 > t0)) continue;
    const Vec2 mid = f.a + (0.5 * (t0 + t1)) * f.u;
    if (inside(mid)) {
      if (first == -2) first = j;
      last = j + 1;
    }
  }
  if (first == -2) {  // Numerically invisible sliver: whole segment.
    first = -1;
    last = num_breaks;
  }
  Vec2 ga, gb;
  BreakGradient(breaks, f, first, &ga, &gb);
  *pull_b = Term{f.len - BreakT(breaks, f, first), -1.0 * f.u - ga, f.u - gb};
  BreakGradient(breaks, f, last, &ga, &gb);
  *pull_a = Term{BreakT(breaks, f, last), ga, gb};
}

}  // namespace

// SightViolation, per blocking obstacle O (exact test), in segment-local
// coordinates t = u.(x - a) along the segment (u = (b - a)/L) and
// s = n.(x - a) across it (n = u rotated +90 degrees):
//
//   S+ = max s over (outer ring of O) ∩ slab{0 <= t <= L}
//   S- = max -s over the same set
//        Shifting the segment sideways by S+ along +n (or S- along -n) makes
//        it a supporting line of the part of O it spans, so it no longer meets
//        O's interior.  The maximum is attained at an outer vertex inside the
//        slab or where an outer edge crosses the slab lines t = 0 or t = L.
//   Ab = L - t_first   (pull b back to where the segment first enters O)
//   Aa = t_last        (pull a forward to where the segment last leaves O)
//
//   violation(O) = min(S+, S-, Aa, Ab).
//
// The sideways terms alone jump when an endpoint slips into an obstacle (the
// segment is then blocked with S± large); the axial terms make the measure go
// to 0 there.  The total is continuous for convex obstacles; for non-convex
// ones it can jump when the segment grazes a reflex part tangentially.  It is
// 0 exactly when SegmentBlocked is false (gated by the exact test).
// Gradients are the analytic derivatives of the active (minimal) term.
// A degenerate segment (|b - a| ~ 0) scores the depth of a inside obstacles.
double ObstacleMap::SightViolation(Vec2 a, Vec2 b, Vec2* grad_a,
                                   Vec2* grad_b) const {
  Vec2 total_ga{0.0, 0.0}, total_gb{0.0, 0.0};
  double total = 0.0;
  const Point_2 pa = ToPoint(a), pb = ToPoint(b);
  const Vec2 d = b - a;
  const double len = Norm(d);
  const int num = size();
  if (num == 0) {
    if (grad_a != nullptr) *grad_a = total_ga;
    if (grad_b != nullptr) *grad_b = total_gb;
    return 0.0;
  }
  const bool degenerate = !(len > 1e-12 * impl_->scale);
  const Vec2 u = degenerate ? Vec2{1.0, 0.0} : (1.0 / len) * d;
  const SegmentFrame frame{a, u, Perp(u), len};

  for (int i = 0; i < num; ++i) {
    const Obstacle& o = impl_->obstacles[i];
    if (!impl_->Blocks(i, pa, pb)) continue;
    if (degenerate) {
      const Term depth = DegenerateDepth(o, a);
      total += depth.value;
      total_ga = total_ga + depth.ga;
      total_gb = total_gb + depth.gb;
      continue;
    }
    Term plus, minus, pull_a, pull_b;
    SidewaysTerms(o, frame, &plus, &minus);
    AxialTerms(
        o, frame, [&](Vec2 x) { return impl_->StrictlyInside(i, ToPoint(x)); }, &pull_a,
        &pull_b);
    Term best = plus;
    if (minus.value < best.value) best = minus;
    if (pull_a.value < best.value) best = pull_a;
    if (pull_b.value < best.value) best = pull_b;
    if (std::isfinite(best.value)) {
      // Blocked (exact test) must never score 0, even after rounding.
      total += std::max(best.value, std::numeric_limits<double>::min());
      total_ga = total_ga + best.ga;
      total_gb = total_gb + best.gb;
    }
  }
  if (grad_a != nullptr) *grad_a = total_ga;
  if (grad_b != nullptr) *grad_b = total_gb;
  return total;
}

}  // namespace geometry
}  // namespace mtmr
