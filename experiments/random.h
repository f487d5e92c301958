// A reproducible random source for the experiments: std::mt19937_64 (whose
// output sequence the standard fixes) with our own mappings to integers and
// reals, so that the same seed gives the same numbers with every standard
// library (std::uniform_int_distribution's mapping is implementation-defined).
//
// Example:
//   mtmr::experiments::Random random(42);
//   int vehicles = random.UniformInt(3, 7);   // 3..7 inclusive
//   double x = random.UniformReal(0.0, 100.0);
#ifndef MTMR_EXPERIMENTS_RANDOM_H_
#define MTMR_EXPERIMENTS_RANDOM_H_

#include <cstdint>
#include <random>
#include <string>

namespace mtmr {
namespace experiments {

// SplitMix64's finaliser: a bijective 64-bit mix, for deriving seeds.
inline uint64_t Mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// FNV-1a of a name, for per-experiment seed streams.
inline uint64_t HashName(const std::string& name) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : name) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

class Random {
 public:
  explicit Random(uint64_t seed) : engine_(seed) {}

  uint64_t Next() { return engine_(); }

  // Uniform on [lo, hi] (inclusive), by rejection: exact, no modulo bias.
  // Asserts lo <= hi.
  int64_t UniformInt(int64_t lo, int64_t hi) {
    const uint64_t span = static_cast<uint64_t>(hi) - static_cast<uint64_t>(lo);
    if (span == UINT64_MAX) return static_cast<int64_t>(Next());
    const uint64_t n = span + 1;
    const uint64_t limit = UINT64_MAX - UINT64_MAX % n;  // multiple of n
    uint64_t x;
    do {
      x = Next();
    } while (x >= limit);
    return lo + static_cast<int64_t>(x % n);
  }

  // Uniform on [0, 1): the top 53 bits.
  double Uniform01() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  // Uniform on [lo, hi).
  double UniformReal(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  // True with probability p.
  bool Bernoulli(double p) { return Uniform01() < p; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace experiments
}  // namespace mtmr

#endif  // MTMR_EXPERIMENTS_RANDOM_H_
