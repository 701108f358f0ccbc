#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "kinegen/core/chain_views.hpp"
#include "kinegen/ik/closed_form.hpp"
#include "kinegen/ik/turns.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "solution_tools.hpp"

namespace kinegen {

namespace {

// How specific a closed form is: the order FreeJointIk prefers them in (the
// order find_closed_form tries them: spherical wrist, three parallel axes, general 6R).
int rank(const IkMethod& m) { return 3 - static_cast<int>(m.kind); }

// A value inside the joint's limits that is no special angle.
double generic_value(const Joint& j) { return j.lower + 0.3819 * (j.upper - j.lower); }

Eigen::VectorXd without(const Eigen::VectorXd& q, int index) {
  Eigen::VectorXd r(q.size() - 1);
  for (int i = 0, k = 0; i < q.size(); ++i) {
    if (i != index) r[k++] = q[i];
  }
  return r;
}

Eigen::VectorXd with(const Eigen::VectorXd& q, int index, double value) {
  Eigen::VectorXd r(q.size() + 1);
  for (int i = 0, k = 0; i < r.size(); ++i) r[i] = i == index ? value : q[k++];
  return r;
}

}  // namespace

std::optional<FreeJointIk> FreeJointIk::derive(const ChainModel& model, int free_joint, std::string* why_not) {
  auto refuse = [&](const std::string& why) {
    if (why_not) *why_not = why;
    return std::optional<FreeJointIk>();
  };
  if (model.dof() != 7) return refuse("a free joint needs 7 joints, robot has " + std::to_string(model.dof()));
  if (free_joint == -1) free_joint = model.ik_free_joint;  // the robot file's choice, if any
  if (free_joint < -1 || free_joint >= 7) return refuse("free joint " + std::to_string(free_joint + 1) + " of 7");
  FreeJointIk ik;
  ik.model_ = model;
  std::string reasons;
  for (int j = 6; j >= 0; --j) {
    if (free_joint >= 0 && j != free_joint) continue;
    std::string why;
    const auto rest = ClosedFormIk::derive(with_joint_fixed(model, j, generic_value(model.joints[j])), &why);
    if (!rest) {
      reasons += "joint " + std::to_string(j + 1) + " held: " + why + "; ";
      continue;
    }
    if (ik.free_joint_ < 0 || rank(rest->method()) > rank(ik.method_)) {
      ik.free_joint_ = j;
      ik.method_ = rest->method();
    }
  }
  if (ik.free_joint_ < 0) return refuse(reasons + "no closed form for the other six joints");
  return ik;
}

namespace {

// The arm with joint `free` at `geometric_value`, solved in closed form on its
// geometry; each solution, with the joint at `held` (and Newton steps on `robot`
// holding it when the robot has joint terms), added to `result` when it reaches
// the target. `geometric` gets the geometric solutions. False: no closed form.
bool solve_held(const ChainModel& model, int free, const Robot& robot, const Eigen::Isometry3d& target, double geometric_value,
                double held, const IkOptions& options, IkResult& result, std::vector<Eigen::VectorXd>& geometric) {
  const ChainModel rest = with_joint_fixed(model, free, geometric_value);
  std::string why;
  const auto closed = ClosedFormIk::derive(rest, &why);
  if (!closed) {
    result.method = IkSolveMethod::Numeric;
    result.note = "joint " + std::to_string(free + 1) + " held at this value: " + why;
    return false;
  }
  const std::unique_ptr<Robot> rest_robot = numeric_robot(rest);
  IkOptions six = options;
  if (options.current) six.current = without(*options.current, free);
  const IkResult found = closed->solve(*rest_robot, target, six);
  result.method = found.method;
  result.code = found.code;
  result.structure = found.structure;
  result.note = found.note;
  const bool terms = !robot.model().joint_terms.empty();
  for (const IkSolution& s : found.solutions) {
    geometric.push_back(with(s.q, free, geometric_value));
    Eigen::VectorXd q = with(s.q, free, held);
    if (terms) {
      ik_tools::newton(
          robot, target, false, 1e-12, [&](const Eigen::VectorXd& x) { return robot.fk(x); },
          [&](const Eigen::VectorXd& x) {
            Eigen::MatrixXd J = robot.jacobian(x);
            J.col(free).setZero();
            return J;
          },
          q);
      ik_tools::fit_limits(model, q);
    }
    IkSolution full = ik_tools::make_solution(robot, q, target, false, robot.fk(q));
    full.wrist_singular = s.wrist_singular;
    full.shoulder_singular = s.shoulder_singular;
    if (full.position_residual <= 1e-9 * model.reach() && full.rotation_residual <= 1e-9) {
      ik_tools::add_distinct(model, result.solutions, full);
    }
  }
  return true;
}

}  // namespace

IkResult FreeJointIk::solve(const Robot& robot, const Eigen::Isometry3d& target, double free_value, const IkOptions& options) const {
  IkResult result;
  std::vector<Eigen::VectorXd> geometric;
  if (!solve_held(model_, free_joint_, robot, target, free_value, free_value, options, result, geometric)) return result;
  const JointTerms& terms = robot.model().joint_terms;
  if (!terms.empty()) {
    // With joint terms the geometry sees the held joint at free_value + delta(q): solve it there
    // too, at each geometric solution's own delta (a branch the first pass can lack).
    const ChainModel lever = joint_term_geometry(robot.model());
    // None at all (the geometry at free_value lacks the pose): probe beside it for configurations to take delta at.
    for (double probe : {-0.02, 0.02}) {
      if (geometric.empty())
        solve_held(model_, free_joint_, robot, target, free_value + probe, free_value, options, result, geometric);
    }
    std::vector<double> offsets;
    for (const Eigen::VectorXd& q : geometric) {
      const double d = (effective_joints(lever, terms, q) - q)[free_joint_];
      if (std::none_of(offsets.begin(), offsets.end(), [&](double o) { return std::abs(o - d) < 1e-9; })) offsets.push_back(d);
    }
    std::vector<Eigen::VectorXd> more;
    for (double d : offsets) solve_held(model_, free_joint_, robot, target, free_value + d, free_value, options, result, more);
  }
  result.reachable = !result.solutions.empty();
  if (options.current) turn_toward(model_, result, *options.current, free_joint_);
  return result;
}

FreeJointIk::Scan FreeJointIk::scan(const Robot& robot, const Eigen::Isometry3d& target, int samples,
                                    const IkOptions& options) const {
  Scan scan;
  const Joint& j = model_.joints[free_joint_];
  // Revolute limits wider than a turn: one turn, centred in them.
  double lower = j.lower, upper = j.upper;
  if (j.type == JointType::Revolute && upper - lower > 2 * M_PI) {
    const double middle = (lower + upper) / 2;
    lower = middle - M_PI;
    upper = middle + M_PI * (1 - 1.0 / std::max(samples, 1));
  }
  for (int k = 0; k < samples; ++k) {
    const double value = samples == 1 ? (lower + upper) / 2 : lower + (upper - lower) * k / (samples - 1);
    scan.free_values.push_back(value);
    for (IkSolution& s : solve(robot, target, value, options).solutions) {
      scan.solutions.push_back(std::move(s));
      scan.sample_of.push_back(k);
    }
  }
  IkResult all;
  all.solutions = scan.solutions;
  scan.nearest = choose_solution(model_, all, options.current);
  return scan;
}

IkResult scan_free_joint(const Robot& robot, const Eigen::Isometry3d& target, int samples, const IkOptions& options) {
  std::string why;
  const auto ik = FreeJointIk::derive(robot.model(), options.free_joint, &why);
  if (!ik) throw std::invalid_argument("scan_free_joint: " + why);
  IkResult r;
  r.method = IkSolveMethod::Analytic;
  r.code = IkCode::Runtime;
  r.structure =
      ik->method().name + ", joint " + std::to_string(ik->free_joint() + 1) + " held at " + std::to_string(samples) + " values";
  r.solutions = ik->scan(robot, target, samples, options).solutions;
  r.reachable = !r.solutions.empty();
  if (!r.reachable) {
    IkOptions position = options;
    position.position_only = true;
    position.free_value.reset();
    const IkResult numeric = numeric_ik(robot, target, position);
    r.distance_outside = numeric.reachable ? 0 : numeric.distance_outside;
  }
  return r;
}

}  // namespace kinegen
