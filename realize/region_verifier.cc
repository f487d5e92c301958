#include "realize/region_verifier.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <utility>

namespace mtmr {
namespace realize_internal {
namespace {

// Everything here is long double, with guards far above its rounding (and
// above the re-check's, which computes in double): a test that cannot be
// decided with the guard counts as "not excluded", so the verifier can only
// fail to prove, never prove wrongly.
using Real = long double;

struct P {
  Real x = 0.0L, y = 0.0L;
};
P Sub(P a, P b) { return {a.x - b.x, a.y - b.y}; }
Real CrossOf(P u, P v) { return u.x * v.y - u.y * v.x; }
P Of(Vec2 v) { return {v.x, v.y}; }

// The sign of orient(a, b, c) = (b - a) x (c - a): +1, -1, or 0 when it
// cannot be told from zero.
int Orientation(P a, P b, P c) {
  const P u = Sub(b, a), v = Sub(c, a);
  const Real value = CrossOf(u, v);
  const Real guard = 1e-15L * (std::fabs(u.x * v.y) + std::fabs(u.y * v.x));
  if (value > guard && value != 0.0L) return 1;
  if (value < -guard && value != 0.0L) return -1;
  return 0;
}

Real PointSegment(P p, P a, P b) {
  const P ab = Sub(b, a), ap = Sub(p, a);
  const Real len2 = ab.x * ab.x + ab.y * ab.y;
  Real t = len2 > 0.0L ? (ap.x * ab.x + ap.y * ab.y) / len2 : 0.0L;
  t = std::clamp(t, 0.0L, 1.0L);
  const Real dx = p.x - (a.x + t * ab.x), dy = p.y - (a.y + t * ab.y);
  return std::sqrt(dx * dx + dy * dy);
}

std::string Describe(const Model& model, int k) {
  const TaskConstraint& c = model.constraints[k];
  return c.task_id + "/" + KindName(c.kind);
}

bool IsRangeKind(Kind k) { return k == Kind::kRange || k == Kind::kRelayRange; }
bool IsSightKind(Kind k) { return k == Kind::kSight || k == Kind::kRelaySight; }

struct Edge {
  P a, b;
  int obstacle = -1;
};

struct Cell {
  Real x0, y0, x1, y1;
};

// The quadtree of one robot's named own constraints.  With `allowed`, a
// cell it accepts needs no constraint broken (the check then shows that every
// point that meets the constraints lies in such cells); with
// `interior_blocks`, a cell inside an obstacle is excluded too (the robot has
// a named sight line, which no point inside an obstacle's interior has).
class EmptyRegionCheck {
 public:
  EmptyRegionCheck(const Model& model, const RegionCertificate& certificate,
                   std::function<bool(const Cell&)> allowed = nullptr,
                   bool interior_blocks = false)
      : m_(model), c_(certificate), allowed_(std::move(allowed)),
        interior_blocks_(interior_blocks) {}

  bool Run(std::string* why, int* cells_out, int max_cells) {
    if (!WellFormed(why)) return false;
    Collect();
    Cell box{-kHuge, -kHuge, kHuge, kHuge};
    if (c_.workspace) {
      box = {ws_lo_.x, ws_lo_.y, ws_hi_.x, ws_hi_.y};
    }
    for (const auto& [centre, range] : disks_) {
      box.x0 = std::max(box.x0, centre.x - range);
      box.y0 = std::max(box.y0, centre.y - range);
      box.x1 = std::min(box.x1, centre.x + range);
      box.y1 = std::min(box.y1, centre.y + range);
    }
    if (!(box.x0 > -kHuge && box.y0 > -kHuge && box.x1 < kHuge && box.y1 < kHuge)) {
      return Say(why, "the named constraints do not bound the robot (no workspace, no range)");
    }
    // A little larger than what the constraints allow: every allowed point
    // lies inside, strictly.
    box = {box.x0 - guard_, box.y0 - guard_, box.x1 + guard_, box.y1 + guard_};
    int cells = 0;
    std::vector<Cell> stack;
    if (box.x0 <= box.x1 && box.y0 <= box.y1) stack.push_back(box);
    const Real smallest = 1e-10L * scale_;
    while (!stack.empty()) {
      const Cell cell = stack.back();
      stack.pop_back();
      ++cells;
      if (Excluded(cell)) continue;
      if (cells >= max_cells || std::max(cell.x1 - cell.x0, cell.y1 - cell.y0) < smallest) {
        if (cells_out != nullptr) *cells_out = cells;
        return Say(why, "a cell near [" + FormatNumber(static_cast<double>(cell.x0)) + ", " +
                            FormatNumber(static_cast<double>(cell.y0)) +
                            "] meets every named constraint as far as " +
                            std::to_string(cells) + " cells show");
      }
      const Real xm = 0.5L * (cell.x0 + cell.x1), ym = 0.5L * (cell.y0 + cell.y1);
      stack.push_back({cell.x0, cell.y0, xm, ym});
      stack.push_back({xm, cell.y0, cell.x1, ym});
      stack.push_back({cell.x0, ym, xm, cell.y1});
      stack.push_back({xm, ym, cell.x1, cell.y1});
    }
    if (cells_out != nullptr) *cells_out = cells;
    if (why != nullptr) {
      *why = "each of " + std::to_string(cells) +
             " cells of a subdivision of the box they allow breaks one of them";
    }
    return true;
  }

