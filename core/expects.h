// Programming-error checks that stay on in release builds (README, "Errors").
#ifndef MTMR_CORE_EXPECTS_H_
#define MTMR_CORE_EXPECTS_H_

#include <cstdio>
#include <cstdlib>

namespace mtmr {
namespace internal {

// Aborts with `what` when `condition` is false: a broken precondition is a bug
// in the caller, never a consequence of bad input.
inline void Expects(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "mtmr: internal error: %s\n", what);
    std::abort();
  }
}

}  // namespace internal
}  // namespace mtmr

#endif  // MTMR_CORE_EXPECTS_H_
