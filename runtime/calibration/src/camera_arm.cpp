#include "kinegen/calibration/camera_arm.hpp"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "arm_problem.hpp"
#include "camera_features.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/identification/camera_identifiability.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "residuals.hpp"

namespace kinegen {

namespace {

using calibration_detail::frame_isometry;
using calibration_detail::frame_parameters;
using calibration_detail::FrameParameters;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The reprojection residuals of one view (2 per seen point) over the blocks
// [kept errors, mount, target, terms], by central differences.
class ViewCost final : public calibration_detail::CentralDifferenceCost {
 public:
  ViewCost(const Robot& robot, const CameraViews& views, std::size_t v, const std::vector<int>& kept, Eigen::MatrixXd basis)
      : robot_(robot), views_(views), view_(views.views[v]), kept_(kept), basis_(std::move(basis)) {
    declare(2 * static_cast<int>(view_.points.size()), {static_cast<int>(kept.size()), 6, 6, static_cast<int>(basis_.cols())});
  }

  // Residuals (predicted minus observed pixels) at blocks x.
  Eigen::VectorXd at(const std::vector<Eigen::VectorXd>& x) const override {
    const Eigen::VectorXd eps = calibration_detail::expand_kept(x[0].data(), kept_, robot_.model().dof());
    Eigen::VectorXd q = view_.q;
    if (basis_.cols() > 0) q += basis_ * x[3];
    const Eigen::Isometry3d camera = robot_.fk_errors(q, eps) * frame_isometry(x[1]);
    const Eigen::Isometry3d camera_from_target = camera.inverse() * frame_isometry(x[2]);
    Eigen::VectorXd r(2 * view_.points.size());
    for (std::size_t i = 0; i < view_.points.size(); ++i) {
      const Eigen::Vector2d pixel = views_.cameras[view_.camera].project(camera_from_target * views_.target[view_.points[i]]);
      r.segment<2>(2 * i) = pixel - view_.pixels[i];
    }
    return r;
  }

  double step(std::size_t b, int i) const override {
    const bool length = (b == 0 && !is_rotation_parameter(kept_[i])) || ((b == 1 || b == 2) && i >= 3);
    return length ? 1e-6 * robot_.model().reach() : 1e-7;
  }

 private:
  const Robot& robot_;
  const CameraViews& views_;
  const TargetView& view_;
  const std::vector<int>& kept_;
  Eigen::MatrixXd basis_;
};

// w (tool point - target point) of one touch over the blocks [kept errors, target, terms].
class TouchCost final : public calibration_detail::CentralDifferenceCost {
 public:
  TouchCost(const Robot& robot, const CameraViews& views, std::size_t k, const std::vector<int>& kept, Eigen::MatrixXd basis)
      : robot_(robot), views_(views), touch_(views.touches[k]), kept_(kept), basis_(std::move(basis)) {
    declare(3, {static_cast<int>(kept.size()), 6, static_cast<int>(basis_.cols())});
  }

  Eigen::VectorXd at(const std::vector<Eigen::VectorXd>& x) const override {
    const Eigen::VectorXd eps = calibration_detail::expand_kept(x[0].data(), kept_, robot_.model().dof());
    Eigen::VectorXd q = touch_.q;
    if (basis_.cols() > 0) q += basis_ * x[2];
    const Eigen::Vector3d tool = robot_.fk_errors(q, eps).translation();
    return (tool - frame_isometry(x[1]) * views_.target[touch_.point]) * (views_.pixel_sigma / views_.touch_sigma);
  }

  double step(std::size_t b, int i) const override {
    const bool length = (b == 0 && !is_rotation_parameter(kept_[i])) || (b == 1 && i >= 3);
    return length ? 1e-6 * robot_.model().reach() : 1e-7;
  }