 private:
  static constexpr Real kHuge = 1e300L;

  static bool Say(std::string* why, const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  }

  bool WellFormed(std::string* why) const {
    const int n = static_cast<int>(m_.ids.size());
    if (c_.robot < 0 || c_.robot >= n) return Say(why, "no such robot");
    if (c_.workspace && !m_.workspace) return Say(why, "the scenario has no workspace");
    if (c_.clearance && m_.polygons.empty()) return Say(why, "the scenario has no obstacles");
    std::set<int> seen;
    for (int k : c_.constraints) {
      if (k < 0 || k >= static_cast<int>(m_.constraints.size())) {
        return Say(why, "no constraint " + std::to_string(k));
      }
      if (!seen.insert(k).second) return Say(why, "constraint named twice");
      const TaskConstraint& t = m_.constraints[k];
      if (t.robot != c_.robot || t.other.is_robot() ||
          (!IsRangeKind(t.kind) && !IsSightKind(t.kind))) {
        return Say(why, Describe(m_, k) + " is not a range or sight of robot " +
                            m_.ids[c_.robot] + " to a fixed point");
      }
    }
    return true;
  }

  void Collect() {
    const Real tol = m_.feasibility_tolerance;
    const Real r = m_.radius[c_.robot];
    scale_ = std::max<Real>(1.0L, m_.extent);
    auto grow = [&](P p) { scale_ = std::max({scale_, std::fabs(p.x), std::fabs(p.y)}); };
    for (int k : c_.constraints) {
      const TaskConstraint& t = m_.constraints[k];
      grow(Of(t.other.point));
      if (IsRangeKind(t.kind)) {
        grow({t.range, 0.0L});
        disks_.push_back({Of(t.other.point), t.range + tol});
      } else {
        sights_.push_back(Of(t.other.point));
      }
    }
    for (size_t o = 0; o < m_.polygons.size(); ++o) {
      const geometry::PolygonWithHoles& polygon = m_.polygons[o];
      std::vector<const geometry::Ring*> rings = {&polygon.outer};
      for (const geometry::Ring& h : polygon.holes) rings.push_back(&h);
      for (const geometry::Ring* ring : rings) {
        for (size_t i = 0; i < ring->size(); ++i) {
          const P a = Of((*ring)[i]), b = Of((*ring)[(i + 1) % ring->size()]);
          grow(a);
          edges_.push_back({a, b, static_cast<int>(o)});
        }
      }
    }
    if (c_.workspace) {
      grow(Of(m_.workspace->min));
      grow(Of(m_.workspace->max));
    }
    // The re-check computes in double (relative error ~1e-16 of these
    // magnitudes); 1e-11 of the scale is far above it.
    guard_ = 1e-11L * scale_;
    if (c_.workspace) {
      const Real shrink = r - tol;
      ws_lo_ = {m_.workspace->min.x + shrink, m_.workspace->min.y + shrink};
      ws_hi_ = {m_.workspace->max.x - shrink, m_.workspace->max.y - shrink};
    }
    rho_ = r - tol;
  }

