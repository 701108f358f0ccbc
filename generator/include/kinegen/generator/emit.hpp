// Renders a derived robot through the templates in templates/ and writes
// generated/<name>/<name>.hpp, generated/<name>/<name>.mjs (the JavaScript
// target, emit_js.hpp) and generated/<name>/manifest.json.
#pragma once

#include <string>

#include "kinegen/core/chain_model.hpp"

namespace kinegen::gen {

inline constexpr const char* kGeneratorVersion = "0.1.0";

struct GeneratedFiles {
  std::string name;       // the robot's name: files go to <out>/<name>/
  std::string header;     // <name>.hpp
  std::string module;     // <name>.mjs: the frames as an ES module
  std::string manifest;   // manifest.json
  // What the manifest's inverse_kinematics says, in words: the method and form
  // of ik(), or why there is none (what `kinegen generate` prints).
  std::string ik_summary;
};

// `source_file` is how the header names its source (e.g. "robots/ta40.yaml").
GeneratedFiles generate(const ChainModel& model, const std::string& source_file);

// Writes the files under out_dir/<name>/, each through a temporary file and a
// rename, so that a failure never leaves a half-written file. Unchanged files
// are not rewritten (their timestamps stay, so nothing rebuilds needlessly).
void write_generated(const GeneratedFiles& files, const std::string& out_dir);

// C++ type name for a robot name: "puma560" -> "Puma560", "my_arm" -> "MyArm".
std::string struct_name(const std::string& robot_name);

}  // namespace kinegen::gen
