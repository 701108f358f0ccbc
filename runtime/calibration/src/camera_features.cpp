#include "camera_features.hpp"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "arm_problem.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "residuals.hpp"

namespace kinegen::calibration_detail {

namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// One feature seen in one view: the view, its slot in the view's lists, the feature.
struct Observation {
  int view = 0, slot = 0, point = 0;
};

// The tool pose of one view at the current arm parameters and at each of them
// moved by +-step: computed once per state for all of the view's features.
// A cache the view's costs share: safe because Ceres evaluates them on one
// thread (run_levenberg_marquardt leaves num_threads at 1).
class ViewPoses {
 public:
  ViewPoses(const Robot& robot, const Eigen::VectorXd& q, const std::vector<int>& kept, Eigen::MatrixXd basis)
      : robot_(robot), q_(q), kept_(kept), basis_(std::move(basis)) {}

  void update(const double* geometric, const double* terms) {
    const int g = static_cast<int>(kept_.size()), t = static_cast<int>(basis_.cols());
    Eigen::VectorXd values(g + t);
    for (int i = 0; i < g; ++i) values[i] = geometric[i];
    for (int i = 0; i < t; ++i) values[g + i] = terms[i];
    if (valid_ && values == values_) return;
    values_ = values;
    pose_ = at(values);
    plus_.clear(), minus_.clear();
    for (int i = 0; i < g + t; ++i) {
      Eigen::VectorXd v = values;
      v[i] += step(i);
      plus_.push_back(at(v));
      v[i] -= 2 * step(i);
      minus_.push_back(at(v));
    }
    valid_ = true;
  }
  const Eigen::Isometry3d& pose() const { return pose_; }
  const Eigen::Isometry3d& plus(int i) const { return plus_[i]; }
  const Eigen::Isometry3d& minus(int i) const { return minus_[i]; }
  double step(int i) const {
    const bool length = i < static_cast<int>(kept_.size()) && !is_rotation_parameter(kept_[i]);
    return length ? 1e-6 * robot_.model().reach() : 1e-7;
  }

 private:
  Eigen::Isometry3d at(const Eigen::VectorXd& values) const {
    const Eigen::VectorXd eps = expand_kept(values.data(), kept_, robot_.model().dof());
    const Eigen::VectorXd q = basis_.cols() > 0 ? Eigen::VectorXd(q_ + basis_ * values.tail(basis_.cols())) : q_;
    return robot_.fk_errors(q, eps);
  }
  const Robot& robot_;
  Eigen::VectorXd q_;
  const std::vector<int>& kept_;
  Eigen::MatrixXd basis_;
  bool valid_ = false;
  Eigen::VectorXd values_;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> plus_, minus_;
};

// Predicted minus observed pixel of one observation over the blocks [kept
// errors (when any), mount, point, terms (when any)]: the arm's columns from
// the view's moved tool poses, the rest through the projection's derivative.
class FeatureCost final : public ceres::CostFunction {
 public:
  FeatureCost(ViewPoses& poses, const ViewCamera& camera, Eigen::Vector2d pixel, int g, int t, double reach)
      : poses_(poses), camera_(camera), pixel_(std::move(pixel)), g_(g), t_(t), reach_(reach) {
    set_num_residuals(2);
    if (g > 0) mutable_parameter_block_sizes()->push_back(g);
    mutable_parameter_block_sizes()->push_back(6);
    mutable_parameter_block_sizes()->push_back(3);
    if (t > 0) mutable_parameter_block_sizes()->push_back(t);
  }

  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    int b = 0;
    const double* geometric = g_ > 0 ? x[b++] : nullptr;
    const FrameParameters mount = Eigen::Map<const FrameParameters>(x[b++]);
    const Eigen::Vector3d point = Eigen::Map<const Eigen::Vector3d>(x[b++]);
    poses_.update(geometric, t_ > 0 ? x[b] : nullptr);
    const Eigen::Isometry3d M = frame_isometry(mount), camera = poses_.pose() * M;
    const Eigen::Vector3d in_camera = camera.inverse() * point;
    const Eigen::Vector2d u = camera_.project(in_camera);
    if (!u.allFinite()) return false;
    residuals[0] = u.x() - pixel_.x(), residuals[1] = u.y() - pixel_.y();
    if (!jacobians) return true;
    Eigen::Matrix<double, 2, 3> D;  // d pixel / d point in the camera frame
    const double h = 1e-6 * std::max(1.0, in_camera.norm());
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(k);
      D.col(k) = (camera_.project(in_camera + e) - camera_.project(in_camera - e)) / (2 * h);
    }
    if (!D.allFinite()) return false;
    const Eigen::Isometry3d M_inverse = M.inverse();
    auto arm_columns = [&](double* out, int first, int count) {
      Eigen::Map<RowMajor> J(out, 2, count);
      for (int i = 0; i < count; ++i) {
        const Eigen::Vector3d a = M_inverse * (poses_.plus(first + i).inverse() * point);
        const Eigen::Vector3d c = M_inverse * (poses_.minus(first + i).inverse() * point);
        J.col(i) = D * (a - c) / (2 * poses_.step(first + i));
      }
    };
    b = 0;
    if (g_ > 0 && jacobians[b++]) arm_columns(jacobians[b - 1], 0, g_);
    if (jacobians[b]) {
      const Eigen::Vector3d in_tool = poses_.pose().inverse() * point;
      Eigen::Map<RowMajor> J(jacobians[b], 2, 6);
      for (int j = 0; j < 6; ++j) {
        const double s = j < 3 ? 1e-7 : 1e-6 * reach_;
        FrameParameters p = mount, m = mount;
        p[j] += s, m[j] -= s;
        J.col(j) = D * (frame_isometry(p).inverse() * in_tool - frame_isometry(m).inverse() * in_tool) / (2 * s);
      }
    }
    ++b;
    if (jacobians[b]) Eigen::Map<RowMajor>(jacobians[b], 2, 3) = D * camera.linear().transpose();
    ++b;
    if (t_ > 0 && jacobians[b]) arm_columns(jacobians[b], g_, t_);
    return true;
  }

 private:
  ViewPoses& poses_;
  const ViewCamera& camera_;
  Eigen::Vector2d pixel_;
  int g_, t_;
  double reach_;
};