  bool Excluded(const Cell& c) const {
    // Workspace: the whole cell beyond a shrunk side.
    if (c_.workspace && (c.x1 < ws_lo_.x - guard_ || c.x0 > ws_hi_.x + guard_ ||
                         c.y1 < ws_lo_.y - guard_ || c.y0 > ws_hi_.y + guard_)) {
      return true;
    }
    // Range: the nearest point of the cell too far from the centre.
    for (const auto& [centre, range] : disks_) {
      const Real dx = std::max({c.x0 - centre.x, 0.0L, centre.x - c.x1});
      const Real dy = std::max({c.y0 - centre.y, 0.0L, centre.y - c.y1});
      const Real reach = range + guard_;
      if (dx * dx + dy * dy > reach * reach) return true;
    }
    if (allowed_ && allowed_(c)) return true;
    const P mid{0.5L * (c.x0 + c.x1), 0.5L * (c.y0 + c.y1)};
    const Real half = 0.5L * std::hypot(c.x1 - c.x0, c.y1 - c.y0);
    // Clearance: the signed distance is at most the distance to the nearest
    // boundary, which is 1-Lipschitz; inside an obstacle it is negative.
    if ((c_.clearance && rho_ > guard_) || interior_blocks_) {
      const Real boundary = BoundaryDistance(mid);
      if (c_.clearance && rho_ > guard_ && boundary + half < rho_ - guard_) return true;
      if (boundary > half + guard_ && InsideObstacle(mid)) return true;
    }
    for (const P& q : sights_) {
      if (SightBlockedByEdge(c, q) || SightBlockedByDisk(c, mid, q)) return true;
    }
    return false;
  }

  Real BoundaryDistance(P p) const {
    Real best = kHuge;
    for (const Edge& e : edges_) best = std::min(best, PointSegment(p, e.a, e.b));
    return best;
  }

  // Crossing parity per obstacle (holes included); reliable when p is
  // farther than the guard from every boundary.
  bool InsideObstacle(P p) const {
    std::vector<int> parity(m_.polygons.size(), 0);
    for (const Edge& e : edges_) {
      if ((e.a.y > p.y) == (e.b.y > p.y)) continue;
      const Real x = e.a.x + (p.y - e.a.y) * (e.b.x - e.a.x) / (e.b.y - e.a.y);
      if (x > p.x) parity[e.obstacle] ^= 1;
    }
    return std::find(parity.begin(), parity.end(), 1) != parity.end();
  }

  // Every segment from q to the cell crosses one obstacle edge in its
  // relative interior, transversally: q strictly on one side of the edge's
  // line, the cell strictly on the other and strictly inside the wedge at q
  // spanned by the edge.  Near an edge's interior point the obstacle's
  // material lies on one side, so such a segment meets its interior.
  bool SightBlockedByEdge(const Cell& c, P q) const {
    const P corners[4] = {{c.x0, c.y0}, {c.x1, c.y0}, {c.x1, c.y1}, {c.x0, c.y1}};
    for (const Edge& e : edges_) {
      const int s = Orientation(e.a, e.b, q);
      if (s == 0) continue;
      bool all = true;
      for (const P& p : corners) {
        if (Orientation(e.a, e.b, p) != -s || Orientation(q, e.a, p) != s ||
            Orientation(q, e.b, p) != -s) {
          all = false;
          break;
        }
      }
      if (all) return true;
    }
    return false;
  }

  // A disk D strictly inside an obstacle on the segment from q to the cell's
  // middle: the points p whose segment to q meets D form a convex set
  // ({q + mu (d - q): d in D, mu >= 1}, or the plane when q is in D), so
  // when it holds the cell's four corners it holds the cell.
  bool SightBlockedByDisk(const Cell& c, P mid, P q) const {
    const P dir = Sub(mid, q);
    if (!(std::fabs(dir.x) + std::fabs(dir.y) > guard_)) return false;
    std::vector<Real> ts = {0.0L, 1.0L};
    for (const Edge& e : edges_) {
      const P be = Sub(e.b, e.a), aq = Sub(e.a, q);
      const Real denom = CrossOf(dir, be);
      if (denom == 0.0L) continue;
      const Real t = CrossOf(aq, be) / denom, s = CrossOf(aq, dir) / denom;
      if (t > 0.0L && t < 1.0L && s >= -1e-9L && s <= 1.0L + 1e-9L) ts.push_back(t);
    }
    std::sort(ts.begin(), ts.end());
    Real best = 0.0L;
    P centre;
    for (size_t k = 0; k + 1 < ts.size(); ++k) {
      if (!(ts[k + 1] > ts[k])) continue;
      const Real t = 0.5L * (ts[k] + ts[k + 1]);
      const P z{q.x + t * dir.x, q.y + t * dir.y};
      const Real d = BoundaryDistance(z);
      if (d > best && d > 2.0L * guard_ && InsideObstacle(z)) {
        best = d;
        centre = z;
      }
    }
    if (best == 0.0L) return false;
    const P corners[4] = {{c.x0, c.y0}, {c.x1, c.y0}, {c.x1, c.y1}, {c.x0, c.y1}};
    for (const P& p : corners) {
      if (!(PointSegment(centre, q, p) < best - guard_)) return false;
    }
    return true;
  }

