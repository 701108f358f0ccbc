// Tests on the measured campaigns in ../shared/data/realdata: skipped where
// they are missing (a checkout without shared/ beside it), failed in CI
// (CI=true), which always has shared/: a missing data set there is an error,
// not a pass by default.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "real_data_dir.hpp"

#define KINEGEN_REQUIRE_REAL_DATA(present, what)                                 \
  do {                                                                           \
    if (!(present)) {                                                            \
      if (std::getenv("CI") != nullptr) FAIL() << (what) << " is missing in CI"; \
      GTEST_SKIP() << (what) << " not found";                                    \
    }                                                                            \
  } while (false)