struct State {
  Eigen::VectorXd geometric, terms;
  FrameParameters mount = FrameParameters::Zero();
  std::vector<Eigen::Vector3d> points;
  int iterations = 0;
  Termination termination = Termination::Converged;
  std::string message;
};

// The problem's pieces for one set of unknowns: a pose cache per view and a
// cost per observation (owned here, so that statistics can evaluate them too).
struct Costs {
  std::vector<std::unique_ptr<ViewPoses>> poses;
  std::vector<std::unique_ptr<FeatureCost>> costs;
};

Costs make_costs(const Robot& robot, const CameraViews& views, const std::vector<Observation>& obs, const std::vector<int>& kept,
                 const std::vector<int>& columns) {
  Costs c;
  for (const TargetView& v : views.views) {
    Eigen::MatrixXd basis = columns.empty() ? Eigen::MatrixXd(robot.model().dof(), 0) : selected_basis(robot.model(), v.q, columns);
    c.poses.push_back(std::make_unique<ViewPoses>(robot, v.q, kept, std::move(basis)));
  }
  const int g = static_cast<int>(kept.size()), t = static_cast<int>(columns.size());
  for (const Observation& o : obs) {
    const TargetView& v = views.views[o.view];
    c.costs.push_back(
        std::make_unique<FeatureCost>(*c.poses[o.view], views.cameras[v.camera], v.pixels[o.slot], g, t, robot.model().reach()));
  }
  return c;
}

std::vector<double*> blocks_of(State& x, int point) {
  std::vector<double*> blocks;
  if (x.geometric.size() > 0) blocks.push_back(x.geometric.data());
  blocks.push_back(x.mount.data());
  blocks.push_back(x.points[point].data());
  if (x.terms.size() > 0) blocks.push_back(x.terms.data());
  return blocks;
}

State solve(const Robot& robot, const CameraViews& views, const std::vector<Observation>& obs, const std::vector<int>& kept,
            const std::vector<int>& columns, State x, int max_iterations) {
  if (x.geometric.size() != static_cast<int>(kept.size())) x.geometric = Eigen::VectorXd::Zero(kept.size());
  if (x.terms.size() != static_cast<int>(columns.size())) x.terms = Eigen::VectorXd::Zero(columns.size());
  Costs c = make_costs(robot, views, obs, kept, columns);
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  std::vector<char> used(x.points.size(), 0);
  for (std::size_t k = 0; k < obs.size(); ++k) {
    problem.AddResidualBlock(c.costs[k].get(), nullptr, blocks_of(x, obs[k].point));
    used[obs[k].point] = 1;
  }
  std::vector<double*> eliminate;
  for (std::size_t p = 0; p < x.points.size(); ++p) {
    if (used[p]) eliminate.push_back(x.points[p].data());
  }
  const SolveOutcome outcome = run_levenberg_marquardt(problem, max_iterations, eliminate);
  x.iterations = outcome.iterations;
  x.termination = outcome.termination;
  x.message = outcome.message;
  return x;
}