  const Model& m_;
  const RegionCertificate& c_;
  std::function<bool(const Cell&)> allowed_;
  bool interior_blocks_ = false;
  std::vector<std::pair<P, Real>> disks_;  // centre, range + tolerance
  std::vector<P> sights_;
  std::vector<Edge> edges_;
  P ws_lo_, ws_hi_;
  Real rho_ = 0.0L;
  Real scale_ = 1.0L;
  Real guard_ = 0.0L;
};

// The largest smallest distance of n points in a unit disk, n = 2..7.
Real SpreadInUnitDisk(int n) {
  switch (n) {
    case 2: return 2.0L;
    case 3: return std::sqrt(3.0L);
    case 4: return std::sqrt(2.0L);
    case 5: return 2.0L * std::sin(3.14159265358979323846L / 5.0L);
    case 6:
    case 7: return 1.0L;
    default: return -1.0L;  // Not tabulated.
  }
}

// Distance between segments a-b and c-d; 0 when they may meet (an
// orientation of their crossing test within the guard counts as meeting).
Real SegmentSegment(P a, P b, P c, P d) {
  const int o1 = Orientation(a, b, c), o2 = Orientation(a, b, d);
  const int o3 = Orientation(c, d, a), o4 = Orientation(c, d, b);
  const bool apart = (o1 != 0 && o1 == o2) || (o3 != 0 && o3 == o4);
  if (!apart) return 0.0L;
  return std::min({PointSegment(a, c, d), PointSegment(b, c, d), PointSegment(c, a, b),
                   PointSegment(d, a, b)});
}

// Crossing parity with obstacle `o`'s rings (holes included); reliable when p
// is farther than the guard from its boundary.
bool InsidePolygon(const geometry::PolygonWithHoles& polygon, P p) {
  int parity = 0;
  std::vector<const geometry::Ring*> rings = {&polygon.outer};
  for (const geometry::Ring& h : polygon.holes) rings.push_back(&h);
  for (const geometry::Ring* ring : rings) {
    for (size_t i = 0; i < ring->size(); ++i) {
      const P a = Of((*ring)[i]), b = Of((*ring)[(i + 1) % ring->size()]);
      if ((a.y > p.y) == (b.y > p.y)) continue;
      const Real x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (x > p.x) parity ^= 1;
    }
  }
  return parity == 1;
}

Real PolygonDistance(const geometry::PolygonWithHoles& polygon, P a, P b) {
  Real best = 1e300L;
  std::vector<const geometry::Ring*> rings = {&polygon.outer};
  for (const geometry::Ring& h : polygon.holes) rings.push_back(&h);
  for (const geometry::Ring* ring : rings) {
    for (size_t i = 0; i < ring->size(); ++i) {
      best = std::min(best, SegmentSegment(a, b, Of((*ring)[i]), Of((*ring)[(i + 1) % ring->size()])));
    }
  }
  return best;
}

// The scale of the model's coordinates (as EmptyRegionCheck's): lengths,
// fixed points, obstacle vertices and the workspace.
Real SceneScale(const Model& m) {
  Real scale = std::max<Real>(1.0L, m.extent);
  auto grow = [&](Vec2 p) {
    scale = std::max({scale, std::fabs(static_cast<Real>(p.x)), std::fabs(static_cast<Real>(p.y))});
  };
  for (const TaskConstraint& c : m.constraints) {
    if (!c.other.is_robot()) grow(c.other.point);
    scale = std::max<Real>(scale, std::fabs(c.range));
  }
  for (const geometry::PolygonWithHoles& polygon : m.polygons) {
    for (const Vec2& v : polygon.outer) grow(v);
    for (const geometry::Ring& h : polygon.holes) {
      for (const Vec2& v : h) grow(v);
    }
  }
  if (m.workspace) {
    grow(m.workspace->min);
    grow(m.workspace->max);
  }
  return scale;
}

// The barrier of a SeparationCertificate and the sides it makes.
class BarrierSides {
 public:
  BarrierSides(const Model& m, const SeparationCertificate& c) : m_(m), c_(c) {
    guard_ = 1e-11L * SceneScale(m);
    for (const Vec2& v : c.points) {
      guard_ = std::max(guard_, 1e-11L * std::max(std::fabs(static_cast<Real>(v.x)),
                                                   std::fabs(static_cast<Real>(v.y))));
    }
    const int n = static_cast<int>(c.points.size());
    const int segments = c.closed ? n : n - 1;
    for (int k = 0; k < segments; ++k) {
      segments_.push_back({Of(c.points[k]), Of(c.points[(k + 1) % n])});
    }
    if (m.workspace) {
      const Real grow = static_cast<Real>(m.feasibility_tolerance) + guard_;
      lo_ = {m.workspace->min.x - grow, m.workspace->min.y - grow};
      hi_ = {m.workspace->max.x + grow, m.workspace->max.y + grow};
    }
  }

