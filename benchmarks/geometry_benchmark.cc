// Benchmarks of the ObstacleMap queries used inside realize/'s solver loop:
// SignedDistance, SegmentBlocked and SightViolation on 20 and 100 random
// axis-aligned rectangles in a 100 m x 100 m world (fixed RNG seed).
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "geometry/geometry.h"

namespace mtmr {
namespace geometry {
namespace {

constexpr double kWorld = 100.0;

std::vector<PolygonWithHoles> RandomRectangles(int count) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> corner(0.0, kWorld - 10.0);
  std::uniform_real_distribution<double> side(1.0, 10.0);
  std::vector<PolygonWithHoles> obstacles;
  for (int i = 0; i < count; ++i) {
    const double x = corner(rng), y = corner(rng);
    const double w = side(rng), h = side(rng);
    obstacles.push_back({{{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}}, {}});
  }
  return obstacles;
}

std::vector<Vec2> RandomPoints(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> c(0.0, kWorld);
  std::vector<Vec2> points;
  for (int i = 0; i < count; ++i) points.push_back({c(rng), c(rng)});
  return points;
}

void BM_SignedDistance(benchmark::State& state) {
  const ObstacleMap map(RandomRectangles(static_cast<int>(state.range(0))));
  const std::vector<Vec2> points = RandomPoints(1024, 7);
  size_t k = 0;
  for (auto _ : state) {
    Vec2 grad;
    benchmark::DoNotOptimize(map.SignedDistance(points[k], &grad, nullptr));
    benchmark::DoNotOptimize(grad);
    k = (k + 1) & 1023;
  }
}
BENCHMARK(BM_SignedDistance)->Arg(20)->Arg(100);

// Segments of length up to ~30 m, as between robots and their targets.
std::vector<std::pair<Vec2, Vec2>> RandomSegments(int count) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> c(0.0, kWorld), d(-15.0, 15.0);
  std::vector<std::pair<Vec2, Vec2>> segments;
  for (int i = 0; i < count; ++i) {
    const Vec2 a{c(rng), c(rng)};
    segments.push_back({a, a + Vec2{d(rng), d(rng)}});
  }
  return segments;
}

void BM_SegmentBlocked(benchmark::State& state) {
  const ObstacleMap map(RandomRectangles(static_cast<int>(state.range(0))));
  const auto segments = RandomSegments(1024);
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        map.SegmentBlocked(segments[k].first, segments[k].second, nullptr));
    k = (k + 1) & 1023;
  }
}
BENCHMARK(BM_SegmentBlocked)->Arg(20)->Arg(100);

void BM_SightViolation(benchmark::State& state) {
  const ObstacleMap map(RandomRectangles(static_cast<int>(state.range(0))));
  const auto segments = RandomSegments(1024);
  size_t k = 0;
  for (auto _ : state) {
    Vec2 ga, gb;
    benchmark::DoNotOptimize(
        map.SightViolation(segments[k].first, segments[k].second, &ga, &gb));
    benchmark::DoNotOptimize(ga);
    k = (k + 1) & 1023;
  }
}
BENCHMARK(BM_SightViolation)->Arg(20)->Arg(100);

void BM_SeedsSeeing(benchmark::State& state) {
  const ObstacleMap map(RandomRectangles(static_cast<int>(state.range(0))));
  const std::vector<Vec2> points = RandomPoints(64, 3);
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(map.SeedsSeeing(points[k], 20.0, 0.5,
                                             points[(k + 1) & 63], 16,
                                             {0, 0}, {kWorld, kWorld}));
    k = (k + 1) & 63;
  }
}
BENCHMARK(BM_SeedsSeeing)->Arg(20)->Arg(100);

void BM_VisibilityRegion(benchmark::State& state) {
  const ObstacleMap map(RandomRectangles(static_cast<int>(state.range(0))));
  const std::vector<Vec2> points = RandomPoints(64, 5);
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        map.VisibilityRegion(points[k], {0, 0}, {kWorld, kWorld}));
    k = (k + 1) & 63;
  }
}
BENCHMARK(BM_VisibilityRegion)->Arg(20)->Arg(100);

}  // namespace
}  // namespace geometry
}  // namespace mtmr
