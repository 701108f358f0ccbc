#include "kinegen/calibration/fixed_points.hpp"

#include <cmath>
#include <stdexcept>

#include "arm_problem.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "point_checks.hpp"
#include "relevance.hpp"
#include "term_selection.hpp"

namespace kinegen {

namespace {

std::vector<std::vector<Eigen::VectorXd>> groups(const PointContacts& contacts) {
  std::vector<std::vector<Eigen::VectorXd>> out(contacts.names.size());
  for (std::size_t k = 0; k < contacts.size(); ++k) out[contacts.point[k]].push_back(contacts.q[k]);
  return out;
}

Eigen::Vector3d mean_point(const Robot& robot, const Eigen::VectorXd& eps, const std::vector<Eigen::VectorXd>& qs,
                           const JointTerms& terms = {}) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& q : qs) sum += robot.fk_errors(joints_with_terms(robot, terms, q), eps).translation();
  return sum / static_cast<double>(qs.size());
}

void check_contacts(const ChainModel& model, const PointContacts& contacts, const std::vector<KnownDistance>& distances,
                    const CalibrationOptions& options) {
  if (options.method != CalibrationMethod::LevenbergMarquardt || options.loss != RobustLoss::None) {
    throw std::invalid_argument("fixed points: only the Levenberg-Marquardt method without a robust loss is supported");
  }
  if (contacts.names.empty()) throw std::invalid_argument("fixed points: no contacts");
  for (const std::string& name : contacts.names) {
    if (const std::string problem = point_name_problem(name); !problem.empty()) throw std::invalid_argument("points: " + problem);
  }
  for (std::size_t p = 0; p < contacts.names.size(); ++p) {
    if (contacts.count(static_cast<int>(p)) < 2) {
      throw std::invalid_argument("point '" + contacts.names[p] + "' has " + std::to_string(contacts.count(static_cast<int>(p))) +
                                  " row(s); a fixed point needs 2 rows or more (its position is unknown)");
    }
  }
  for (const auto& q : contacts.q) {
    if (q.size() != model.dof()) {
      throw std::invalid_argument("fixed points: a configuration has " + std::to_string(q.size()) + " joint values, the robot " +
                                  std::to_string(model.dof()));
    }
  }
  check_distances(contacts, distances);
}

// Enough equations, and contacts that excite every parameter the structure allows.
void check_excitation(const ChainModel& model, const PointContacts& contacts, const PointLayout& data,
                      const IdentifiabilityReport& report) {
  const std::size_t unknowns = report.kept.size() + 3 * contacts.names.size();
  const std::size_t equations = 3 * contacts.size() + data.distances.size();
  if (equations < unknowns) {
    throw std::invalid_argument(std::to_string(contacts.size()) + " contacts and " + std::to_string(data.distances.size()) +
                                " known distance(s) give " + std::to_string(equations) + " equations, fewer than the " +
                                std::to_string(unknowns) + " unknowns (" + std::to_string(report.kept.size()) +
                                " identifiable error parameters and 3 coordinates for each of the " +
                                std::to_string(contacts.names.size()) + " points)");
  }
  const Eigen::MatrixXd A = point_identification_matrix(model, report, data);
  const linalg::PivotedQr qr(A, 1e-9);
  if (qr.rank() == A.cols()) return;
  std::string names;
  const std::vector<int> order = qr.column_order();
  for (int i = qr.rank(); i < A.cols(); ++i) {
    const int c = order[i];
    const int kept = static_cast<int>(report.kept.size());
    const std::string name = c < kept
                                 ? error_parameter_name(report.kept[c])
                                 : "point " + contacts.names[(c - kept) / 3] + " (" + std::string(1, "xyz"[(c - kept) % 3]) + ")";
    names += (names.empty() ? "" : ", ") + name;
  }
  throw std::invalid_argument("these contacts leave " + std::to_string(A.cols() - qr.rank()) +
                              " unknown(s) unidentifiable (repeated or too similar configurations): " + names +
                              "; vary the configurations at each point");
}

}  // namespace

PointLayout layout_of(const ChainModel& model, const PointContacts& contacts, const std::vector<KnownDistance>& distances) {
  PointLayout layout;
  layout.configurations = groups(contacts);
  const auto robot = numeric_robot(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(model.dof()));
  for (auto& group : layout.configurations) group = held_at(model, mean_point(*robot, zero, group), group);
  for (const KnownDistance& d : distances) layout.distances.emplace_back(contacts.find(d.a), contacts.find(d.b));
  return layout;
}