 private:
  const Robot& robot_;
  const CameraViews& views_;
  const TargetTouch& touch_;
  const std::vector<int>& kept_;
  Eigen::MatrixXd basis_;
};

struct Solution {
  Eigen::VectorXd geometric, terms;
  FrameParameters mount, target;
  Eigen::MatrixXd covariance;                // of [geometric, mount, target, terms]
  double rms = 0, sigma = 0, touch_rms = 0;  // rms: pixels only; touch_rms: length unit
  std::vector<double> view_rms;
  Eigen::MatrixXd jacobian;  // stacked at the solution
  Termination termination = Termination::Converged;
  std::string message;
  int iterations = 0;
};

std::vector<int> term_columns(const ChainModel& model, JointTermSet set) {
  std::vector<int> columns;
  const int n = model.dof();
  for (int c = 0; c < 3 * n && set != JointTermSet::None; ++c) {
    if (set == JointTermSet::All || (set == JointTermSet::Compliance) == (c < n)) columns.push_back(c);
  }
  return columns;
}

Solution solve(const Robot& robot, const CameraViews& views, const std::vector<int>& kept, const std::vector<int>& columns,
               Solution x, int max_iterations) {
  if (x.geometric.size() != static_cast<int>(kept.size())) x.geometric = Eigen::VectorXd::Zero(kept.size());
  if (x.terms.size() != static_cast<int>(columns.size())) x.terms = Eigen::VectorXd::Zero(columns.size());
  ceres::Problem problem;
  std::vector<ViewCost*> costs;
  for (std::size_t v = 0; v < views.views.size(); ++v) {
    Eigen::MatrixXd basis = columns.empty() ? Eigen::MatrixXd(robot.model().dof(), 0)
                                            : calibration_detail::selected_basis(robot.model(), views.views[v].q, columns);
    costs.push_back(new ViewCost(robot, views, v, kept, std::move(basis)));
    std::vector<double*> blocks = {x.mount.data(), x.target.data()};
    if (!kept.empty()) blocks.insert(blocks.begin(), x.geometric.data());
    if (!columns.empty()) blocks.push_back(x.terms.data());
    problem.AddResidualBlock(costs.back(), nullptr, blocks);
  }
  std::vector<TouchCost*> touches;
  for (std::size_t k = 0; k < views.touches.size(); ++k) {
    Eigen::MatrixXd basis = columns.empty() ? Eigen::MatrixXd(robot.model().dof(), 0)
                                            : calibration_detail::selected_basis(robot.model(), views.touches[k].q, columns);
    touches.push_back(new TouchCost(robot, views, k, kept, std::move(basis)));
    std::vector<double*> blocks = {x.target.data()};
    if (!kept.empty()) blocks.insert(blocks.begin(), x.geometric.data());
    if (!columns.empty()) blocks.push_back(x.terms.data());
    problem.AddResidualBlock(touches.back(), nullptr, blocks);
  }
  const calibration_detail::SolveOutcome outcome = calibration_detail::run_levenberg_marquardt(problem, max_iterations);
  x.iterations = outcome.iterations;
  x.termination = outcome.termination;
  x.message = outcome.message;
  // Statistics: the stacked Jacobian and residuals at the solution.
  const int g = static_cast<int>(kept.size()), t = static_cast<int>(columns.size()), p = g + 12 + t;
  int rows = 3 * static_cast<int>(touches.size());
  for (const ViewCost* c : costs) rows += c->num_residuals();
  x.jacobian = Eigen::MatrixXd::Zero(rows, p);
  Eigen::VectorXd r(rows);
  x.view_rms.clear();
  int at = 0;
  for (const ViewCost* c : costs) {
    const int m = c->num_residuals();
    RowMajor Jg(m, g), Jm(m, 6), Jt(m, 6), Jc(m, t);
    std::vector<const double*> parameters = {x.mount.data(), x.target.data()};
    std::vector<double*> jac = {Jm.data(), Jt.data()};
    if (g > 0) parameters.insert(parameters.begin(), x.geometric.data()), jac.insert(jac.begin(), Jg.data());
    if (t > 0) parameters.push_back(x.terms.data()), jac.push_back(Jc.data());
    c->Evaluate(parameters.data(), r.data() + at, jac.data());
    if (g) x.jacobian.block(at, 0, m, g) = Jg;
    x.jacobian.block(at, g, m, 6) = Jm;
    x.jacobian.block(at, g + 6, m, 6) = Jt;
    if (t) x.jacobian.block(at, g + 12, m, t) = Jc;
    x.view_rms.push_back(std::sqrt(r.segment(at, m).squaredNorm() / m));
    at += m;
  }
  const int pixels = at;
  for (const TouchCost* c : touches) {
    RowMajor Jg(3, g), Jt(3, 6), Jc(3, t);
    std::vector<const double*> parameters = {x.target.data()};
    std::vector<double*> jac = {Jt.data()};
    if (g > 0) parameters.insert(parameters.begin(), x.geometric.data()), jac.insert(jac.begin(), Jg.data());
    if (t > 0) parameters.push_back(x.terms.data()), jac.push_back(Jc.data());
    c->Evaluate(parameters.data(), r.data() + at, jac.data());
    if (g) x.jacobian.block(at, 0, 3, g) = Jg;
    x.jacobian.block(at, g + 6, 3, 6) = Jt;
    if (t) x.jacobian.block(at, g + 12, 3, t) = Jc;
    at += 3;
  }
  x.touch_rms =
      touches.empty() ? 0 : r.tail(rows - pixels).norm() / std::sqrt(touches.size()) * (views.touch_sigma / views.pixel_sigma);
  x.rms = std::sqrt(r.head(pixels).squaredNorm() / std::max(pixels, 1));
  x.sigma = std::sqrt(r.squaredNorm() / std::max(1, rows - p));
  x.covariance = x.sigma * x.sigma * (x.jacobian.transpose() * x.jacobian).inverse();
  return x;
}

// Every kept parameter must be excited by these views: the error, mount and
// target columns past the rank are named (std::invalid_argument); returns the
// term columns that are past it (a torque shape that moves nothing, e.g. a
// vertical first axis's compliance), to be dropped.
std::vector<int> unexcited_terms(const Solution& x, const std::vector<int>& kept, const std::vector<int>& columns) {
  const std::size_t unknowns = kept.size() + 12 + columns.size(), rows = static_cast<std::size_t>(x.jacobian.rows());
  if (rows < unknowns) {
    throw std::invalid_argument(std::to_string(rows) + " pixel coordinates are fewer than the " + std::to_string(unknowns) +
                                " unknowns (" + std::to_string(kept.size()) + " error parameters, the mount and the target: 12" +
                                (columns.empty() ? "" : ", " + std::to_string(columns.size()) + " joint terms") + ")");
  }
  Eigen::MatrixXd A = x.jacobian;
  for (int c = 0; c < A.cols(); ++c) A.col(c) /= std::max(A.col(c).norm(), 1e-300);
  const linalg::PivotedQr qr(A, 1e-9);
  std::string names;
  std::vector<int> terms;
  const std::vector<int> order = qr.column_order();
  const int g = static_cast<int>(kept.size());
  for (int i = qr.rank(); i < A.cols(); ++i) {
    const int c = order[i];
    if (c >= g + 12) {
      terms.push_back(columns[c - g - 12]);
      continue;
    }
    names += (names.empty() ? "" : ", ") + (c < g       ? error_parameter_name(kept[c])
                                            : c < g + 6 ? "the camera mount"
                                                        : "the target pose");
  }
  if (!names.empty()) {
    throw std::invalid_argument("these views leave " + std::to_string(A.cols() - qr.rank() - terms.size()) +
                                " unknown(s) unidentifiable (too few or too similar arm poses): " + names);
  }
  return terms;
}

}  // namespace

namespace {

// log det of a symmetric positive definite matrix (Cholesky), -inf when it is not.
double log_determinant(const Eigen::MatrixXd& m) {
  const Eigen::LLT<Eigen::MatrixXd> llt(m);
  if (llt.info() != Eigen::Success) return -INFINITY;
  return 2 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
}

}  // namespace

bool ViewCamera::sees(const Eigen::Vector2d& u, double margin) const {
  return u.allFinite() && u.x() >= margin * width && u.y() >= margin * height && u.x() <= (1 - margin) * width &&
         u.y() <= (1 - margin) * height;
}

std::vector<Eigen::VectorXd> plan_camera_poses(const ChainModel& model, const CameraViews& design, int count, double near,
                                               double far, std::uint64_t seed, int pool, const Eigen::VectorXd& around,
                                               double spread) {
  const auto robot = numeric_robot(model);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> move(-spread, spread);
  auto candidate = [&] {
    if (around.size() != model.dof()) return random_configuration(model, rng);
    Eigen::VectorXd q = around;
    for (int i = 0; i < model.dof(); ++i) q[i] = std::clamp(q[i] + move(rng), model.joints[i].lower, model.joints[i].upper);
    return q;
  };
  std::vector<Eigen::VectorXd> candidates;
  for (int tries = 0; tries < 2000 * pool && static_cast<int>(candidates.size()) < pool; ++tries) {
    const Eigen::VectorXd q = candidate();
    const Eigen::Isometry3d camera_from_target = (robot->fk(q) * design.tool_from_camera).inverse() * design.world_from_target;
    bool seen = true;
    for (std::size_t i = 0; seen && i < design.target.size(); ++i) {
      const Eigen::Vector3d p = camera_from_target * design.target[i];
      seen = p.z() >= near && p.z() <= far;
      for (const ViewCamera& camera : design.cameras) seen = seen && camera.sees(camera.project(p));
    }
    if (seen) candidates.push_back(q);
  }
  if (static_cast<int>(candidates.size()) < count) {
    throw std::invalid_argument("only " + std::to_string(candidates.size()) +
                                " of the random arm poses see the whole target "
                                "from every camera between " +
                                std::to_string(near) + " and " + std::to_string(far) + ": fewer than the " +
                                std::to_string(count) + " asked for");
  }
  const IdentifiabilityReport report = analyze_camera_identifiability(model, false);
  std::vector<int> columns = report.kept;
  const int e = error_parameter_count(model.dof());
  for (int c = 0; c < 12; ++c) columns.push_back(e + c);
  const int p = static_cast<int>(columns.size()), g = static_cast<int>(report.kept.size());
  std::vector<Eigen::MatrixXd> rows;
  for (const auto& q : candidates) {
    const Eigen::MatrixXd A = camera_identification_rows(model, q).topRows(6);
    Eigen::MatrixXd B(6, p);
    for (int c = 0; c < p; ++c) B.col(c) = A.col(columns[c]);
    rows.push_back(B);
  }
  // Greedy D-optimal on the arm's information with the target and the mount eliminated:
  // log det M - log det M_nuisance.
  Eigen::MatrixXd M = 1e-9 * Eigen::MatrixXd::Identity(p, p);
  std::vector<char> used(candidates.size(), 0);
  std::vector<Eigen::VectorXd> out;
  for (int step = 0; step < count; ++step) {
    int best = -1;
    double best_score = -INFINITY;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      if (used[k]) continue;
      const Eigen::MatrixXd trial = M + rows[k].transpose() * rows[k];
      const double score = log_determinant(trial) - log_determinant(trial.bottomRightCorner(p - g, p - g));
      if (score > best_score) best_score = score, best = static_cast<int>(k);
    }
    used[best] = 1;
    M += rows[best].transpose() * rows[best];
    out.push_back(candidates[best]);
  }
  return out;
}

