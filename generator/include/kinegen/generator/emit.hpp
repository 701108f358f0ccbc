// The generator's targets and what they write. A target is a printer dialect
// (printer.hpp) and its templates (templates/); each turns a derived robot into
// a list of files, which `kinegen generate`, kinegen-gen (kinegen_add_robot)
// and update-generated write as they are. The default target, cpp, writes
// generated/<name>/<name>.hpp (Eigen, kinegen/codegen), <name>.mjs (the
// JavaScript frames, emit_js.hpp) and manifest.json.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kinegen/core/chain_model.hpp"

namespace kinegen::gen {

inline constexpr const char* kGeneratorVersion = "0.1.0";

// One file of a target: its path under the output directory ("<name>/<name>.hpp") and its text.
struct GeneratedFile {
  std::string path;
  std::string content;
};

struct GeneratedFiles {
  std::string name;  // the robot's name
  std::vector<GeneratedFile> files;
  // What `kinegen generate` prints after the files: the IK's method and form,
  // or why there is none.
  std::string summary;
  // The text of the file at `path`; std::out_of_range when the target wrote none there.
  const std::string& content(const std::string& path) const;
};

// The floating-point type of the targets that choose one (`--scalar`).
enum class ScalarType { Double, Float };
const char* to_string(ScalarType scalar);
// "double" or "float"; nothing for another word.
std::optional<ScalarType> scalar_type_from_string(const std::string& word);
// The value of --scalar TEXT: std::invalid_argument ("--scalar: ...", naming both words) for another word.
ScalarType scalar_type_option(const std::string& text);

struct TargetOptions {
  std::string source_file;  // how the code names its source (e.g. "robots/ta40.yaml")
  ScalarType scalar = ScalarType::Double;
  // Refuse (std::invalid_argument, nothing generated) a robot whose inverse
  // kinematics this target cannot give in closed form.
  bool require_ik = false;
};

// A target: its name (`--target`), what it writes, whether it takes
// `--scalar float`, and its generator. Adding one is a printer (its Dialect),
// its templates and one line in targets() (src/targets.cpp).
struct Target {
  const char* name;
  const char* description;
  bool has_scalar;
  GeneratedFiles (*generate)(const ChainModel& model, const TargetOptions& options);
};

// Every target, the default (cpp) first.
const std::vector<Target>& targets();
// The target named `name`; std::invalid_argument naming the targets otherwise.
const Target& find_target(const std::string& name);

GeneratedFiles generate(const ChainModel& model, const std::string& target, const TargetOptions& options);
// The default target.
GeneratedFiles generate(const ChainModel& model, const std::string& source_file);

// Writes every file under out_dir, each through a temporary file and a
// rename, so that a failure never leaves a half-written file; a file in the
// way of any is refused before one is written. Unchanged files are not
// rewritten (their timestamps stay, so nothing rebuilds needlessly).
void write_generated(const GeneratedFiles& files, const std::string& out_dir);

// C++ type name for a robot name: "puma560" -> "Puma560", "my_arm" -> "MyArm".
std::string struct_name(const std::string& robot_name);

}  // namespace kinegen::gen
