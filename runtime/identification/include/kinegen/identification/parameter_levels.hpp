// Calibrations of some parameters only (calibrate --parameters, --fix): the
// registration's parameters (the base and the tool point), the one error
// parameter that is exactly each joint's zero offset, and the identifiability
// analysis of a chosen set (its eliminations, what it cannot reach).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kinegen/identification/identifiability.hpp"

namespace kinegen {

// The error parameter that is exactly joint i's zero offset: the arm with it
// at v (and every other at 0) moves as the nominal arm with joint i at
// q_i + sign v. It is E_{i-1}'s (a DH row: its r) or E_i's (a URDF joint: the
// component about its axis) rotation about, or translation along, the joint's
// axis, where that axis is a coordinate axis of the frame through its origin.
struct JointOffsetParameter {
  int index = -1;
  double sign = 1;
};
// One per joint; nothing for a joint whose axis is no coordinate axis through
// the origin of E_{i-1} or E_i (its offset is then no single parameter).
std::vector<std::optional<JointOffsetParameter>> joint_offset_parameters(const ChainModel& model);

// The registration's parameters: the base error E_0 and the tool point
// (E_n's translations; all of E_n, the tool frame, for pose measurements).
std::vector<int> registration_parameters(const ChainModel& model, Measurement measurement);

// The parameters a calibration may identify (empty: every one) and those it
// holds at their start values (the robot file's: nominal, or a calibrated
// file's), by index; `level` names the set in the eliminations' sentences.
struct ParameterChoice {
  std::string level = "geometric";
  std::vector<int> chosen;
  std::vector<int> fixed;
  bool everything() const { return chosen.empty() && fixed.empty(); }
};

// "eps_x3" -> its index (any frame number), or nothing for another word (the
// inverse of error_parameter_name; the caller checks the frame against its chain).
std::optional<int> error_parameter_index(const std::string& name);

// The analysis of a chosen set on an analysis' report (before the
// eliminations of free frames or unknown points, which then act on its kept
// parameters): kept_within_chosen on the chosen parameters less the fixed
// ones; those outside the set eliminated as "not-chosen", the fixed ones as
// "fixed". Nothing for everything().
void apply_choice(const ChainModel& model, IdentifiabilityReport& report, const ParameterChoice& choice);

// What a chosen set's analysis (`chosen`) says against the full one of the
// same measurements (`full`): the level, how many parameters the full model
// identifies, and those of them the set holds at their start values (what it
// cannot reach), by index. Level "geometric", 0 and none without a choice.
struct ChoiceSummary {
  std::string level = "geometric";
  int identifiable_in_full = 0;
  std::vector<int> unreached;
};
ChoiceSummary summarize_choice(const IdentifiabilityReport& full, const IdentifiabilityReport& chosen,
                               const ParameterChoice& choice);

// One sentence on it, e.g. "parameters: registration, 9 identified of the full
// model's 25; held at their start values (the set cannot reach them): eps_x1,
// ..."; empty without a choice.
std::string choice_summary(const ChoiceSummary& summary, const IdentifiabilityReport& chosen);

}  // namespace kinegen
