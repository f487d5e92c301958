// Internal to realize/: a small, fully specified random generator
// (splitmix64), so that the same seed gives the same numbers on every
// platform and standard library (std::uniform_real_distribution does not).
// Used by the planted generator (planted.cc) and the search's random starts
// (realize.cc).
//
// Example:
//   realize_internal::Random rng(7);
//   double x = rng.Uniform(0.0, 1.0);   // the same x everywhere
//   int k = rng.Int(0, 3);              // in [0, 3]
#ifndef MTMR_REALIZE_RANDOM_H_
#define MTMR_REALIZE_RANDOM_H_

#include <cmath>
#include <cstdint>

#include "mtmr/vec2.h"

namespace mtmr {
namespace realize_internal {

class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(Next() >> 11) * 0x1.0p-53;
  }
  // Uniform in [lo, hi] (hi >= lo).
  int Int(int lo, int hi) {
    return lo + static_cast<int>(Next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool Chance(double p) { return Uniform(0.0, 1.0) < p; }
  // A unit vector at a uniform angle.
  Vec2 Direction() {
    const double a = Uniform(0.0, 2.0 * 3.14159265358979323846);
    return {std::cos(a), std::sin(a)};
  }
  // Uniform in the disk of `radius` around `centre`.
  Vec2 InDisk(Vec2 centre, double radius) {
    const double r = radius * std::sqrt(Uniform(0.0, 1.0));
    return centre + r * Direction();
  }

 private:
  std::uint64_t state_;
};

}  // namespace realize_internal
}  // namespace mtmr

#endif  // MTMR_REALIZE_RANDOM_H_
