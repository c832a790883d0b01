#pragma once
/// \file shared_data.hh
/// The tests that read ../shared (the evaluator's public cases, beside a development checkout;
/// a user's clone has none) are one group: their names start with "shared: ", and each begins
/// with HEXCUT_NEEDS_SHARED, which, when the folder is absent, prints one line and returns.
/// ctest reports such a test as skipped (tests/CMakeLists.txt: SKIP_REGULAR_EXPRESSION).
/// No core assertion lives in this group: each has a twin on the project's own data
/// (own_cases.hh, tool_fixtures.hh).
#include <cstdio>
#include <string>
#include <sys/stat.h>

namespace hexcut_test {

/// `HEXCUT_SHARED_DIR/_sub`, when that folder or file exists; else empty.
inline std::string shared_path(const std::string& _sub) {
  const std::string p = std::string(HEXCUT_SHARED_DIR) + "/" + _sub;
  struct stat st;
  return ::stat(p.c_str(), &st) == 0 ? p : std::string();
}

/// The one line of a skipped test (ctest matches its prefix).
inline void say_skipped(const std::string& _sub) {
  std::printf("hexcut-skipped: needs ../shared/%s, which is not here\n", _sub.c_str());
  std::fflush(stdout);
}

}  // namespace hexcut_test

/// Returns from the test case, with one line, when ../shared/_sub is absent.
#define HEXCUT_NEEDS_SHARED(_sub)                                     \
  do {                                                                \
    if (hexcut_test::shared_path(_sub).empty()) {                     \
      hexcut_test::say_skipped(_sub);                                 \
      return;                                                         \
    }                                                                 \
  } while (0)
