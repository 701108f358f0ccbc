// kinegen model ROBOT [--measure ...] [--loop A:B] (model_command.cpp): the
// error model's parameters, which of them the measurements identify and why
// not, and for a loop its way and what it cannot see.
#pragma once

#include <string>

#include "cli.hpp"

namespace kinegen::cli {

struct ModelOptions {
  RobotArgument robot;
  std::string measure = "position";  // position, pose, points (fixed-point contacts), cameras or features
  bool json = false;
};

int run_model(const ModelOptions& o);

}  // namespace kinegen::cli