  // The barrier: its segments (clipped to the grown workspace and a guard
  // more, when open) inside their obstacles' open interiors; an open one's
  // ends outside.
  bool Check(std::string* why) const {
    const int n = static_cast<int>(c_.points.size());
    if (n < (c_.closed ? 3 : 2)) return Say(why, "the barrier has too few points");
    if (c_.obstacles.size() != segments_.size()) return Say(why, "one obstacle per barrier segment");
    if (!c_.closed) {
      if (!m_.workspace) return Say(why, "an open barrier needs a workspace");
      if (InGrown(Of(c_.points.front()), guard_) || InGrown(Of(c_.points.back()), guard_)) {
        return Say(why, "an open barrier's ends must be outside the workspace");
      }
    }
    for (size_t k = 0; k < segments_.size(); ++k) {
      const int o = c_.obstacles[k];
      if (o < 0 || o >= static_cast<int>(m_.polygons.size())) return Say(why, "no such obstacle");
      P a = segments_[k].first, b = segments_[k].second;
      if (!c_.closed && !Clip(&a, &b)) continue;  // Wholly outside.
      const P mid{0.5L * (a.x + b.x), 0.5L * (a.y + b.y)};
      if (!(PolygonDistance(m_.polygons[o], a, b) > guard_) ||
          !InsidePolygon(m_.polygons[o], mid)) {
        return Say(why, "barrier segment " + std::to_string(k) + " is not inside obstacle " +
                            m_.obstacle_ids[o]);
      }
    }
    if (!c_.closed && !InGrown(Of(c_.reference), 0.0L)) {
      return Say(why, "the reference point is outside the workspace");
    }
    return true;
  }

  // The side of p: 0 (the reference's), 1, or -1 when undecided (an
  // orientation within the guard).
  int Side(P p) const {
    const P z = Of(c_.reference);
    int parity = 0;
    for (const auto& [a, b] : segments_) {
      const int o1 = Orientation(p, z, a), o2 = Orientation(p, z, b);
      if (o1 != 0 && o1 == o2) continue;
      const int o3 = Orientation(a, b, p), o4 = Orientation(a, b, z);
      if (o3 != 0 && o3 == o4) continue;
      if (o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0) return -1;
      parity ^= 1;
    }
    return parity;
  }

  // Every point of the cell is on side `side`: the cell is in the grown
  // workspace (open barrier), farther than its half-diagonal from the
  // barrier, and its centre's side is `side`.
  bool CellOnSide(const Cell& c, int side) const {
    if (!c_.closed && !(c.x0 >= lo_.x && c.y0 >= lo_.y && c.x1 <= hi_.x && c.y1 <= hi_.y)) {
      return false;
    }
    const P mid{0.5L * (c.x0 + c.x1), 0.5L * (c.y0 + c.y1)};
    const Real half = 0.5L * std::hypot(c.x1 - c.x0, c.y1 - c.y0);
    for (const auto& [a, b] : segments_) {
      if (!(PointSegment(mid, a, b) > half + guard_)) return false;
    }
    return Side(mid) == side;
  }

