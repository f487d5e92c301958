// Tests of geometry/: polygon validation, signed distance, exact segment
// blocking, the sight-violation measure, visibility regions and seeds.
#include "geometry/geometry.h"

#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace mtmr {
namespace geometry {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Ring Box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

PolygonWithHoles SolidBox(double x0, double y0, double x1, double y1) {
  return {Box(x0, y0, x1, y1), {}};
}

PolygonWithHoles Square4() { return {Box(0, 0, 4, 4), {}}; }

// L-shape with a reflex vertex at (2, 2); the notch is [2,4] x [2,4].
PolygonWithHoles LShape() {
  return {{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}, {}};
}

// [0,10]^2 with the hole [3,7]^2 (free space).
PolygonWithHoles Frame() { return {Box(0, 0, 10, 10), {Box(3, 3, 7, 7)}}; }

double SignedArea(const Ring& ring) {
  double area = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const Vec2 p = ring[i], q = ring[(i + 1) % ring.size()];
    area += p.x * q.y - q.x * p.y;
  }
  return 0.5 * area;
}

// Even-odd point-in-polygon, adequate for points well away from the boundary.
bool InsideRing(const Ring& ring, Vec2 p) {
  bool inside = false;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) &&
        p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

double DistanceToRing(const Ring& ring, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < ring.size(); ++i) {
    const Vec2 a = ring[i], d = ring[(i + 1) % ring.size()] - a;
    double t = Dot(p - a, d) / Dot(d, d);
    t = std::fmin(1.0, std::fmax(0.0, t));
    best = std::fmin(best, Norm(p - (a + t * d)));
  }
  return best;
}

// ---------------------------------------------------------------- Validate

TEST(ValidatePolygon, AcceptsSquareInEitherOrientation) {
  PolygonProblem problem;
  EXPECT_TRUE(ValidatePolygon(Square4(), &problem)) << problem.message;
  PolygonWithHoles cw{{{0, 0}, {0, 4}, {4, 4}, {4, 0}}, {}};
  EXPECT_TRUE(ValidatePolygon(cw, &problem)) << problem.message;
}

TEST(ValidatePolygon, AcceptsSquareWithHole) {
  PolygonProblem problem;
  EXPECT_TRUE(ValidatePolygon(Frame(), &problem)) << problem.message;
}

TEST(ValidatePolygon, AcceptsNonConvexPolygon) {
  PolygonProblem problem;
  EXPECT_TRUE(ValidatePolygon(LShape(), &problem)) << problem.message;
}

TEST(ValidatePolygon, RejectsBowTie) {
  PolygonProblem problem;
  PolygonWithHoles bow_tie{{{0, 0}, {4, 4}, {4, 0}, {0, 4}}, {}};
  EXPECT_FALSE(ValidatePolygon(bow_tie, &problem));
  EXPECT_EQ(problem.ring, -1);
  EXPECT_NE(problem.message.find("not simple"), std::string::npos)
      << problem.message;
}

TEST(ValidatePolygon, RejectsFewerThanThreeVertices) {
  PolygonProblem problem;
  PolygonWithHoles two{{{0, 0}, {1, 1}}, {}};
  EXPECT_FALSE(ValidatePolygon(two, &problem));
  EXPECT_EQ(problem.ring, -1);
  EXPECT_NE(problem.message.find("at least 3"), std::string::npos);
  PolygonWithHoles bad_hole{Box(0, 0, 10, 10), {{{1, 1}, {2, 2}}}};
  EXPECT_FALSE(ValidatePolygon(bad_hole, &problem));
  EXPECT_EQ(problem.ring, 0);
}

TEST(ValidatePolygon, RejectsNanCoordinate) {
  PolygonProblem problem;
  PolygonWithHoles nan_polygon{{{0, 0}, {4, 0}, {kNaN, 4}, {0, 4}}, {}};
  EXPECT_FALSE(ValidatePolygon(nan_polygon, &problem));
  EXPECT_EQ(problem.ring, -1);
  EXPECT_EQ(problem.vertex, 2);
  EXPECT_NE(problem.message.find("non-finite"), std::string::npos);
  PolygonWithHoles inf_polygon{
      {{0, 0}, {std::numeric_limits<double>::infinity(), 0}, {0, 4}}, {}};
  EXPECT_FALSE(ValidatePolygon(inf_polygon, &problem));
}

