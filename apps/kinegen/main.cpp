// kinegen: the command-line front end. A thin layer: each command group
// (kinematics_commands.cpp, calibration_commands.cpp, vision_commands.cpp)
// declares its commands with one options struct each; main() parses, runs the
// chosen command, and maps errors to exit codes in one place.
#include <iostream>

#include "cli.hpp"
#include "kinegen/core/file_error.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/vision/correspondence.hpp"

namespace {

// Bad input (a file, an option, an output path) is exit code 2; a well-formed
// request without an answer is 1.
int report(const std::exception& e, int code) {
  std::cerr << "error: " << e.what() << "\n";
  return code;
}

int run_guarded(const kinegen::cli::Command& command) {
  try {
    return command();
  } catch (const kinegen::FileError& e) {
    return report(e, 2);
  } catch (const kinegen::OutputError& e) {
    return report(e, 2);
  } catch (const kinegen::UnknownRobot& e) {
    return report(e, 2);
  } catch (const kinegen::vision::VisionError& e) {
    return report(e, 2);
  } catch (const kinegen::cli::UsageError& e) {
    return report(e, 2);
  } catch (const std::invalid_argument& e) {
    return report(e, 2);
  } catch (const std::exception& e) {
    return report(e, 1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"kinegen: generated, verified kinematics for serial arms"};
  app.require_subcommand(1);
  kinegen::cli::Command command;
  kinegen::cli::add_kinematics_commands(app, command);
  kinegen::cli::add_calibration_commands(app, command);
  kinegen::cli::add_vision_commands(app, command);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return command ? run_guarded(command) : 2;
}