  bool InGrown(P p, Real margin) const {
    return p.x >= lo_.x - margin && p.y >= lo_.y - margin && p.x <= hi_.x + margin &&
           p.y <= hi_.y + margin;
  }

 private:
  static bool Say(std::string* why, const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  }

  // Liang-Barsky against the grown workspace and a guard more; false when
  // nothing is left.
  bool Clip(P* a, P* b) const {
    const P d = Sub(*b, *a);
    Real t0 = 0.0L, t1 = 1.0L;
    const Real lo[2] = {lo_.x - guard_, lo_.y - guard_}, hi[2] = {hi_.x + guard_, hi_.y + guard_};
    const Real start[2] = {a->x, a->y}, dir[2] = {d.x, d.y};
    for (int axis = 0; axis < 2; ++axis) {
      if (dir[axis] == 0.0L) {
        if (start[axis] < lo[axis] || start[axis] > hi[axis]) return false;
        continue;
      }
      Real ta = (lo[axis] - start[axis]) / dir[axis], tb = (hi[axis] - start[axis]) / dir[axis];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t0 > t1) return false;
    const P from = *a;
    *a = {from.x + t0 * d.x, from.y + t0 * d.y};
    *b = {from.x + t1 * d.x, from.y + t1 * d.y};
    return true;
  }