// At x: every observation's residual, and the arm's reduced information (the
// Schur complement of the points) over [kept, mount, terms].
struct Statistics {
  std::vector<Eigen::Vector2d> residuals;  // infinite for a feature behind the camera
  Eigen::MatrixXd reduced;
  int behind = -1;  // the first such observation
};

Statistics statistics(const Robot& robot, const CameraViews& views, const std::vector<Observation>& obs,
                      const std::vector<int>& kept, const std::vector<int>& columns, State x) {
  const int g = static_cast<int>(kept.size()), t = static_cast<int>(columns.size()), a = g + 6 + t;
  Costs c = make_costs(robot, views, obs, kept, columns);
  Eigen::MatrixXd Haa = Eigen::MatrixXd::Zero(a, a);
  std::vector<Eigen::Matrix3d> Hpp(x.points.size(), Eigen::Matrix3d::Zero());
  std::vector<Eigen::MatrixXd> Hap(x.points.size(), Eigen::MatrixXd::Zero(a, 3));
  Statistics s;
  for (std::size_t k = 0; k < obs.size(); ++k) {
    RowMajor Jg(2, g), Jm(2, 6), Jp(2, 3), Jt(2, t);
    std::vector<double*> jac;
    if (g > 0) jac.push_back(Jg.data());
    jac.push_back(Jm.data());
    jac.push_back(Jp.data());
    if (t > 0) jac.push_back(Jt.data());
    const std::vector<double*> blocks = blocks_of(x, obs[k].point);
    Eigen::Vector2d r;
    if (!c.costs[k]->Evaluate(blocks.data(), r.data(), jac.data())) {  // behind the camera: no residual, no information
      s.residuals.push_back(Eigen::Vector2d::Constant(INFINITY));
      if (s.behind < 0) s.behind = static_cast<int>(k);
      continue;
    }
    Eigen::MatrixXd Ja(2, a);
    Ja << Jg, Jm, Jt;
    Haa += Ja.transpose() * Ja;
    Hpp[obs[k].point] += Jp.transpose() * Jp;
    Hap[obs[k].point] += Ja.transpose() * Jp;
    s.residuals.push_back(r);
  }
  s.reduced = Haa;
  for (std::size_t p = 0; p < x.points.size(); ++p) {
    if (Hpp[p].isZero()) continue;
    s.reduced -= Hap[p] * Hpp[p].ldlt().solve(Hap[p].transpose());
  }
  return s;
}

// The features some observation sees.
std::size_t used_points(const std::vector<Observation>& obs, std::size_t points) {
  std::vector<char> used(points, 0);
  for (const Observation& o : obs) used[o.point] = 1;
  return static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));
}

// Every kept parameter and the mount must be excited (named otherwise); returns
// the term columns past the rank, to be dropped.
std::vector<int> unexcited(const Eigen::MatrixXd& reduced, const std::vector<int>& kept, const std::vector<int>& columns) {
  const int g = static_cast<int>(kept.size());
  const Eigen::VectorXd d = reduced.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(d.asDiagonal() * reduced * d.asDiagonal());
  const Eigen::MatrixXd root = eig.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal() * eig.eigenvectors().transpose();
  const linalg::PivotedQr qr(root, 1e-9);
  std::string names;
  std::vector<int> terms;
  const std::vector<int> order = qr.column_order();
  for (int i = qr.rank(); i < root.cols(); ++i) {
    const int col = order[i];
    if (col >= g + 6) {
      terms.push_back(columns[col - g - 6]);
      continue;
    }
    static const char* const mount[] = {"A_C rotation x", "A_C rotation y", "A_C rotation z", "A_C x", "A_C y", "A_C z"};
    names += (names.empty() ? "" : ", ") + (col < g ? error_parameter_name(kept[col]) : std::string(mount[col - g]));
  }
  if (!names.empty()) {
    throw std::invalid_argument("these views of the features leave " + std::to_string(root.cols() - qr.rank() - terms.size()) +
                                " unknown(s) unidentifiable (too few or too similar arm poses, or too few features): " + names);
  }
  return terms;
}

