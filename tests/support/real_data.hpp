// Tests on the measured campaigns in ../shared/data/realdata: skipped where
// they are missing (a checkout without shared/ beside it), failed in CI
// (CI=true), which always has shared/: a missing data set there is an error,
// not a pass by default.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#define KINEGEN_REQUIRE_REAL_DATA(present, what)                                 \
  do {                                                                           \
    if (!(present)) {                                                            \
      if (std::getenv("CI") != nullptr) FAIL() << (what) << " is missing in CI"; \
      GTEST_SKIP() << (what) << " not found";                                    \
    }                                                                            \
  } while (false)

namespace test_support {
// Where the measured campaigns are: $KINEGEN_REAL_DATA when set (a worktree or
// a build outside the checkout), else ../shared/data/realdata beside the source tree.
inline std::filesystem::path real_data_dir() {
  if (const char* given = std::getenv("KINEGEN_REAL_DATA"); given != nullptr && *given != 0) return given;
  return std::filesystem::path(KINEGEN_SOURCE_DIR) / "../shared/data/realdata";
}
}  // namespace test_support
