// Internal to realize/: what the scenario generators (planted.cc,
// geometric_cases.cc) share: a fully specified random generator and the
// 4-decimal number format of their scenario files (and realize/random.h's
// Random).
#ifndef MTMR_REALIZE_GENERATOR_UTIL_H_
#define MTMR_REALIZE_GENERATOR_UTIL_H_

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "mtmr/vec2.h"
#include "realize/random.h"  // Random

namespace mtmr {
namespace realize_internal {

constexpr double kGeneratorPi = 3.14159265358979323846;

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
