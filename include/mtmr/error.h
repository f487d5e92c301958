// The one error value of the library: a message located in an input file.
//
// Error policy (README, "Errors"): a programming error asserts; bad input
// produces an Error whose ToString() is "FILE:LINE:COL: message" (the CLI
// prints it and exits with status 2, writing no partial output); a numerical
// failure is not an Error but is reported in the solve's Summary.
#ifndef MTMR_ERROR_H_
#define MTMR_ERROR_H_

#include <ostream>
#include <string>

namespace mtmr {

// A position in an input file.  line and column are 1-based; 0 means unknown.
struct Location {
  std::string file;
  int line = 0;
  int column = 0;

  // "file:line:col", or "file" when the line is unknown.
  std::string ToString() const;
};

bool operator==(const Location& a, const Location& b);
std::ostream& operator<<(std::ostream& os, const Location& location);

struct Error {
  Location location;
  std::string message;  // Empty when there is no error.

  bool ok() const { return message.empty(); }
  // "FILE:LINE:COL: message".
  std::string ToString() const;
};

std::ostream& operator<<(std::ostream& os, const Error& error);

}  // namespace mtmr

#endif  // MTMR_ERROR_H_
