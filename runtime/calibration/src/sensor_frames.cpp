#include "kinegen/calibration/sensor_frames.hpp"

#include <ceres/ceres.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <random>

#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "residuals.hpp"

namespace kinegen {

Eigen::Isometry3d register_points(const std::vector<Eigen::Vector3d>& world, const std::vector<Eigen::Vector3d>& sensor) {
  if (world.size() != sensor.size() || world.size() < 3) throw std::invalid_argument("registration needs 3 points or more");
  Eigen::Vector3d cw = Eigen::Vector3d::Zero(), cs = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < world.size(); ++k) cw += world[k], cs += sensor[k];
  cw /= world.size();
  cs /= sensor.size();
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < world.size(); ++k) H += (world[k] - cw) * (sensor[k] - cs).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  if (svd.singularValues()[1] < 1e-12 * svd.singularValues()[0]) {
    throw std::invalid_argument("registration: the measured points lie on one line; the sensor frame is undetermined");
  }
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = svd.matrixU() * D * svd.matrixV().transpose();
  T.translation() = cw - T.linear() * cs;
  return T;
}

Eigen::Isometry3d register_series(const Robot& robot, const Eigen::VectorXd& eps, const Measurements& m) {
  std::vector<Eigen::Vector3d> world;
  for (const auto& q : m.q) world.push_back(robot.fk_errors(q, eps).translation());
  return register_points(world, m.position);
}

Measurements to_world(const Measurements& series, const Eigen::Isometry3d& S) {
  Measurements m = series;
  for (std::size_t k = 0; k < m.size(); ++k) {
    m.position[k] = S * series.position[k];
    if (m.kind == Measurement::Pose) m.rotation[k] = so3::log(S.linear() * so3::exp(series.rotation[k]));
  }
  return m;
}

namespace {

// With a free frame in front of the arm, E_0 is free in all six directions;
// a kept parameter of another frame whose column lies in the span of E_0's
// columns and the parameters accepted before it is then unidentifiable.
std::vector<int> kept_with_free_base(const ChainModel& model, IdentifiabilityReport& report) {
  const int rows = report.measurement == Measurement::Position ? 3 : 6;
  std::mt19937_64 rng(7);
  std::vector<Eigen::MatrixXd> J;
  for (int k = 0; k < 60; ++k) {
    Eigen::MatrixXd j = numeric::error_jacobian(model, random_configuration(model, rng)).topRows(rows);
    if (rows == 6) j.bottomRows(3) *= model.reach();
    for (int c = 0; c < j.cols(); ++c) {
      if (is_rotation_parameter(c)) j.col(c) /= model.reach();
    }
    J.push_back(j);
  }
  auto column = [&](int c) {
    Eigen::VectorXd v(rows * J.size());
    for (std::size_t k = 0; k < J.size(); ++k) v.segment(rows * k, rows) = J[k].col(c);
    return v;
  };
  Eigen::MatrixXd basis(rows * J.size(), 0);
  auto add = [&](int c) {
    Eigen::MatrixXd grown(basis.rows(), basis.cols() + 1);
    grown << basis, column(c);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(grown);
    qr.setThreshold(1e-9);
    if (qr.rank() <= basis.cols()) return false;
    basis = grown;
    return true;
  };
  for (int c = 0; c < kErrorsPerFrame; ++c) add(c);
  std::vector<int> kept;
  for (int c : report.kept) {
    ErrorParameter& p = report.parameters[c];
    if (error_frame(c) == 0 || !add(c)) {
      p.kept = false;
      p.rule = "sensor-frame";
      p.explanation = error_frame(c) == 0 ? "the base error E_0 is absorbed by the sensor frames"
                                          : "a rigid motion of the sensor frame has the same effect";
      continue;
    }
    kept.push_back(c);
  }
  report.kept = kept;
  return kept;
}

// Residual of one measurement taken in a sensor frame, with the frame's six
// parameters (rotation vector, translation) as a second parameter block; the
// arm block's derivative is analytic, the frame's by central differences.
class FrameCost final : public ceres::CostFunction {
 public:
  FrameCost(const Robot& robot, const Measurements& m, std::size_t k, const std::vector<int>& kept)
      : robot_(robot), m_(m), k_(k), kept_(kept) {
    set_num_residuals(m.kind == Measurement::Position ? 3 : 6);
    mutable_parameter_block_sizes()->push_back(static_cast<int>(kept.size()));
    mutable_parameter_block_sizes()->push_back(6);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const Eigen::VectorXd eps = calibration_detail::expand_kept(parameters[0], kept_, robot_.model().dof());
    const Eigen::Isometry3d T = robot_.fk_errors(m_.q[k_], eps);
    const Eigen::Matrix<double, 6, 1> s = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(parameters[1]);
    const Eigen::VectorXd w = calibration_detail::row_weights(m_, k_, robot_.model().reach());
    const Eigen::VectorXd r = residual_at(T, s).cwiseProduct(w);
    if (!r.allFinite()) return false;
    Eigen::Map<Eigen::VectorXd>(residuals, r.size()) = r;
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    if (jacobians && jacobians[0]) {
      Eigen::Map<RowMajor>(jacobians[0], r.size(), kept_.size()) =
          w.asDiagonal() * calibration_detail::residual_jacobian(robot_, m_.kind, m_.q[k_], eps, kept_);
    }
    if (jacobians && jacobians[1]) {
      RowMajor J(r.size(), 6);
      for (int i = 0; i < 6; ++i) {
        const double h = i < 3 ? 1e-6 : 1e-6 * robot_.model().reach();
        Eigen::Matrix<double, 6, 1> plus = s, minus = s;
        plus[i] += h;
        minus[i] -= h;
        J.col(i) = (residual_at(T, plus) - residual_at(T, minus)).cwiseProduct(w) / (2 * h);
      }
      Eigen::Map<RowMajor>(jacobians[1], r.size(), 6) = J;
    }
    return true;
  }

