// What a workflow (simulation.hpp, plans.hpp) prints: one JSON object, or its text.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace kinegen::report {

struct RunOutput {
  nlohmann::ordered_json json;
  std::string text;
};

}  // namespace kinegen::report