std::vector<Observation> observations_of(const CameraViews& views) {
  std::vector<Observation> obs;
  std::vector<int> count(views.target.size(), 0);
  for (std::size_t v = 0; v < views.views.size(); ++v) {
    for (int p : views.views[v].points) {
      if (p < 0 || p >= static_cast<int>(views.target.size())) {
        throw std::invalid_argument("features: view " + std::to_string(v) + " names feature " + std::to_string(p) +
                                    "; there are " + std::to_string(views.target.size()));
      }
      ++count[p];
    }
  }
  for (std::size_t v = 0; v < views.views.size(); ++v) {
    for (std::size_t i = 0; i < views.views[v].points.size(); ++i) {
      const int p = views.views[v].points[i];
      if (count[p] >= 2) obs.push_back({static_cast<int>(v), static_cast<int>(i), p});
    }
  }
  return obs;
}

// Observations beyond 5 robust sigmas of the pixels (mismatched features) left
// out; a feature left with fewer than 2 observations goes with them.
std::vector<Observation> without_mismatches(const std::vector<Observation>& obs, const std::vector<Eigen::Vector2d>& r,
                                            std::size_t points) {
  Eigen::VectorXd coordinates(2 * r.size());
  for (std::size_t k = 0; k < r.size(); ++k) coordinates.segment<2>(2 * k) = r[k];
  const double limit = 5 * std::max(robust_sigma(coordinates), 1e-3);
  std::vector<int> count(points, 0);
  for (std::size_t k = 0; k < obs.size(); ++k) count[obs[k].point] += r[k].norm() <= limit;
  std::vector<Observation> kept;
  for (std::size_t k = 0; k < obs.size(); ++k) {
    if (r[k].norm() <= limit && count[obs[k].point] >= 2) kept.push_back(obs[k]);
  }
  return kept;
}

// Mismatches pull the first solution, so the set is chosen again from all
// observations (`obs` on entry) at each new solution until it settles.
State solve_without_mismatches(const Robot& robot, const CameraViews& views, std::vector<Observation>& obs,
                               const std::vector<int>& kept, const std::vector<int>& columns, State x, int max_iterations) {
  const std::vector<Observation> every = obs;
  auto same = [](const Observation& a, const Observation& b) { return a.view == b.view && a.slot == b.slot; };
  for (int round = 0; round < 5; ++round) {
    const std::vector<Observation> clean =
        without_mismatches(every, statistics(robot, views, every, kept, columns, x).residuals, views.target.size());
    if (clean.size() == obs.size() && std::equal(clean.begin(), clean.end(), obs.begin(), same)) break;
    obs = clean;
    x = solve(robot, views, obs, kept, columns, x, max_iterations);
  }
  return x;
}

double rms_of(const std::vector<Eigen::Vector2d>& r) {
  double s = 0;
  std::size_t n = 0;
  for (const auto& x : r) {
    if (x.allFinite()) s += x.squaredNorm(), n += 2;
  }
  return std::sqrt(s / std::max<std::size_t>(1, n));
}

// The arm's part of the result: the errors and joint terms with their
// standard deviations, from the covariance over [kept, mount, terms].
void store_arm(const Robot& robot, const std::vector<int>& kept, const std::vector<int>& columns, const State& x,
               const Eigen::MatrixXd& covariance, CalibrationResult& arm) {
  const int n = robot.model().dof(), g = static_cast<int>(kept.size()), t = static_cast<int>(columns.size());
  arm.errors = expand_kept(x.geometric.data(), kept, n);
  arm.covariance = covariance.topLeftCorner(g, g);
  arm.stddev = Eigen::VectorXd::Zero(arm.errors.size());
  for (int i = 0; i < g; ++i) arm.stddev[kept[i]] = std::sqrt(arm.covariance(i, i));
  Eigen::VectorXd coefficients = Eigen::VectorXd::Zero(3 * n), sd = Eigen::VectorXd::Zero(3 * n);
  for (int i = 0; i < t; ++i) coefficients[columns[i]] = x.terms[i], sd[columns[i]] = std::sqrt(covariance(g + 6 + i, g + 6 + i));
  if (t > 0) arm.joint_terms = joint_terms_of(coefficients, n), arm.joint_terms_stddev = joint_terms_of(sd, n);
}

// Natural features need two cameras (one leaves the scale free) and take no touches.
void check_feature_views(const CameraViews& views) {
  if (views.cameras.size() < 2) {
    throw std::invalid_argument(
        "natural features with one camera: the scale of the arm and the features is not identified "
        "(every length can grow with them); use a stereo pair or a board");
  }
  if (!views.touches.empty()) throw std::invalid_argument("natural features take no touches (a touch names a board corner)");
}

