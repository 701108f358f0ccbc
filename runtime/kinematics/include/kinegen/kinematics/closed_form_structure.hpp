// The structures closed-form IK rests on for 6R arms without a spherical wrist,
// read from a chain model (as find_spherical_wrist does for the wrist): the
// run-time solver (ik/closed_form.cpp) and the generator's emitted ik() both
// start from these, and both run the solvers of codegen/parallel_axes_ik.hpp
// and codegen/general_6r_ik.hpp on them.
#pragma once

#include <optional>
#include <string>

#include "kinegen/codegen/chain_polish.hpp"
#include "kinegen/codegen/general_6r_ik.hpp"
#include "kinegen/codegen/parallel_axes_ik.hpp"
#include "kinegen/core/chain_model.hpp"
#include "kinegen/kinematics/spherical_wrist.hpp"

namespace kinegen {

// The chain of a 6-joint all-revolute model (every axis turned to z), or
// nothing with the reason.
std::optional<closed_form::AxisChain> axis_chain(const ChainModel& model, std::string* why_not);

// The chain of a 6-joint model (any joint types) as the polish kernel takes it
// (every axis turned to z, the fixed transforms between the motions): generated
// ik() and the run-time solvers check and polish their candidates on it.
polish::Chain polish_chain(const ChainModel& model);

// Joint axes 2, 3 and 4 parallel (antiparallel ones are turned over), axes 1
// and 2 not, axis 5 not parallel to them, axes 5 and 6 meeting.
std::optional<closed_form::ParallelAxes> find_parallel_axes(closed_form::AxisChain chain, double reach, std::string* why_not);

// Any chain: the left side of the elimination, checked at random angles.
std::optional<closed_form::General6R> find_general_6r(const closed_form::AxisChain& chain, std::string* why_not);

// The most specific closed form of a 6-joint arm, tried in this order:
// spherical wrist (joint axes 4, 5, 6 meeting), the same seen from the tool
// (axes 1, 2, 3), three parallel axes (2, 3, 4), the same from the tool
// (3, 4, 5), the general 6R elimination (checked on three random targets: a
// geometry where it loses rank everywhere is refused).
struct ClosedFormStructure {
  enum class Kind { SphericalWrist, ParallelAxes, General6R };
  Kind kind = Kind::General6R;
  bool reversed = false;  // found on reversed_chain(model): solve for the inverse target, joints in reverse order
  std::string name;       // "spherical wrist", "three parallel axes" or "general 6R"
  std::string detail;     // the structure found
  std::string passed;     // why the methods before it do not apply ("; "-separated)
  int max_solutions = 8;
  std::optional<SphericalWrist> wrist;
  std::optional<closed_form::ParallelAxes> parallel;
  std::optional<closed_form::General6R> general;
};
std::optional<ClosedFormStructure> find_closed_form(const ChainModel& model, std::string* why_not);

}  // namespace kinegen