CameraArmCalibration calibrate_with_cameras(const Robot& robot, const CameraViews& views, const CalibrationOptions& options) {
  if (std::string why; !options.validate(&why, CalibrationKind::Cameras)) throw std::invalid_argument("cameras: " + why);
  if (options.terms == JointTermSet::Auto) {
    throw std::invalid_argument(
        "cameras: joint terms none, compliance, harmonics or all (not auto: the views are too few "
        "and alike to cross-validate)");
  }
  if (views.cameras.empty() || views.views.empty()) throw std::invalid_argument("cameras: no views");
  CameraArmCalibration out;
  out.arm.identifiability = calibration_detail::chosen_analysis(
      robot.model(), Measurement::Pose, options,
      [&](const ParameterChoice& choice) { return analyze_camera_identifiability(robot.model(), !views.touches.empty(), choice); },
      out.arm);
  const std::vector<int>& kept = out.arm.identifiability.kept;
  std::vector<int> columns = term_columns(robot.model(), options.terms);
  const int iterations = std::max(options.max_iterations, 100);
  if (views.unknown_points) {
    const IdentifiabilityReport report = out.arm.identifiability;  // the features absorb E_0 as a board's pose does
    const ChoiceSummary choice = out.arm.choice;
    out = calibration_detail::calibrate_with_features(robot, views, report.kept, columns, iterations);
    out.arm.identifiability = report;
    out.arm.choice = choice;
    out.fit_check = check_camera_fit(views, out, to_string(robot.model().length_unit));
    return out;
  }
  Solution start;
  start.mount = frame_parameters(views.tool_from_camera);
  start.target = frame_parameters(views.world_from_target);
  // Before: the nominal arm with its best mount and target.
  const Solution before = solve(robot, views, {}, {}, start, iterations);
  Solution x = solve(robot, views, kept, columns, before, iterations);
  const std::vector<int> dropped = unexcited_terms(x, kept, columns);
  if (!dropped.empty()) {
    for (int c : dropped) columns.erase(std::find(columns.begin(), columns.end(), c));
    x = solve(robot, views, kept, columns, before, iterations);
    unexcited_terms(x, kept, columns);
    out.arm.warnings.push_back(std::to_string(dropped.size()) +
                               " joint-term column(s) move nothing these views see and are "
                               "left out (e.g. the compliance of a vertical first axis)");
  }
  const int n = robot.model().dof(), g = static_cast<int>(kept.size());
  out.rms_before_px = before.rms;
  out.registered_tool_from_camera = frame_isometry(before.mount);
  out.registered_world_from_target = frame_isometry(before.target);
  out.rms_after_px = x.rms;
  out.touch_rms = x.touch_rms;
  out.view_rms_px = x.view_rms;
  out.tool_from_camera = frame_isometry(x.mount);
  out.world_from_target = frame_isometry(x.target);
  for (int i = 0; i < 6; ++i) {
    out.tool_from_camera_stddev[i] = std::sqrt(x.covariance(g + i, g + i));
    out.world_from_target_stddev[i] = std::sqrt(x.covariance(g + 6 + i, g + 6 + i));
  }
  CalibrationResult& arm = out.arm;
  arm.errors = calibration_detail::expand_kept(x.geometric.data(), kept, n);
  arm.covariance = x.covariance.topLeftCorner(g, g);
  arm.stddev = Eigen::VectorXd::Zero(arm.errors.size());
  for (int i = 0; i < g; ++i) arm.stddev[kept[i]] = std::sqrt(arm.covariance(i, i));
  Eigen::VectorXd coefficients = Eigen::VectorXd::Zero(3 * n), sd = Eigen::VectorXd::Zero(3 * n);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    coefficients[columns[i]] = x.terms[i];
    sd[columns[i]] = std::sqrt(x.covariance(g + 12 + i, g + 12 + i));
  }
  if (!columns.empty()) arm.joint_terms = joint_terms_of(coefficients, n), arm.joint_terms_stddev = joint_terms_of(sd, n);
  arm.sigma = x.sigma;
  arm.rms_before = before.rms;
  arm.rms_after = x.rms;
  arm.iterations = before.iterations + x.iterations;
  calibration_detail::note_termination(x.termination, x.message, arm);
  out.fit_check = check_camera_fit(views, out, to_string(robot.model().length_unit));
  return out;
}

}  // namespace kinegen