// The pixel RMS of each view's kept observations.
std::vector<double> view_rms(const CameraViews& views, const std::vector<Observation>& obs,
                             const std::vector<Eigen::Vector2d>& residuals) {
  std::vector<double> rms(views.views.size(), 0);
  std::vector<int> per_view(views.views.size(), 0);
  for (std::size_t k = 0; k < obs.size(); ++k) rms[obs[k].view] += residuals[k].squaredNorm(), per_view[obs[k].view] += 2;
  for (std::size_t v = 0; v < views.views.size(); ++v) rms[v] = std::sqrt(rms[v] / std::max(1, per_view[v]));
  return rms;
}

}  // namespace

CameraArmCalibration calibrate_with_features(const Robot& robot, const CameraViews& views, const std::vector<int>& kept,
                                             std::vector<int> columns, int max_iterations) {
  check_feature_views(views);
  std::vector<Observation> obs = observations_of(views);
  const std::size_t points = used_points(obs, views.target.size());  // seen twice or more
  const int g = static_cast<int>(kept.size());
  State start;
  start.mount = frame_parameters(views.tool_from_camera);
  start.points = views.target;
  const std::size_t unknowns = g + 6 + columns.size() + 3 * points;
  if (2 * obs.size() < unknowns) {
    throw std::invalid_argument(std::to_string(2 * obs.size()) +
                                " pixel coordinates of features seen twice or more are fewer than the " +
                                std::to_string(unknowns) + " unknowns (" + std::to_string(g) +
                                " error parameters, the mount: 6, and 3 for each of the " + std::to_string(points) + " features)");
  }
  const std::size_t all = obs.size();
  // Before: the nominal arm with its best mount and features; then everything.
  State before = solve(robot, views, obs, {}, {}, start, max_iterations);
  State x = solve(robot, views, obs, kept, columns, before, max_iterations);
  const std::vector<Observation> every = obs;
  x = solve_without_mismatches(robot, views, obs, kept, columns, x, max_iterations);
  if (obs.size() < every.size()) before = solve(robot, views, obs, {}, {}, before, max_iterations);
  CameraArmCalibration out;
  auto checked = [&] {  // the statistics at x; a feature behind a camera there is refused
    Statistics s = statistics(robot, views, obs, kept, columns, x);
    if (s.behind >= 0) {
      const Observation& o = obs[s.behind];
      throw std::invalid_argument("features: at the solution, feature " + std::to_string(o.point) + " is behind camera " +
                                  std::to_string(views.views[o.view].camera) + " in view " + std::to_string(o.view) +
                                  " (a mismatched track?)");
    }
    return s;
  };
  Statistics s = checked();
  const std::vector<int> dropped = unexcited(s.reduced, kept, columns);
  if (!dropped.empty()) {
    for (int c : dropped) columns.erase(std::find(columns.begin(), columns.end(), c));
    x = solve(robot, views, obs, kept, columns, x, max_iterations);
    out.arm.warnings.push_back(std::to_string(dropped.size()) +
                               " joint-term column(s) move nothing these views see and are left out");
    s = checked();
    unexcited(s.reduced, kept, columns);
  }
  const int a = g + 6 + static_cast<int>(columns.size());
  const int dof = std::max(1, static_cast<int>(2 * obs.size()) - a - 3 * static_cast<int>(used_points(obs, views.target.size())));
  double squares = 0;
  for (const auto& r : s.residuals) squares += r.squaredNorm();
  const double sigma = std::sqrt(squares / dof);
  const Eigen::MatrixXd covariance = sigma * sigma * s.reduced.inverse();
  out.rms_before_px = rms_of(statistics(robot, views, obs, {}, {}, before).residuals);
  out.rms_after_px = rms_of(s.residuals);
  out.view_rms_px = view_rms(views, obs, s.residuals);
  out.tool_from_camera = frame_isometry(x.mount);
  for (int i = 0; i < 6; ++i) out.tool_from_camera_stddev[i] = std::sqrt(covariance(g + i, g + i));
  out.points.assign(x.points.size(), Eigen::Vector3d::Constant(NAN));  // NaN: no observation of it was kept
  for (const Observation& o : obs) out.points[o.point] = x.points[o.point];
  out.observations = obs.size();
  out.rejected = all - obs.size();
  if (out.rejected > 0) {
    out.arm.warnings.push_back(std::to_string(out.rejected) + " of " + std::to_string(all) +
                               " feature observations left out as mismatches (beyond 5 robust sigmas)");
  }
  store_arm(robot, kept, columns, x, covariance, out.arm);
  CalibrationResult& arm = out.arm;
  arm.sigma = sigma;
  arm.rms_before = out.rms_before_px;
  arm.rms_after = out.rms_after_px;
  arm.iterations = before.iterations + x.iterations;
  note_termination(x.termination, x.message, arm);
  return out;
}

}  // namespace kinegen::calibration_detail