TEST(ValidatePolygon, RejectsZeroAreaPolygon) {
  PolygonProblem problem;
  PolygonWithHoles flat{{{0, 0}, {1, 0}, {2, 0}, {3, 0}}, {}};
  EXPECT_FALSE(ValidatePolygon(flat, &problem));
  EXPECT_NE(problem.message.find("zero area"), std::string::npos)
      << problem.message;
}

TEST(ValidatePolygon, RejectsRepeatedVertexAndFoldBack) {
  PolygonProblem problem;
  PolygonWithHoles repeated{{{0, 0}, {4, 0}, {4, 0}, {0, 4}}, {}};
  EXPECT_FALSE(ValidatePolygon(repeated, &problem));
  EXPECT_NE(problem.message.find("coincide"), std::string::npos);
  // Edge (2,0)->(4,0) is followed by (4,0)->(3,0): a spike folding back.
  PolygonWithHoles spike{{{0, 0}, {4, 0}, {3, 0}, {2, 3}}, {}};
  EXPECT_FALSE(ValidatePolygon(spike, &problem));
}

TEST(ValidatePolygon, RejectsHoleOutside) {
  PolygonProblem problem;
  PolygonWithHoles polygon{Box(0, 0, 10, 10), {Box(12, 1, 14, 3)}};
  EXPECT_FALSE(ValidatePolygon(polygon, &problem));
  EXPECT_EQ(problem.ring, 0);
  EXPECT_EQ(problem.vertex, 0);
  EXPECT_NE(problem.message.find("hole 0 is not inside the outer boundary"),
            std::string::npos)
      << problem.message;
  EXPECT_NE(problem.message.find("lies outside"), std::string::npos);
}

TEST(ValidatePolygon, RejectsHoleTouchingOrCrossingOuterBoundary) {
  PolygonProblem problem;
  PolygonWithHoles touching{Box(0, 0, 10, 10), {Box(0, 2, 3, 4)}};
  EXPECT_FALSE(ValidatePolygon(touching, &problem));
  EXPECT_NE(problem.message.find("on the outer boundary"), std::string::npos)
      << problem.message;
  // All hole vertices inside, but an edge leaves through the notch.
  PolygonWithHoles crossing{LShape().outer, {{{1, 3}, {3, 1}, {3, 1.5}, {1.5, 3}}}};
  EXPECT_FALSE(ValidatePolygon(crossing, &problem));
  EXPECT_EQ(problem.ring, 0);
}

TEST(ValidatePolygon, RejectsOverlappingOrNestedHoles) {
  PolygonProblem problem;
  PolygonWithHoles overlapping{Box(0, 0, 10, 10),
                               {Box(1, 1, 5, 5), Box(4, 4, 8, 8)}};
  EXPECT_FALSE(ValidatePolygon(overlapping, &problem));
  EXPECT_NE(problem.message.find("overlap"), std::string::npos);
  PolygonWithHoles nested{Box(0, 0, 10, 10), {Box(1, 1, 8, 8), Box(2, 2, 3, 3)}};
  EXPECT_FALSE(ValidatePolygon(nested, &problem));
  EXPECT_EQ(problem.ring, 1);
  PolygonWithHoles disjoint{Box(0, 0, 10, 10), {Box(1, 1, 3, 3), Box(4, 4, 8, 8)}};
  EXPECT_TRUE(ValidatePolygon(disjoint, &problem)) << problem.message;
}

// ---------------------------------------------------------- Signed distance

TEST(ObstacleMap, HeaderExampleHolds) {
  ObstacleMap map({Square4()});
  EXPECT_EQ(map.size(), 1);
  EXPECT_TRUE(map.SegmentBlocked({-1, 2}, {5, 2}, nullptr));
  Vec2 grad;
  int which = -2;
  EXPECT_DOUBLE_EQ(map.SignedDistance({6, 2}, &grad, &which), 2.0);
  EXPECT_DOUBLE_EQ(grad.x, 1.0);
  EXPECT_DOUBLE_EQ(grad.y, 0.0);
  EXPECT_EQ(which, 0);
}