 private:
  Eigen::VectorXd residual_at(const Eigen::Isometry3d& T, const Eigen::Matrix<double, 6, 1>& s) const {
    const Eigen::Matrix3d R = so3::exp(s.head<3>());
    Eigen::VectorXd r(num_residuals());
    r.head<3>() = T.translation() - (R * m_.position[k_] + s.tail<3>());
    if (num_residuals() == 6) {
      r.tail<3>() = so3::log(T.linear() * (R * so3::exp(m_.rotation[k_])).transpose()) * robot_.model().reach();
    }
    return r;
  }

  const Robot& robot_;
  const Measurements& m_;
  std::size_t k_;
  const std::vector<int>& kept_;
};

Eigen::Matrix<double, 6, 1> frame_parameters(const Eigen::Isometry3d& S) {
  Eigen::Matrix<double, 6, 1> s;
  s << so3::log(S.linear()), S.translation();
  return s;
}

}  // namespace

SeriesCalibration calibrate_with_sensor_frames(const Robot& robot, const std::vector<Measurements>& series,
                                               const CalibrationOptions& options) {
  if (series.empty()) throw std::invalid_argument("no measurement series");
  const ChainModel& model = robot.model();
  SeriesCalibration out;
  out.arm.identifiability = analyze_identifiability(model, series[0].kind);
  const std::vector<int> kept = kept_with_free_base(model, out.arm.identifiability);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(model.dof()));
  std::vector<Eigen::Matrix<double, 6, 1>> frames;
  std::size_t rows = 0;
  for (const Measurements& m : series) {
    if (m.kind != series[0].kind) throw std::invalid_argument("every series must measure the same (positions or poses)");
    frames.push_back(frame_parameters(register_series(robot, zero, m)));  // the closed-form start
    rows += m.size();
  }
  const int per = series[0].kind == Measurement::Position ? 3 : 6;
  if (rows * per < kept.size() + 6 * series.size()) {
    throw std::invalid_argument(std::to_string(rows) + " measurements are too few for " + std::to_string(kept.size()) +
                                " error parameters and " + std::to_string(series.size()) + " sensor frames");
  }
  Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<int>(kept.size()));
  ceres::Problem problem;
  for (std::size_t s = 0; s < series.size(); ++s) {
    for (std::size_t k = 0; k < series[s].size(); ++k) {
      problem.AddResidualBlock(new FrameCost(robot, series[s], k, kept), nullptr, x.data(), frames[s].data());
    }
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = std::max(options.max_iterations, 100);
  so.function_tolerance = 1e-14;
  so.parameter_tolerance = 1e-14;
  so.gradient_tolerance = 1e-14;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  out.arm.iterations = static_cast<int>(summary.iterations.size());
  if (summary.termination_type != ceres::CONVERGENCE) {
    out.arm.converged = false;
    out.arm.warnings.push_back("the solve did not converge (" + summary.message + ")");
  }
  out.arm.errors = zero;
  for (std::size_t i = 0; i < kept.size(); ++i) out.arm.errors[kept[i]] = x[i];
  // Statistics: residual RMS per series and overall, covariance of every parameter.
  const int p = static_cast<int>(kept.size()) + 6 * static_cast<int>(series.size());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(rows * per, p);
  Eigen::VectorXd r(rows * per);
  std::size_t row = 0;
  double before = 0, after = 0;
  for (std::size_t s = 0; s < series.size(); ++s) {
    SensorFrame f;
    f.world_from_sensor.linear() = so3::exp(frames[s].head<3>());
    f.world_from_sensor.translation() = frames[s].tail<3>();
    f.rows = series[s].size();
    const Measurements world = to_world(series[s], f.world_from_sensor);
    for (std::size_t k = 0; k < series[s].size(); ++k, ++row) {
      FrameCost cost(robot, series[s], k, kept);
      Eigen::VectorXd rk(per);
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Ja(per, kept.size()), Jf(per, 6);
      const double* parameters[2] = {x.data(), frames[s].data()};
      double* jac[2] = {Ja.data(), Jf.data()};
      cost.Evaluate(parameters, rk.data(), jac);
      r.segment(row * per, per) = rk;
      J.block(row * per, 0, per, kept.size()) = Ja;
      J.block(row * per, kept.size() + 6 * s, per, 6) = Jf;
      f.rms_after += rk.head<3>().cwiseQuotient(calibration_detail::row_weights(series[s], k, robot.model().reach()).head<3>()).squaredNorm();
      before += calibration_detail::residual(robot, world, k, zero).head<3>().squaredNorm();
    }
    after += f.rms_after;
    f.rms_after = std::sqrt(f.rms_after / f.rows);
    out.frames.push_back(f);
  }
  out.arm.rms_before = std::sqrt(before / rows);  // nominal arm, in the identified frames
  out.arm.rms_after = std::sqrt(after / rows);
  out.arm.sigma = std::sqrt(r.squaredNorm() / std::max<double>(1, static_cast<double>(r.size()) - p));
  const Eigen::MatrixXd covariance = out.arm.sigma * out.arm.sigma * (J.transpose() * J).inverse();
  out.arm.covariance = covariance.topLeftCorner(kept.size(), kept.size());
  out.arm.stddev = zero;
  for (std::size_t i = 0; i < kept.size(); ++i) out.arm.stddev[kept[i]] = std::sqrt(covariance(i, i));
  for (std::size_t s = 0; s < series.size(); ++s) {
    for (int i = 0; i < 6; ++i) {
      const int c = static_cast<int>(kept.size() + 6 * s) + i;
      out.frames[s].stddev[i] = std::sqrt(covariance(c, c));
    }
  }
  return out;
}

}  // namespace kinegen
