// What a workflow (simulation.hpp, plans.hpp, validation.hpp) prints: one JSON object, or its text, and its units.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace kinegen::report {

struct RunOutput {
  nlohmann::ordered_json json;
  std::string text;
  std::vector<std::string> warnings;  // for standard error, with either
};

// The "units" of every JSON a workflow prints: {"length": UNIT, "angle": "rad"}.
inline nlohmann::ordered_json units_json(const std::string& length_unit) { return {{"length", length_unit}, {"angle", "rad"}}; }

}  // namespace kinegen::report
