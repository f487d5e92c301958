// Helpers shared by the LMCP, AMASE export and AMASE bridge tests: the
// OpenAMASE reference data of ../shared/lmcp and reading frames from bytes.
#ifndef MTMR_TESTS_LMCP_TEST_UTIL_H_
#define MTMR_TESTS_LMCP_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "lmcp/frame_reader.h"

namespace mtmr {
namespace lmcp {
namespace testing {

// The folder of the OpenAMASE reference data (MTMR_LMCP_SHARED_DIR).
inline const std::string& SharedDir() {
  static const std::string dir = MTMR_LMCP_SHARED_DIR;
  return dir;
}

// The contents of a shared reference file, or nullopt when it is absent.
inline std::optional<std::string> SharedFile(const std::string& name) {
  std::ifstream file(SharedDir() + "/" + name, std::ios::binary);
  if (!file) return std::nullopt;
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// Feeds `bytes` in chunks of `chunk` bytes (0: all at once) and collects
// every result, including the one Finish reports.
inline std::vector<ReadResult> ReadAll(const std::string& bytes, size_t chunk = 0) {
  FrameReader reader("test");
  std::vector<ReadResult> results;
  ReadResult result;
  const size_t step = chunk == 0 ? std::max<size_t>(bytes.size(), 1) : chunk;
  for (size_t i = 0; i < bytes.size(); i += step) {
    reader.Feed(std::string_view(bytes).substr(i, step));
    while (reader.Next(&result)) results.push_back(result);
  }
  if (reader.Finish(&result)) results.push_back(result);
  return results;
}

}  // namespace testing
}  // namespace lmcp
}  // namespace mtmr

// Declares `variable` with the shared file `name`, or skips the test when the
// reference data is absent.
#define MTMR_REQUIRE_SHARED(variable, name)                                      \
  std::optional<std::string> variable = ::mtmr::lmcp::testing::SharedFile(name); \
  if (!variable) {                                                               \
    GTEST_SKIP() << "reference data " << ::mtmr::lmcp::testing::SharedDir()      \
                 << "/" << name << " is absent (the OpenAMASE material of "      \
                 << "../shared/lmcp)";                                           \
  }

#endif  // MTMR_TESTS_LMCP_TEST_UTIL_H_
