// A plain 2-D vector in metres, the only geometric value type of the public API.
#ifndef MTMR_VEC2_H_
#define MTMR_VEC2_H_

#include <cmath>
#include <ostream>

namespace mtmr {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }
inline bool operator!=(Vec2 a, Vec2 b) { return !(a == b); }
inline double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double Norm(Vec2 a) { return std::hypot(a.x, a.y); }
inline std::ostream& operator<<(std::ostream& os, Vec2 v) {
  return os << "[" << v.x << ", " << v.y << "]";
}

}  // namespace mtmr

#endif  // MTMR_VEC2_H_
