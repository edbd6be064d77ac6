// Tests that read the project's shared data (../shared beside the clone: the
// 7-Scenes frames, the real arm's URDF) carry "Shared" in their names and the
// ctest label `shared` (bcse_discover_tests). Each starts with
// BCSE_REQUIRE_SHARED(path): in CI (CI=true) missing data is a failure; on a
// clone without ../shared the test is skipped with the path it needs, and
// tools/test.sh prints one line naming all of them.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string_view>

namespace bcse_test {

inline bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::string_view(ci) != "" && std::string_view(ci) != "false" && std::string_view(ci) != "0";
}

}  // namespace bcse_test

#define BCSE_REQUIRE_SHARED(where)                                                                            \
  do {                                                                                                        \
    const std::filesystem::path bcse_shared_path_ = std::filesystem::path(where);                             \
    if (!std::filesystem::exists(bcse_shared_path_)) {                                                        \
      if (::bcse_test::in_ci()) FAIL() << "CI has no shared data at " << bcse_shared_path_;                  \
      GTEST_SKIP() << "needs the shared data at " << bcse_shared_path_ << " (../shared beside the clone)";   \
    }                                                                                                         \
  } while (0)
