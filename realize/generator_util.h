// Internal to realize/: what the scenario generators (planted.cc,
// geometric_cases.cc) share: a fully specified random generator and the
// 4-decimal number format of their scenario files.
#ifndef MTMR_REALIZE_GENERATOR_UTIL_H_
#define MTMR_REALIZE_GENERATOR_UTIL_H_

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "mtmr/vec2.h"

namespace mtmr {
namespace realize_internal {

constexpr double kGeneratorPi = 3.14159265358979323846;

// splitmix64: a small, fully specified generator (same numbers everywhere).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(Next() >> 11) * 0x1.0p-53;
  }
  int Int(int lo, int hi) {  // [lo, hi]
    return lo + static_cast<int>(Next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool Chance(double p) { return Uniform(0.0, 1.0) < p; }
  Vec2 Direction() {
    const double a = Uniform(0.0, 2.0 * kGeneratorPi);
    return {std::cos(a), std::sin(a)};
  }

 private:
  std::uint64_t state_;
};

// Coordinates are written with 4 decimals (rounding <= 7.1e-5 m a point).
inline double Round4(double v) { return std::round(v * 1e4) / 1e4; }
inline Vec2 Round4(Vec2 p) { return {Round4(p.x), Round4(p.y)}; }
inline std::string Num4(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4f", v);
  return buffer;
}
inline std::string Pt4(Vec2 p) { return "[" + Num4(p.x) + ", " + Num4(p.y) + "]"; }

}  // namespace realize_internal
}  // namespace mtmr

#endif  // MTMR_REALIZE_GENERATOR_UTIL_H_
