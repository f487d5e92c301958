// Exact rationals for the checkers: GMP's mpq_class, and small helpers.
#ifndef MTMR_CORE_RATIONAL_H_
#define MTMR_CORE_RATIONAL_H_

#include <gmpxx.h>

#include <string>

#include "mtmr/info.h"

namespace mtmr {
namespace internal {

inline mpq_class ToMpq(const Fraction& f) {
  mpq_class q(static_cast<long>(f.num), static_cast<long>(f.den));
  q.canonicalize();
  return q;
}

inline std::string MpqToString(const mpq_class& q) { return q.get_str(); }

}  // namespace internal
}  // namespace mtmr

#endif  // MTMR_CORE_RATIONAL_H_