  const Model& m_;
  const SeparationCertificate& c_;
  std::vector<std::pair<P, P>> segments_;
  P lo_, hi_;
  Real guard_ = 0.0L;
};

}  // namespace

bool VerifySightSeparation(const Model& model, const SeparationCertificate& certificate,
                           std::string* why, int max_cells) {
  auto say = [&](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  const int robots = static_cast<int>(model.ids.size());
  const int count = static_cast<int>(model.constraints.size());
  const SeparationCertificate& c = certificate;
  for (const SeparationCertificate::Forcing* f : {&c.first, &c.second}) {
    if (f->robot < 0 || f->robot >= robots) return say("no such robot");
    if (f->side != 0 && f->side != 1) return say("a side is 0 or 1");
  }
  if (c.first.side == c.second.side) return say("both robots are forced to the same side");
  // The chain: sight lines between robots from the first robot to the second.
  std::set<int> sighted;  // Robots with a named sight line.
  int at = c.first.robot;
  std::set<int> seen;
  for (int k : c.chain) {
    if (k < 0 || k >= count || !seen.insert(k).second) return say("bad chain constraint");
    const TaskConstraint& t = model.constraints[k];
    if (!IsSightKind(t.kind) || !t.other.is_robot()) {
      return say(Describe(model, k) + " is not a sight line between robots");
    }
    if (t.robot != at && t.other.robot != at) return say("the chain is broken at " + Describe(model, k));
    sighted.insert(t.robot);
    sighted.insert(t.other.robot);
    at = t.robot == at ? t.other.robot : t.robot;
  }
  if (at != c.second.robot) return say("the chain does not end at the second robot");
  const BarrierSides sides(model, c);
  if (!sides.Check(why)) return false;
  for (const SeparationCertificate::Forcing* f : {&c.first, &c.second}) {
    if (f->sight < 0) continue;
    if (f->sight >= count) return say("no such constraint");
    const TaskConstraint& t = model.constraints[f->sight];
    if (!IsSightKind(t.kind) || t.robot != f->robot || t.other.is_robot()) {
      return say(Describe(model, f->sight) + " is not a sight line of " + model.ids[f->robot] +
                 " to a fixed point");
    }
    if (!c.closed && !sides.InGrown(Of(t.other.point), 0.0L)) {
      return say(t.other.id + " is outside the workspace");
    }
    if (sides.Side(Of(t.other.point)) != f->side) {
      return say(t.other.id + " is not on the side claimed for " + model.ids[f->robot]);
    }
    sighted.insert(f->robot);
  }
  for (const SeparationCertificate::Forcing* f : {&c.first, &c.second}) {
    if (f->sight >= 0) continue;
    if (f->region.robot != f->robot) return say("the region forcing names another robot");
    if (!c.closed && !f->region.workspace) return say("a region forcing needs the workspace");
    const int side = f->side;
    std::string inner;
    int cells = 0;
    EmptyRegionCheck check(
        model, f->region, [&](const Cell& cell) { return sides.CellOnSide(cell, side); },
        sighted.count(f->robot) > 0);
    if (!check.Run(&inner, &cells, max_cells)) {
      return say(model.ids[f->robot] + " is not kept on its side: " + inner);
    }
  }
  if (why != nullptr) {
    *why = "verified: the barrier's " + std::to_string(c.points.size()) +
           " points make segments inside the obstacles' interiors" +
           (c.closed ? std::string() : ", its ends outside the workspace") +
           ", and each side is shown";
  }
  return true;
}

bool VerifyRegionPacking(const Model& model, const RegionPackingCertificate& certificate,
                         std::string* why, int max_cells) {
  auto say = [&](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  const std::vector<Vec2>& ring = certificate.region;
  const int v = static_cast<int>(ring.size());
  const int n = static_cast<int>(certificate.robots.size());
  const int robots = static_cast<int>(model.ids.size());
  if (v < 3) return say("the region has fewer than three vertices");
  if (n < 2) return say("fewer than two robots");
  for (int i = 0; i < v; ++i) {
    if (Orientation(Of(ring[i]), Of(ring[(i + 1) % v]), Of(ring[(i + 2) % v])) != 1) {
      return say("the region is not strictly convex and counter-clockwise");
    }
  }
  std::set<int> members;
  for (const RegionCertificate& r : certificate.robots) {
    if (r.robot < 0 || r.robot >= robots || !members.insert(r.robot).second) {
      return say("bad robot list");
    }
  }
  auto inside = [&](const Cell& c) {
    const P corners[4] = {{c.x0, c.y0}, {c.x1, c.y0}, {c.x1, c.y1}, {c.x0, c.y1}};
    for (int i = 0; i < v; ++i) {
      for (const P& p : corners) {
        if (Orientation(Of(ring[i]), Of(ring[(i + 1) % v]), p) != 1) return false;
      }
    }
    return true;
  };
  for (const RegionCertificate& r : certificate.robots) {
    std::string inner;
    if (!EmptyRegionCheck(model, r, inside).Run(&inner, nullptr, max_cells)) {
      return say(model.ids[r.robot] + " is not kept in the region: " + inner);
    }
  }
  const Real tol = model.feasibility_tolerance;
  Real d = 1e300L;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      d = std::min<Real>(d, static_cast<Real>(model.radius[certificate.robots[a].robot]) +
                                model.radius[certificate.robots[b].robot] - tol);
    }
  }
  if (!(d > 0.0L)) return say("the robots need no separation");
  Real area = 0.0L, perimeter = 0.0L;
  for (int i = 0; i < v; ++i) {
    const P a = Of(ring[i]), b = Of(ring[(i + 1) % v]);
    area += 0.5L * CrossOf(a, b);
    perimeter += std::hypot(b.x - a.x, b.y - a.y);
  }
  const Real pi = 3.14159265358979323846L;
  const Real disks = n * pi * d * d / 4.0L;
  const Real room = area + perimeter * d / 2.0L + pi * d * d / 4.0L;
  if (!(disks > room * (1.0L + 1e-9L))) return say("they may fit");
  if (why != nullptr) {
    *why = std::to_string(n) + " disks of radius " + FormatNumber(static_cast<double>(d / 2)) +
           " around them (total area " + FormatNumber(static_cast<double>(disks)) +
           ") do not fit in the polygon grown by that radius (area " +
           FormatNumber(static_cast<double>(area)) + " + perimeter " +
           FormatNumber(static_cast<double>(perimeter)) + " x radius + pi radius^2 = " +
           FormatNumber(static_cast<double>(room)) + ")";
  }
  return true;
}

bool VerifyEmptyRegion(const Model& model, const RegionCertificate& certificate,
                       std::string* why, int* cells, int max_cells) {
  return EmptyRegionCheck(model, certificate).Run(why, cells, max_cells);
}

bool VerifyPacking(const Model& model, const PackingCertificate& certificate,
                   std::string* why) {
  auto say = [&](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  const int n = static_cast<int>(certificate.robots.size());
  const int robots = static_cast<int>(model.ids.size());
  if (n < 2) return say("fewer than two robots");
  std::set<int> members;
  for (int i : certificate.robots) {
    if (i < 0 || i >= robots || !members.insert(i).second) return say("bad robot list");
  }
  const Real tol = model.feasibility_tolerance;
  std::vector<Real> reach(robots, -1.0L);  // Smallest named range per robot.
  for (int k : certificate.constraints) {
    if (k < 0 || k >= static_cast<int>(model.constraints.size())) return say("bad constraint");
    const TaskConstraint& c = model.constraints[k];
    if (!IsRangeKind(c.kind) || c.other.is_robot() || !members.count(c.robot) ||
        !(c.other.point == certificate.centre)) {
      return say(Describe(model, k) + " is not a range of a member to the centre");
    }
    if (reach[c.robot] < 0.0L || c.range < reach[c.robot]) reach[c.robot] = c.range;
  }
  Real big_r = 0.0L;
  for (int i : certificate.robots) {
    if (reach[i] < 0.0L) return say("robot " + model.ids[i] + " has no named range");
    big_r = std::max(big_r, reach[i] + tol);
  }
  Real d = 1e300L;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      d = std::min<Real>(d, static_cast<Real>(model.radius[certificate.robots[a]]) +
                                model.radius[certificate.robots[b]] - tol);
    }
  }
  if (!(d > 0.0L)) return say("the robots need no separation");
  const Real guard = 1e-9L;
  const Real spread = SpreadInUnitDisk(n);
  const bool table = spread > 0.0L && d > spread * big_r * (1.0L + guard);
  const Real half = 0.5L * d;
  const bool area = n * half * half > (big_r + half) * (big_r + half) * (1.0L + guard);
  if (!table && !area) return say("they may fit");
  if (why != nullptr) {
    *why = std::to_string(n) + " robots pairwise " + FormatNumber(static_cast<double>(d)) +
           " apart do not fit within " + FormatNumber(static_cast<double>(big_r)) +
           " of one point (" +
           (table ? "at most " + FormatNumber(static_cast<double>(spread)) +
                        " x the radius for " + std::to_string(n) + " points"
                  : std::string("area bound")) +
           ")";
  }
  return true;
}

std::vector<std::string> CertificateConstraintNames(const Model& model,
                                                    const RegionCertificate& certificate) {
  std::vector<std::string> names;
  for (int k : certificate.constraints) names.push_back(Describe(model, k));
  const std::string robot = model.ids[certificate.robot];
  if (certificate.clearance) names.push_back(robot + "/clearance");
  if (certificate.workspace) names.push_back(robot + "/workspace");
  return names;
}

namespace {
void AddOnce(std::vector<std::string>* names, const std::string& name) {
  if (std::find(names->begin(), names->end(), name) == names->end()) names->push_back(name);
}
}  // namespace

std::vector<std::string> CertificateConstraintNames(const Model& model,
                                                    const SeparationCertificate& certificate) {
  std::vector<std::string> names;
  auto forcing = [&](const SeparationCertificate::Forcing& f) {
    if (f.sight >= 0) {
      AddOnce(&names, Describe(model, f.sight));
    } else {
      for (const std::string& n : CertificateConstraintNames(model, f.region)) AddOnce(&names, n);
    }
  };
  forcing(certificate.first);
  for (int k : certificate.chain) AddOnce(&names, Describe(model, k));
  forcing(certificate.second);
  if (!certificate.closed) {
    AddOnce(&names, model.ids[certificate.first.robot] + "/workspace");
    for (int k : certificate.chain) {
      AddOnce(&names, model.ids[model.constraints[k].robot] + "/workspace");
      AddOnce(&names, model.ids[model.constraints[k].other.robot] + "/workspace");
    }
    AddOnce(&names, model.ids[certificate.second.robot] + "/workspace");
  }
  return names;
}

std::vector<std::string> CertificateConstraintNames(const Model& model,
                                                    const RegionPackingCertificate& certificate) {
  std::vector<std::string> names;
  for (const RegionCertificate& r : certificate.robots) {
    for (const std::string& n : CertificateConstraintNames(model, r)) AddOnce(&names, n);
  }
  for (const RegionCertificate& r : certificate.robots) {
    AddOnce(&names, model.ids[r.robot] + "/separation");
  }
  return names;
}

std::vector<std::string> CertificateConstraintNames(const Model& model,
                                                    const PackingCertificate& certificate) {
  std::vector<std::string> names;
  for (int k : certificate.constraints) names.push_back(Describe(model, k));
  for (int i : certificate.robots) names.push_back(model.ids[i] + "/separation");
  return names;
}

}  // namespace realize_internal
}  // namespace mtmr