TEST(ObstacleMap, EmptyMapHasInfiniteDistanceAndBlocksNothing) {
  ObstacleMap map({});
  EXPECT_TRUE(map.empty());
  int which = 7;
  EXPECT_EQ(map.SignedDistance({1, 2}, nullptr, &which),
            std::numeric_limits<double>::infinity());
  EXPECT_EQ(which, -1);
  EXPECT_FALSE(map.SegmentBlocked({0, 0}, {1, 1}, nullptr));
  Vec2 ga{1, 1}, gb{1, 1};
  EXPECT_EQ(map.SightViolation({0, 0}, {1, 1}, &ga, &gb), 0.0);
  EXPECT_EQ(ga, (Vec2{0, 0}));
}

TEST(ObstacleMap, SignedDistanceIsNegativeInsideWithOutwardGradient) {
  ObstacleMap map({Square4()});
  Vec2 grad;
  EXPECT_DOUBLE_EQ(map.SignedDistance({1, 2}, &grad, nullptr), -1.0);
  EXPECT_DOUBLE_EQ(grad.x, -1.0);  // towards the nearest boundary x = 0
  EXPECT_DOUBLE_EQ(grad.y, 0.0);
  // Outside a corner: distance to the corner, gradient along the diagonal.
  EXPECT_NEAR(map.SignedDistance({5, 5}, &grad, nullptr), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(grad.x, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(grad.y, std::sqrt(0.5), 1e-12);
  // On the boundary: zero, gradient is the outward edge normal.
  EXPECT_EQ(map.SignedDistance({4, 1}, &grad, nullptr), 0.0);
  EXPECT_DOUBLE_EQ(grad.x, 1.0);
}

TEST(ObstacleMap, SignedDistancePicksNearestObstacle) {
  ObstacleMap map({SolidBox(0, 0, 1, 1), SolidBox(5, 0, 6, 1)});
  int which = -1;
  EXPECT_DOUBLE_EQ(map.SignedDistance({4, 0.5}, nullptr, &which), 1.0);
  EXPECT_EQ(which, 1);
  EXPECT_DOUBLE_EQ(map.SignedDistance({0.5, 0.5}, nullptr, &which), -0.5);
  EXPECT_EQ(which, 0);
}

TEST(ObstacleMap, HolesAreFreeSpaceForSignedDistance) {
  ObstacleMap map({Frame()});
  Vec2 grad;
  EXPECT_DOUBLE_EQ(map.SignedDistance({4, 5}, &grad, nullptr), 1.0);
  EXPECT_DOUBLE_EQ(grad.x, 1.0);  // away from the hole wall x = 3
  EXPECT_DOUBLE_EQ(map.SignedDistance({1, 5}, &grad, nullptr), -1.0);
  EXPECT_DOUBLE_EQ(map.SignedDistance({2, 5}, &grad, nullptr), -1.0);
  EXPECT_DOUBLE_EQ(grad.x, 1.0);  // towards the hole wall
}

TEST(ObstacleMap, SignedDistanceGradientMatchesFiniteDifference) {
  ObstacleMap map({LShape(), {Box(6, -1, 12, 9), {Box(7, 0, 9, 3)}},
                   {{{-4, 5}, {-1, 6}, {-3, 8}}, {}}});
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> x(-6, 14), y(-3, 11);
  const double h = 1e-6;
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec2 p{x(rng), y(rng)};
    Vec2 grad;
    const double f = map.SignedDistance(p, &grad, nullptr);
    ASSERT_TRUE(std::isfinite(f));
    EXPECT_NEAR(Norm(grad), 1.0, 1e-9);
    bool smooth = true;
    Vec2 fd;
    for (int axis = 0; axis < 2; ++axis) {
      const Vec2 e = axis == 0 ? Vec2{h, 0} : Vec2{0, h};
      const double fp = map.SignedDistance(p + e, nullptr, nullptr);
      const double fm = map.SignedDistance(p - e, nullptr, nullptr);
      if (std::abs((fp - f) - (f - fm)) > 1e-3 * h) smooth = false;  // kink
      (axis == 0 ? fd.x : fd.y) = (fp - fm) / (2 * h);
    }
    if (!smooth) continue;
    ++checked;
    EXPECT_NEAR(grad.x, fd.x, 1e-5) << p;
    EXPECT_NEAR(grad.y, fd.y, 1e-5) << p;
  }
  EXPECT_GT(checked, 1800);
}

// ---------------------------------------------------------- Segment blocked

TEST(ObstacleMap, SegmentThroughWallIsBlocked) {
  ObstacleMap map({SolidBox(4, 0, 5, 10)});
  int which = -1;
  EXPECT_TRUE(map.SegmentBlocked({0, 5}, {9, 5}, &which));
  EXPECT_EQ(which, 0);
  EXPECT_FALSE(map.SegmentBlocked({0, 11}, {9, 11}, &which));
  EXPECT_EQ(which, -1);
}

TEST(ObstacleMap, SegmentTouchingCornerIsNotBlocked) {
  ObstacleMap map({Square4()});
  EXPECT_FALSE(map.SegmentBlocked({3, 5}, {5, 3}, nullptr));  // grazes (4,4)
  EXPECT_FALSE(map.SegmentBlocked({4, 4}, {6, 7}, nullptr));  // starts there
  EXPECT_FALSE(map.SegmentBlocked({0, 0}, {-1, -1}, nullptr));
  // Through the corner into the interior is blocking.
  EXPECT_TRUE(map.SegmentBlocked({-1, -1}, {2, 2}, nullptr));
  EXPECT_TRUE(map.SegmentBlocked({-1, -1}, {5, 5}, nullptr));  // diagonal
}

TEST(ObstacleMap, SegmentAlongEdgeIsNotBlocked) {
  ObstacleMap map({Square4()});
  EXPECT_FALSE(map.SegmentBlocked({-1, 0}, {5, 0}, nullptr));
  EXPECT_FALSE(map.SegmentBlocked({1, 4}, {3, 4}, nullptr));
  EXPECT_FALSE(map.SegmentBlocked({4, -2}, {4, 6}, nullptr));
}

TEST(ObstacleMap, SegmentEndingOnBoundaryIsNotBlocked) {
  ObstacleMap map({Square4()});
  EXPECT_FALSE(map.SegmentBlocked({-1, 2}, {0, 2}, nullptr));
  EXPECT_FALSE(map.SegmentBlocked({0, 2}, {0, 2}, nullptr));
  EXPECT_TRUE(map.SegmentBlocked({-1, 2}, {1, 2}, nullptr));
  // Starting on an edge and going inwards.
  EXPECT_TRUE(map.SegmentBlocked({0, 2}, {1, 2}, nullptr));
  EXPECT_TRUE(map.SegmentBlocked({0, 0}, {4, 4}, nullptr));  // corner-corner
}

TEST(ObstacleMap, SegmentWithEndpointStrictlyInsideIsBlocked) {
  ObstacleMap map({Square4()});
  EXPECT_TRUE(map.SegmentBlocked({2, 2}, {2, 2}, nullptr));
  EXPECT_TRUE(map.SegmentBlocked({2, 2}, {3, 3}, nullptr));
  EXPECT_TRUE(map.SegmentBlocked({20, 2}, {2, 2}, nullptr));
}

TEST(ObstacleMap, ReflexVertexIsHandledExactly) {
  ObstacleMap map({LShape()});
  EXPECT_FALSE(map.SegmentBlocked({3, 3}, {2, 2}, nullptr));  // into the notch
  EXPECT_TRUE(map.SegmentBlocked({3, 3}, {1, 1}, nullptr));   // through it
  EXPECT_FALSE(map.SegmentBlocked({2, 2}, {2, 5}, nullptr));  // along an edge
  EXPECT_FALSE(map.SegmentBlocked({2, 2}, {5, 2}, nullptr));
  EXPECT_TRUE(map.SegmentBlocked({2, 2}, {5, 1}, nullptr));
  EXPECT_FALSE(map.SegmentBlocked({2, 3}, {3, 2}, nullptr));  // in the notch
}

TEST(ObstacleMap, HolesAreFreeSpaceForSegments) {
  ObstacleMap map({Frame()});
  EXPECT_FALSE(map.SegmentBlocked({4, 4}, {6, 6}, nullptr));
  EXPECT_FALSE(map.SegmentBlocked({3, 3}, {7, 7}, nullptr));  // corner-corner
  EXPECT_FALSE(map.SegmentBlocked({5, 5}, {5, 7}, nullptr));  // ends on wall
  EXPECT_FALSE(map.SegmentBlocked({3, 4}, {3, 6}, nullptr));  // along wall
  EXPECT_TRUE(map.SegmentBlocked({5, 5}, {5, 8.5}, nullptr));
  EXPECT_TRUE(map.SegmentBlocked({5, 5}, {12, 5}, nullptr));
  EXPECT_TRUE(map.SegmentBlocked({-1, 5}, {11, 5}, nullptr));
  EXPECT_FALSE(map.SegmentBlocked({-1, -1}, {11, -1}, nullptr));
}

// ----------------------------------------------------------- Sight violation

std::vector<PolygonWithHoles> ViolationScene() {
  return {Square4(), {Box(6, -2, 12, 6), {Box(7, -1, 10, 4)}},
          {{{{-5, 0}, {-2, 1}, {-2, 2}, {-4, 1.5}, {-5, 4}}}, {}}};
}

TEST(ObstacleMap, TestScenesAreValidPolygons) {
  std::vector<PolygonWithHoles> all = ViolationScene();
  all.push_back(LShape());
  all.push_back(Frame());
  all.push_back({{{-4, 5}, {-1, 6}, {-3, 8}}, {}});
  all.push_back({{{6, 0}, {9, 1}, {8, 5}}, {}});
  for (const PolygonWithHoles& polygon : all) {
    PolygonProblem problem;
    EXPECT_TRUE(ValidatePolygon(polygon, &problem)) << problem.message;
  }
  EXPECT_EQ(ViolationScene()[2].outer.size(), 5u);
}

TEST(ObstacleMap, SightViolationIsShallowerSideDepth) {
  ObstacleMap map({Square4()});
  Vec2 ga, gb;
  // Line y = 1 through the square: 1 below, 3 above.
  EXPECT_NEAR(map.SightViolation({-1, 1}, {5, 1}, &ga, &gb), 1.0, 1e-12);
  // Moving both endpoints up by dy reduces... increases the lower depth.
  EXPECT_NEAR(ga.y + gb.y, 1.0, 1e-12);
  EXPECT_NEAR(ga.x, 0.0, 1e-12);
  // Shifting the line by the violation clears the obstacle.
  EXPECT_FALSE(map.SegmentBlocked({-1, 0}, {5, 0}, nullptr));
  EXPECT_EQ(map.SightViolation({-1, 0}, {5, 0}, nullptr, nullptr), 0.0);
}

TEST(ObstacleMap, SightViolationZeroIffNotBlocked) {
  ObstacleMap map(ViolationScene());
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> x(-7, 14), y(-4, 8);
  int blocked_count = 0;
  for (int k = 0; k < 5000; ++k) {
    Vec2 a{x(rng), y(rng)}, b{x(rng), y(rng)};
    if (k % 5 == 0) a = b;  // degenerate segments too
    const bool blocked = map.SegmentBlocked(a, b, nullptr);
    const double v = map.SightViolation(a, b, nullptr, nullptr);
    blocked_count += blocked;
    EXPECT_EQ(v > 0.0, blocked) << a << " " << b << " v=" << v;
    EXPECT_GE(v, 0.0);
  }
  EXPECT_GT(blocked_count, 500);
  // Exactly grazing configurations.
  EXPECT_EQ(map.SightViolation({3, 5}, {5, 3}, nullptr, nullptr), 0.0);
  EXPECT_EQ(map.SightViolation({-1, 0}, {5, 0}, nullptr, nullptr), 0.0);
  EXPECT_EQ(map.SightViolation({8, 0}, {9, 3}, nullptr, nullptr), 0.0);
}

TEST(ObstacleMap, SightViolationGradientMatchesFiniteDifference) {
  ObstacleMap map(ViolationScene());
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> x(-7, 14), y(-4, 8);
  const double h = 1e-6;
  int checked = 0;
  for (int k = 0; k < 3000 && checked < 400; ++k) {
    const Vec2 a{x(rng), y(rng)}, b{x(rng), y(rng)};
    Vec2 ga, gb;
    const double f = map.SightViolation(a, b, &ga, &gb);
    if (!(f > 1e-3)) continue;
    const double grads[4] = {ga.x, ga.y, gb.x, gb.y};
    double fd[4];
    bool smooth = true;
    for (int c = 0; c < 4; ++c) {
      Vec2 da{0, 0}, db{0, 0};
      double* slot = c == 0 ? &da.x : c == 1 ? &da.y : c == 2 ? &db.x : &db.y;
      *slot = h;
      const double fp = map.SightViolation(a + da, b + db, nullptr, nullptr);
      const double fm =
          map.SightViolation(a - da, b - db, nullptr, nullptr);
      if (std::abs((fp - f) - (f - fm)) > 1e-3 * h) smooth = false;
      fd[c] = (fp - fm) / (2 * h);
    }
    if (!smooth) continue;
    ++checked;
    for (int c = 0; c < 4; ++c) {
      EXPECT_NEAR(grads[c], fd[c], 1e-5) << "component " << c << " " << a
                                         << " " << b << " f=" << f;
    }
  }
  EXPECT_GT(checked, 300);
}

TEST(ObstacleMap, SightViolationVanishesAsEndpointLeavesObstacle) {
  ObstacleMap map({SolidBox(0, 0, 10, 10)});
  // b pokes into a big square by x: the measure is x, not the side depth 5.
  for (double depth : {1.0, 0.1, 1e-3, 1e-6}) {
    EXPECT_NEAR(map.SightViolation({-1, 5}, {depth, 5}, nullptr, nullptr),
                depth, 1e-9);
  }
  EXPECT_EQ(map.SightViolation({-1, 5}, {0, 5}, nullptr, nullptr), 0.0);
}

TEST(ObstacleMap, SightViolationIsContinuousAlongRandomPaths) {
  ObstacleMap map({Square4(), {{{6, 0}, {9, 1}, {8, 5}}, {}}});  // convex
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> x(-3, 11), y(-3, 7), step(-1, 1);
  for (int path = 0; path < 50; ++path) {
    Vec2 a{x(rng), y(rng)}, b{x(rng), y(rng)};
    const Vec2 da{step(rng), step(rng)}, db{step(rng), step(rng)};
    double previous = map.SightViolation(a, b, nullptr, nullptr);
    const double ds = 1e-4;
    for (int k = 0; k < 20000; ++k) {
      a = a + ds * da;
      b = b + ds * db;
      const double v = map.SightViolation(a, b, nullptr, nullptr);
      ASSERT_LT(std::abs(v - previous), 0.01) << a << " " << b;
      previous = v;
    }
  }
}

// ------------------------------------------------------------- Visibility

TEST(VisibilityRegion, WallCastsShadow) {
  ObstacleMap map({SolidBox(4, 2, 6, 8)});
  const Vec2 q{2, 5}, lo{0, 0}, hi{10, 10};
  const Ring region = map.VisibilityRegion(q, lo, hi);
  ASSERT_GE(region.size(), 4u);
  EXPECT_GT(SignedArea(region), 0.0);  // counter-clockwise
  EXPECT_TRUE(InsideRing(region, {1, 1}));
  EXPECT_TRUE(InsideRing(region, {3, 9}));
  EXPECT_FALSE(InsideRing(region, {9, 5}));  // behind the wall
  EXPECT_FALSE(InsideRing(region, {5, 5}));  // in the wall
  // Every well-interior / well-exterior sample agrees with SegmentBlocked.
  for (double px = 0.05; px < 10; px += 0.1) {
    for (double py = 0.05; py < 10; py += 0.1) {
      const Vec2 p{px, py};
      if (DistanceToRing(region, p) < 1e-6) continue;
      EXPECT_EQ(InsideRing(region, p), !map.SegmentBlocked(q, p, nullptr))
          << p;
    }
  }
}

TEST(VisibilityRegion, NoObstaclesGivesTheBox) {
  ObstacleMap map({});
  const Ring region = map.VisibilityRegion({1, 2}, {0, 0}, {5, 4});
  ASSERT_EQ(region.size(), 4u);
  EXPECT_DOUBLE_EQ(SignedArea(region), 20.0);
}

TEST(VisibilityRegion, EmptyWhenQueryInsideObstacle) {
  ObstacleMap map({Square4()});
  EXPECT_TRUE(map.VisibilityRegion({2, 2}, {-5, -5}, {10, 10}).empty());
  EXPECT_TRUE(map.VisibilityRegion({20, 2}, {-5, -5}, {10, 10}).empty());
}

TEST(VisibilityRegion, QueryOnObstacleBoundarySeesTheFreeSide) {
  ObstacleMap map({SolidBox(4, 2, 6, 8)});
  const Ring on_edge = map.VisibilityRegion({4, 5}, {0, 0}, {10, 10});
  ASSERT_GE(on_edge.size(), 3u);
  EXPECT_TRUE(InsideRing(on_edge, {1, 5}));
  EXPECT_FALSE(InsideRing(on_edge, {8, 5}));
  const Ring on_corner = map.VisibilityRegion({4, 2}, {0, 0}, {10, 10});
  ASSERT_GE(on_corner.size(), 3u);
  EXPECT_TRUE(InsideRing(on_corner, {1, 5}));
  EXPECT_TRUE(InsideRing(on_corner, {8, 1}));
  EXPECT_FALSE(InsideRing(on_corner, {8, 5}));
}

TEST(VisibilityRegion, HoleIsItsOwnRegion) {
  ObstacleMap map({Frame()});
  const Ring region = map.VisibilityRegion({5, 5}, {-1, -1}, {11, 11});
  ASSERT_EQ(region.size(), 4u);
  EXPECT_NEAR(SignedArea(region), 16.0, 1e-9);
}

TEST(VisibilityRegion, HandlesObstaclesCrossingBoundsAndEachOther) {
  ObstacleMap map({SolidBox(-2, 3, 3, 4), SolidBox(2, 2, 5, 5)});
  const Ring region = map.VisibilityRegion({1, 1}, {0, 0}, {8, 8});
  ASSERT_GE(region.size(), 4u);
  EXPECT_GT(SignedArea(region), 0.0);
  EXPECT_TRUE(InsideRing(region, {7, 1}));
  EXPECT_FALSE(InsideRing(region, {1, 6}));
}

// ------------------------------------------------------------------ Seeds

TEST(SeedsSeeing, SeedsAreVisibleClearAndDeterministic) {
  ObstacleMap map({SolidBox(4, 2, 6, 8), LShape()});
  const Vec2 q{8, 5}, near{1, 7}, lo{-2, -2}, hi{12, 10};
  const double range = 6, clearance = 0.3;
  const std::vector<Vec2> seeds =
      map.SeedsSeeing(q, range, clearance, near, 20, lo, hi);
  ASSERT_EQ(seeds.size(), 20u);
  for (size_t k = 0; k < seeds.size(); ++k) {
    const Vec2 p = seeds[k];
    EXPECT_FALSE(map.SegmentBlocked(p, q, nullptr)) << p;
    EXPECT_GE(map.SignedDistance(p, nullptr, nullptr), clearance) << p;
    EXPECT_LE(Norm(p - q), range);
    EXPECT_TRUE(p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y);
    if (k > 0) {
      EXPECT_LE(Norm(seeds[k - 1] - near), Norm(p - near));
    }
  }
  const std::vector<Vec2> again =
      map.SeedsSeeing(q, range, clearance, near, 20, lo, hi);
  ASSERT_EQ(again.size(), seeds.size());
  for (size_t k = 0; k < seeds.size(); ++k) EXPECT_EQ(again[k], seeds[k]);
  // A prefix for a smaller count.
  const std::vector<Vec2> few =
      map.SeedsSeeing(q, range, clearance, near, 3, lo, hi);
  ASSERT_EQ(few.size(), 3u);
  for (size_t k = 0; k < few.size(); ++k) EXPECT_EQ(few[k], seeds[k]);
}

TEST(SeedsSeeing, ValidNearPointComesFirst) {
  ObstacleMap map({SolidBox(4, 2, 6, 8)});
  const std::vector<Vec2> seeds =
      map.SeedsSeeing({2, 5}, 4, 0.2, {1, 3}, 5, {0, 0}, {10, 10});
  ASSERT_FALSE(seeds.empty());
  EXPECT_EQ(seeds[0], (Vec2{1, 3}));
}

TEST(SeedsSeeing, NoSeedsWhenQueryInsideObstacle) {
  ObstacleMap map({Square4()});
  EXPECT_TRUE(map.SeedsSeeing({2, 2}, 5, 0.1, {0, 0}, 10, {-10, -10}, {10, 10})
                  .empty());
  EXPECT_TRUE(map.SeedsSeeing({8, 8}, 5, 0.1, {0, 0}, 0, {-10, -10}, {10, 10})
                  .empty());
}

// A wall from below the box to above it: an open barrier, from below the
// box through the wall to above it, that the segment across the wall
// crosses an odd number of times.  Two walls that only leave a gap make none.
TEST(SeparatingBarrier, AWallAcrossTheBoxIsAnOpenBarrierAndAGapMakesNone) {
  const Vec2 lo{0, 0}, hi{20, 20};
  const ObstacleMap wall({{{{9, -1}, {11, -1}, {11, 21}, {9, 21}}, {}}});
  const std::optional<Barrier> b = wall.SeparatingBarrier({3, 10}, {17, 10}, &lo, &hi);
  ASSERT_TRUE(b);
  EXPECT_FALSE(b->closed);
  ASSERT_EQ(b->points.size(), 3u);
  EXPECT_EQ(b->obstacles, (std::vector<int>{0, 0}));
  EXPECT_TRUE(b->points.front().y < 0 || b->points.front().y > 20);
  EXPECT_TRUE(b->points.back().y < 0 || b->points.back().y > 20);
  EXPECT_NE(b->points.front().y < 0, b->points.back().y < 0) << "below to above";
  EXPECT_FALSE(wall.SeparatingBarrier({3, 10}, {7, 12}, &lo, &hi)) << "same side";
  const ObstacleMap gap({{{{9, -1}, {11, -1}, {11, 8}, {9, 8}}, {}},
                         {{{9, 12}, {11, 12}, {11, 21}, {9, 21}}, {}}});
  EXPECT_FALSE(gap.SeparatingBarrier({3, 10}, {17, 10}, &lo, &hi));
  // Without the box only closed barriers count: none here.
  EXPECT_FALSE(wall.SeparatingBarrier({3, 10}, {17, 10}, nullptr, nullptr));
}

TEST(SeparatingBarrier, FourOverlappingWallsMakeAClosedBarrier) {
  const ObstacleMap room({{{{-5, -5}, {5, -5}, {5, -4}, {-5, -4}}, {}},
                          {{{4, -5}, {5, -5}, {5, 5}, {4, 5}}, {}},
                          {{{-5, 4}, {5, 4}, {5, 5}, {-5, 5}}, {}},
                          {{{-5, -5}, {-4, -5}, {-4, 5}, {-5, 5}}, {}}});
  const std::optional<Barrier> b = room.SeparatingBarrier({0, 0}, {20, 0}, nullptr, nullptr);
  ASSERT_TRUE(b);
  EXPECT_TRUE(b->closed);
  EXPECT_EQ(b->points.size(), b->obstacles.size());
  EXPECT_FALSE(room.SeparatingBarrier({20, 0}, {30, 1}, nullptr, nullptr)) << "both outside";
}

TEST(ConvexHull, IsCounterClockwiseWithoutInnerOrCollinearPoints) {
  const Ring hull = ConvexHull({{0, 0}, {2, 0}, {1, 0}, {2, 2}, {0, 2}, {1, 1}});
  EXPECT_EQ(hull, (Ring{{0, 0}, {2, 0}, {2, 2}, {0, 2}}));
  EXPECT_TRUE(ConvexHull({}).empty());
}

}  // namespace
}  // namespace geometry
}  // namespace mtmr
