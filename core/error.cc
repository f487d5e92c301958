#include "mtmr/error.h"

#include <sstream>

namespace mtmr {

std::string Location::ToString() const {
  std::ostringstream os;
  os << (file.empty() ? "<input>" : file);
  if (line > 0) {
    os << ":" << line;
    if (column > 0) os << ":" << column;
  }
  return os.str();
}

bool operator==(const Location& a, const Location& b) {
  return a.file == b.file && a.line == b.line && a.column == b.column;
}

std::ostream& operator<<(std::ostream& os, const Location& location) {
  return os << location.ToString();
}

std::string Error::ToString() const {
  return location.ToString() + ": " + message;
}

std::ostream& operator<<(std::ostream& os, const Error& error) {
  return os << error.ToString();
}

}  // namespace mtmr
