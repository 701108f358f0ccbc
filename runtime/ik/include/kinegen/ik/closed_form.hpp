// Closed-form inverse kinematics for 6-joint arms of any structure the chain
// model shows, and for 7-joint arms with one joint held (docs/ik.md):
//   * spherical wrist: joint axes 4, 5, 6 meet (Pieper's reduction,
//     SphericalWristIk), or joint axes 1, 2, 3 meet (the same, on the chain
//     seen from the tool);
//   * three parallel axes: joint axes 2, 3, 4 parallel and axes 5 and 6 meeting
//     (the UR family), or axes 3, 4, 5 parallel and axes 1 and 2 meeting;
//   * general 6R: Raghavan and Roth's elimination to a 24 x 24 eigenproblem,
//     up to 16 solutions, for any all-revolute arm; a target where the
//     elimination loses rank falls back to the numeric search, with the reason.
// Every candidate is checked by FK and polished by Newton steps (the polish
// kernel); a calibrated arm takes its nominal structure's closed form.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kinegen/ik/ik.hpp"
#include "kinegen/kinematics/closed_form_structure.hpp"

namespace kinegen {

struct IkMethod {
  std::string name;    // "spherical wrist", "three parallel axes" or "general 6R"
  std::string detail;  // the structure found, e.g. "joint axes 2, 3, 4 parallel; axes 5 and 6 meet"
  std::string passed;  // why the more specific methods before it do not apply ("; "-separated)
  int max_solutions = 0;
  ClosedFormStructure::Kind kind = ClosedFormStructure::Kind::General6R;  // what FreeJointIk ranks by
};

class ClosedFormIk {
 public:
  // The most specific closed form of a 6-joint arm, or nothing with the
  // reason (every method's) in `why_not`. A calibrated arm whose calibration
  // broke its nominal structure (nominal_structure.hpp) gets that structure's
  // closed form, its candidates polished on the calibrated chain
  // (codegen/calibrated_ik.hpp), and the general 6R elimination on the
  // calibrated chain for the targets that closed form cannot decide.
  static std::optional<ClosedFormIk> derive(const ChainModel& model, std::string* why_not);
  // The closed form of the model's own structure, never a nominal one: a
  // calibrated arm's exact method (the general 6R elimination), which `kinegen
  // check` compares the fast path with.
  static std::optional<ClosedFormIk> derive_exact(const ChainModel& model, std::string* why_not);
  const IkMethod& method() const;
  bool calibrated() const;
  // Every solution, checked and polished on the model's chain (the polish
  // kernel, codegen/chain_polish.hpp). result.method is Analytic, or Numeric
  // with the reason in result.note when the general elimination loses rank
  // for this target; a calibrated arm's result.note says why the exact method
  // solved it, when it did.
  IkResult solve(const Robot& robot, const Eigen::Isometry3d& target, const IkOptions& options) const;

 private:
  struct Plan;
  static std::optional<ClosedFormIk> derive_on(const ChainModel& arm, const ChainModel& structure, std::string* why_not);
  bool candidates(const Eigen::Isometry3d& target, const IkOptions& options,
                  IkCandidates<6, closed_form::kGeneral6RMaxCandidates>& c, const char** why_not) const;
  IkResult solve_exactly(const Robot& robot, const Eigen::Isometry3d& target, const IkOptions& options, const char* reason,
                         const IkCandidates<6, closed_form::kGeneral6RMaxCandidates>& polished) const;
  std::shared_ptr<const Plan> plan_;
};

// A 7-joint arm with one joint (its free joint) held at a given value and the
// other six solved in closed form.
class FreeJointIk {
 public:
  // `free_joint` 0-based, or -1: the robot file's ik.free_joint
  // (ChainModel::ik_free_joint), else the joint whose holding leaves the most
  // specific closed form (spherical wrist, then three parallel axes, then
  // general 6R; among equals the last joint).
  static std::optional<FreeJointIk> derive(const ChainModel& model, int free_joint, std::string* why_not);
  int free_joint() const { return free_joint_; }
  const IkMethod& method() const { return method_; }
  // Every solution with q[free_joint] = free_value (7 joint values each).
  IkResult solve(const Robot& robot, const Eigen::Isometry3d& target, double free_value, const IkOptions& options) const;

  struct Scan {
    std::vector<double> free_values;    // the sampled values, across the free joint's limits
    std::vector<IkSolution> solutions;  // every solution found at any of them
    std::vector<int> sample_of;         // the free_values index each solution came from
    int nearest = -1;                   // the solution nearest options.current (or the limits' middle), -1 if none
  };
  // Solutions at `samples` evenly spaced values of the free joint.
  Scan scan(const Robot& robot, const Eigen::Isometry3d& target, int samples, const IkOptions& options) const;

 private:
  ChainModel model_;
  int free_joint_ = -1;
  IkMethod method_;
};

// Every solution of a 7-joint arm at `samples` values of its free joint
// (options.free_joint, as FreeJointIk::derive) across its limits, as one result
// (method Analytic, code Runtime; the structure names the joint and the
// count). An unreachable target gets its distance outside from a
// position-only numeric search. std::invalid_argument "scan_free_joint: " and
// derive's reason when the arm has no free-joint solver.
IkResult scan_free_joint(const Robot& robot, const Eigen::Isometry3d& target, int samples, const IkOptions& options);

}  // namespace kinegen
