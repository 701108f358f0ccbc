// kinegen ik's answer for one target, as JSON or as text: the solutions, the
// chosen one, the method, a degenerate arm's family, or why it is unreachable.
#pragma once

#include <string>

#include "kinegen/ik/ik.hpp"

namespace kinegen::cli {

// `refined_for`: the calibration file the solutions were refined on ("" for none).
void print_ik_json(const ChainModel& model, const IkResult& result, int chosen, const std::string& refined_for, bool all_turns);
void print_ik_text(const ChainModel& model, const IkResult& result, int chosen, const std::string& refined_for);

}  // namespace kinegen::cli