namespace {

// The arm, the points and the terms fitted to the contacts (the nominal arm's
// spread in `nominal`), before the checks that refuse a calibration.
PointCalibration solve_fixed_points(const Robot& robot, const PointContacts& contacts, const std::vector<KnownDistance>& distances,
                                    const CalibrationOptions& options, PointEvaluation& nominal) {
  using namespace calibration_detail;
  const ChainModel& model = robot.model();
  if (std::string why; !options.validate(&why, CalibrationKind::FixedPoints)) throw std::invalid_argument("fixed points: " + why);
  check_contacts(model, contacts, distances, options);
  PointCalibration out;
  // What contacts of this kind identify (the structure, 20 configurations per
  // point), then whether these contacts excite it.
  const PointLayout data = layout_of(model, contacts, distances);
  const PointLayout sampled = sample_point_layout(model, static_cast<int>(contacts.names.size()), 20, data.distances);
  out.arm.identifiability = chosen_analysis(
      model, Measurement::Position, options,
      [&](const ParameterChoice& choice) { return analyze_point_identifiability(model, sampled, choice); }, out.arm);
  check_excitation(model, contacts, data, out.arm.identifiability);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(model.dof()));
  nominal = evaluate_points(robot, zero, contacts, {});
  check_against_nominal(model, contacts, distances, nominal);
  // One series per point: positions 0 in the point's frame, whose translation is the point.
  std::vector<Measurements> series;
  ArmSolution x;
  for (const auto& group : groups(contacts)) {
    Measurements m;
    m.q = group;
    m.position.assign(group.size(), Eigen::Vector3d::Zero());
    series.push_back(m);
    FrameParameters f = FrameParameters::Zero();
    f.tail<3>() = mean_point(robot, zero, group);
    x.frames.push_back(f);
  }
  ArmProblem problem{series, out.arm.identifiability.kept, {}, false, true, {}};
  for (const KnownDistance& d : distances) {
    problem.distances.push_back(
        {static_cast<std::size_t>(contacts.find(d.a)), static_cast<std::size_t>(contacts.find(d.b)), d.value});
  }
  out.arm.rms_before = nominal.spread_rms;
  CalibrationOptions o = options;
  o.max_iterations = std::max(options.max_iterations, 100);
  x = solve_arm(robot, problem, x, o.max_iterations, options.terms == JointTermSet::None);
  if (options.terms != JointTermSet::None) {
    // The terms with the points and the geometric errors, in one solve (with
    // the prior, it decides which the contacts determine).
    out.arm.iterations = x.iterations;
    x = solve_with_terms(robot, problem, x, o, out.arm, options.prior == Prior::None);
  }
  if (options.prior == Prior::Relevance) calibration_detail::apply_relevance_prior(robot, problem, x, o.max_iterations, out.arm);
  const std::vector<double> rms = store_solution(robot, problem, x, out.arm);
  for (std::size_t p = 0; p < series.size(); ++p) {
    FixedPointEstimate e;
    e.name = contacts.names[p];
    e.position = x.frames[p].tail<3>();
    const std::size_t at = problem.kept.size() + 3 * p;
    for (int i = 0; i < 3; ++i) e.stddev[i] = std::sqrt(x.covariance(at + i, at + i));
    e.rows = series[p].size();
    out.points.push_back(e);
  }
  return out;
}

// The registration baseline: the tool point (and the points) alone fitted on
// the same contacts. A baseline is what a registration alone gives, so the
// checks that refuse a calibration (a fit worse than the nominal arm) do not
// apply to it; a solve that fails leaves none, with a warning.
void add_registration(const Robot& robot, const PointContacts& contacts, const std::vector<KnownDistance>& distances,
                      const CalibrationOptions& options, PointCalibration& out) {
  if (is_registration_level(options)) {
    out.arm.registration = out.arm.errors, out.registration_points = out.points;
    return;
  }
  std::string why;
  try {
    PointEvaluation nominal;
    const PointCalibration r = solve_fixed_points(robot, contacts, distances, registration_options(options), nominal);
    out.arm.registration = r.arm.errors, out.registration_points = r.points;
    return;
  } catch (const std::invalid_argument& e) {
    why = e.what();
  } catch (const CalibrationFailure& e) {
    why = e.what();
  }
  out.arm.warnings.push_back("no registration baseline (validate's registration row): the tool point alone cannot be fitted: " +
                             why);
}

}  // namespace

PointCalibration calibrate_with_fixed_points(const Robot& robot, const PointContacts& contacts,
                                             const std::vector<KnownDistance>& distances, const CalibrationOptions& options) {
  PointEvaluation nominal;
  PointCalibration out = solve_fixed_points(robot, contacts, distances, options, nominal);
  calibration_detail::check_point_fit(robot, contacts, distances, nominal, out);
  if (options.registration_baseline) add_registration(robot, contacts, distances, options, out);
  return out;
}

PointEvaluation evaluate_points(const Robot& robot, const Eigen::VectorXd& eps, const PointContacts& contacts,
                                const std::vector<KnownDistance>& distances, const JointTerms& terms) {
  check_distances(contacts, distances);
  PointEvaluation out;
  double sum = 0;
  const auto all = groups(contacts);
  for (std::size_t p = 0; p < all.size(); ++p) {
    PointSpread s;
    s.name = contacts.names[p];
    s.count = all[p].size();
    s.mean = mean_point(robot, eps, all[p], terms);
    double squares = 0;
    for (const auto& q : all[p])
      squares += (robot.fk_errors(joints_with_terms(robot, terms, q), eps).translation() - s.mean).squaredNorm();
    s.spread_rms = std::sqrt(squares / s.count);
    sum += squares;
    out.points.push_back(s);
  }
  out.spread_rms = std::sqrt(sum / std::max<std::size_t>(contacts.size(), 1));
  for (const KnownDistance& d : distances) {
    DistanceError e{d.a, d.b, d.value, 0, 0};
    e.measured = (out.points[contacts.find(d.a)].mean - out.points[contacts.find(d.b)].mean).norm();
    e.error = e.measured - d.value;
    out.distances.push_back(e);
  }
  return out;
}

}  // namespace kinegen
