// Where the measured campaigns are, for tests and benchmarks alike (no test
// framework here: bench/ includes it too).
#pragma once

#include <cstdlib>
#include <filesystem>

namespace test_support {
// $KINEGEN_REAL_DATA when set (a worktree or a build outside the checkout),
// else ../shared/data/realdata beside the source tree.
inline std::filesystem::path real_data_dir() {
  if (const char* given = std::getenv("KINEGEN_REAL_DATA"); given != nullptr && *given != 0) return given;
  return std::filesystem::path(KINEGEN_SOURCE_DIR) / "../shared/data/realdata";
}
}  // namespace test_support
