// What the CLI's command groups share: the command slot main() runs, the
// bad-input exception (exit code 2), units and matrices in text and JSON,
// joint-value parsing and the same-robot check for calibrated files.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <utility>
#include <vector>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/kinematics/check.hpp"
#include "kinegen/registry/registry.hpp"

namespace kinegen::cli {

using json = nlohmann::ordered_json;

// The parsed command, run by main() inside the one error handler.
using Command = std::function<int()>;

// Binds a subcommand to its run function with the options it filled in.
template <class Options>
void on_run(CLI::App* sub, Command& command, const std::shared_ptr<Options>& options, int (*run)(const Options&)) {
  sub->callback([&command, options, run] { command = [options, run] { return run(*options); }; });
}

// Bad input: printed as "error: ..." with exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A library refusal in the API's words ("count: ...", the Python argument
// names) as the CLI says it: the leading ARGUMENT is replaced by its option
// from `options` ({"count", "--count"}), and a message without one is kept.
UsageError option_error(const std::exception& e, std::initializer_list<std::pair<const char*, const char*>> options);

// Runs `work`; a value the library refuses in it (std::invalid_argument)
// becomes a UsageError saying where the value came from: `prefix` (an option,
// a file: "--point ", "FILE: "), the library's message with its leading
// argument renamed by `options` (option_error), then `suffix` (a hint). The one
// place the CLI puts its context around a library's message.
template <class Work>
auto usage_errors(Work&& work, const std::string& prefix, const std::string& suffix = "",
                  std::initializer_list<std::pair<const char*, const char*>> options = {}) {
  try {
    return work();
  } catch (const std::invalid_argument& e) {
    throw UsageError(prefix + option_error(e, options).what() + suffix);
  }
}

// A robot on the command line: a compiled-in name or a robot file; for a URDF
// the chain may be named with --base LINK --tip LINK (default: the file's
// <kinegen base tip/> element).
struct RobotArgument {
  std::string file, base, tip;
  std::string loop;  // "A:B" (--loop): the loop through a URDF tree instead of a chain
};
// The two links of --loop A:B (UsageError for another form, or with --base/--tip).
std::pair<std::string, std::string> loop_links(const RobotArgument& robot);
// --joint NAME=VALUE...: joints of a loop its file has no column for (UsageError for a bad or repeated one).
std::map<std::string, double> held_joints(const std::vector<std::string>& given);
void add_robot_options(CLI::App* command, RobotArgument& robot);
std::unique_ptr<Robot> load_robot(const RobotArgument& robot);
// A calibrated URDF of `nominal`'s arm read along the chain base -> tip; a file
// without those links is another arm's calibration (UsageError saying so).
std::unique_ptr<Robot> load_calibration_urdf(const ChainModel& nominal, const std::string& calibration, const std::string& base,
                                             const std::string& tip);
using kinegen::load_robot;  // by name or file

// A CLI11 transformer taking the library's words of `values` (to_string, the
// enum's EnumWords table) for the enum an option holds: ->transform(words_of({...})).
template <class E>
CLI::CheckedTransformer words_of(std::initializer_list<E> values) {
  std::map<std::string, E> words;
  for (E v : values) words[to_string(v)] = v;
  return CLI::CheckedTransformer(words);
}

// A CLI11 check for a number option: finite and within [lo, hi] (CLI::Range
// lets NaN through), e.g. ->check(finite_in(0, 1e6)).
CLI::Validator finite_in(double lo, double hi);

json units_json(const ChainModel& model);
// The version, the instruction level the build targets, the CPU's, and the
// batch kernels' level in use (kinegen --version, kinegen robots --json).
json build_json();
// Joint values given as `option` (--q, --current, ...; degrees for revolute
// joints when `degrees`), checked against the range limits (UsageError naming
// the option); warns on stderr outside the joint limits.
Eigen::VectorXd parse_joints(const std::string& text, const ChainModel& model, bool degrees, const std::string& option = "--q");
// A target pose within the limits of docs/limits.md: its position within the
// length limit of the robot's unit, its angles within 100 rad; UsageError
// naming `where` ("--xyz", "FILE row 3") otherwise.
void check_target_range(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy, const ChainModel& model, const std::string& where);
// The calibrated (or true) arm in `file` must be `model` plus errors (UsageError otherwise).
void check_same_robot(const ChainModel& model, const ChainModel& other, const std::string& file);
// A calibrated robot file is in its robot's format (calibrated_file.hpp), and
// every command reads a *.urdf file as a URDF: UsageError for `out` (given as
// `option`) named otherwise.
void check_output_kind(const ChainModel& model, const std::string& out, const char* option);
// A calibrated robot file for `robot` (nothing without one): its joint terms
// go into `robot` (they apply at every evaluation, kinematics/joint_terms.hpp);
// its identified errors are returned (zero without a file).
// `model`, when given, receives the calibrated arm's chain model.
Eigen::VectorXd apply_calibration(std::unique_ptr<Robot>& robot, const std::string& calibration, ChainModel* model = nullptr);

// Marks a file option as an output (returned for chaining): before a command
// runs, check_output_paths refuses an output that resolves to one of the
// command's input files or to another output (UsageError).
CLI::Option* as_output(CLI::Option* option);
// Marks an option whose value is a glob pattern of input files (--images): every
// file it matches is an input the outputs may not overwrite.
CLI::Option* as_glob_input(CLI::Option* option);
void check_output_paths(const CLI::App& app);

// The command groups (one file each). `kinegen` itself holds the kinematics
// group; the others are helper executables it runs (kinegen-calibration,
// kinegen-vision, kinegen-generate), so that a kinematics command loads none of
// Ceres, OpenCV or GiNaC.
using Group = void (*)(CLI::App& app, Command& command);
void add_kinematics_commands(CLI::App& app, Command& command);
void add_export_commands(CLI::App& app, Command& command);
void add_calibration_commands(CLI::App& app, Command& command);
void add_vision_commands(CLI::App& app, Command& command);
void add_generate_commands(CLI::App& app, Command& command);
void add_view_commands(CLI::App& app, Command& command);

// Parses the command line with the given groups, runs the command, and maps
// errors to exit codes (2 bad input, 1 no answer). `extra` names commands of
// other executables, listed in --help only.
int cli_main(int argc, char** argv, std::initializer_list<Group> groups,
             const std::vector<std::pair<std::string, std::string>>& extra = {});

}  // namespace kinegen::cli
