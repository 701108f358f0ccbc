// Every `kinegen calibrate --json` against the one schema of a calibration
// result (docs/schema/calibration-result.schema.json, draft-07), checked by
// tools/check-json-schema.py with python3-jsonschema: the CLI tests of every
// calibrate mode call expect_calibration_schema on what they printed.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "process.hpp"

namespace test_support {

// The checker on the given files: exit 0 when all validate, 1 when one does not, each problem as "FILE: PATH: message".
inline ProcessResult check_calibration_schema(const std::vector<std::string>& files) {
  const std::string source = KINEGEN_SOURCE_DIR;
#ifdef KINEGEN_PYTHON
  std::string command = KINEGEN_PYTHON;
#else
  std::string command = "python3";
#endif
  command += " " + source + "/tools/check-json-schema.py " + source + "/docs/schema/calibration-result.schema.json";
  for (const std::string& f : files) command += " " + f;
  return run_process(command + " 2>&1");
}

// What the checker says about `json_text` (its exit code and problems).
inline ProcessResult calibration_schema_check(const std::string& json_text) {
  static int count = 0;
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) /
                                     ("kinegen_schema_" + std::to_string(::getpid()) + "_" + std::to_string(++count) + ".json");
  std::ofstream(file) << json_text;
  ProcessResult r = check_calibration_schema({file.string()});
  std::filesystem::remove(file);
  return r;
}

inline void expect_calibration_schema(const std::string& json_text, const std::string& what) {
  const ProcessResult r = calibration_schema_check(json_text);
  EXPECT_EQ(r.code, 0) << what << ": the output does not follow docs/schema/calibration-result.schema.json:\n" << r.out;
}

#ifdef KINEGEN_CLI
// `kinegen calibrate ARGS --json`: exit 0, the mode it says, and the schema; its JSON ({} when it failed).
inline nlohmann::json calibrated_json(const std::string& args, const std::string& mode) {
  const auto r = kinegen("calibrate " + args + " --json", false);
  EXPECT_EQ(r.code, 0) << args << "\n" << r.out;
  if (r.code != 0) return {};
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mode"], mode) << args;
  expect_calibration_schema(r.out, args);
  return j;
}
#endif

}  // namespace test_support
