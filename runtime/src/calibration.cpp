#include "kinegen/calibration.hpp"

#include <ceres/ceres.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "kinegen/numeric_reference.hpp"

namespace kinegen {

namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream s(line);
  while (std::getline(s, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

std::string where(const std::string& path, int line, int column) {
  return path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
}

// Rows of numbers after a header; each row must have `columns` cells.
std::vector<std::vector<double>> read_table(const std::string& path, std::size_t min_columns,
                                            std::vector<std::string>& header) {
  std::ifstream in(path);
  if (!in) throw MeasurementFileError(where(path, 0, 0) + "cannot open the file");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.find_first_not_of(" \t\r") != std::string::npos) break;
  }
  header = split_csv(line);
  if (header.size() < min_columns) {
    throw MeasurementFileError(where(path, number, 1) + "header has " + std::to_string(header.size()) +
                               " columns, expected at least " + std::to_string(min_columns));
  }
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> cells = split_csv(line);
    if (cells.size() != header.size()) {
      throw MeasurementFileError(where(path, number, 1) + "row has " + std::to_string(cells.size()) +
                                 " columns, the header has " + std::to_string(header.size()));
    }
    std::vector<double> row;
    int column = 1;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double v = 0;
      const auto [end, ec] = std::from_chars(cells[c].data(), cells[c].data() + cells[c].size(), v);
      if (cells[c].empty() || ec != std::errc() || end != cells[c].data() + cells[c].size()) {
        throw MeasurementFileError(where(path, number, column) + header[c] + ": '" + cells[c] + "' is not a number");
      }
      if (!std::isfinite(v)) throw MeasurementFileError(where(path, number, column) + header[c] + ": not finite");
      row.push_back(v);
      column += static_cast<int>(cells[c].size()) + 1;
    }
    rows.push_back(row);
  }
  if (rows.empty()) throw MeasurementFileError(where(path, number, 1) + "no data rows");
  return rows;
}

void write_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + path);
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path);
  }
  std::filesystem::rename(temporary, path);
}

std::string number_text(double v) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, ec == std::errc() ? end : buffer);
}

std::string joint_header(const ChainModel& model) {
  std::string h;
  for (int i = 0; i < model.dof(); ++i) h += (i ? ",q" : "q") + std::to_string(i + 1);
  return h;
}

bool is_rotation(int index) { return index % kErrorsPerFrame >= kErrP; }

// Tool position (and rotation) residual of one measurement, weighted so that
// orientation (rad) counts at the arm's scale: orientation residual * reach.
Eigen::VectorXd residual(const Robot& robot, const Measurements& m, std::size_t k, const Eigen::VectorXd& eps) {
  const Eigen::Isometry3d T = robot.fk_errors(m.q[k], eps);
  const int rows = m.kind == Measurement::Position ? 3 : 6;
  Eigen::VectorXd r(rows);
  r.head<3>() = T.translation() - m.position[k];
  if (rows == 6) {
    const Eigen::AngleAxisd measured(m.rotation[k].norm(), m.rotation[k].norm() > 0 ? m.rotation[k].normalized()
                                                                                  : Eigen::Vector3d::UnitX());
    const Eigen::AngleAxisd d(T.linear() * measured.toRotationMatrix().transpose());
    r.tail<3>() = d.angle() * d.axis() * robot.model().reach();
  }
  return r;
}

// d residual / d (kept parameters), additive in eps: the right-perturbation
// Jacobian times the inverse of the parameterization's plus-Jacobian.
Eigen::MatrixXd residual_jacobian(const Robot& robot, Measurement kind, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& eps, const std::vector<int>& kept) {
  const int rows = kind == Measurement::Position ? 3 : 6;
  Eigen::MatrixXd Jt = error_jacobian_at(robot, q, eps).topRows(rows);
  if (rows == 6) Jt.bottomRows(3) *= robot.model().reach();
  Eigen::MatrixXd J(rows, kept.size());
  for (int k = 0; k <= robot.model().dof(); ++k) {
    const double* e = eps.data() + kErrorsPerFrame * k;
    const Eigen::Vector3d w(e[kErrP], e[kErrS], e[kErrR]);
    const Eigen::Matrix3d R = error_isometry(e).linear();
    // Right Jacobian of SO(3): d log(exp(w) exp(d)) / d d = Jr(w)^-1, so d/dw = d/dd * Jr(w).
    const double t = w.norm();
    Eigen::Matrix3d W;
    W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    const Eigen::Matrix3d Jr = t < 1e-8 ? Eigen::Matrix3d(Eigen::Matrix3d::Identity() - 0.5 * W)
                                        : Eigen::Matrix3d(Eigen::Matrix3d::Identity() - (1 - std::cos(t)) / (t * t) * W +
                                                          (t - std::sin(t)) / (t * t * t) * W * W);
    const int c = kErrorsPerFrame * k;
    const Eigen::MatrixXd translation = Jt.middleCols(c, 3) * R.transpose();
    Eigen::MatrixXd rotation(rows, 3);  // columns about x, y, z
    rotation << Jt.col(c + kErrP), Jt.col(c + kErrS), Jt.col(c + kErrR);
    rotation = rotation * Jr;
    Jt.middleCols(c, 3) = translation;
    Jt.col(c + kErrP) = rotation.col(0);
    Jt.col(c + kErrS) = rotation.col(1);
    Jt.col(c + kErrR) = rotation.col(2);
  }
  for (std::size_t i = 0; i < kept.size(); ++i) J.col(i) = Jt.col(kept[i]);
  return J;
}

class MeasurementCost final : public ceres::CostFunction {
 public:
  MeasurementCost(const Robot& robot, const Measurements& m, std::size_t k, const std::vector<int>& kept)
      : robot_(robot), m_(m), k_(k), kept_(kept) {
    set_num_residuals(m.kind == Measurement::Position ? 3 : 6);
    mutable_parameter_block_sizes()->push_back(static_cast<int>(kept.size()));
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    Eigen::VectorXd eps = Eigen::VectorXd::Zero(kErrorsPerFrame * (robot_.model().dof() + 1));
    for (std::size_t i = 0; i < kept_.size(); ++i) eps[kept_[i]] = parameters[0][i];
    const Eigen::VectorXd r = residual(robot_, m_, k_, eps);
    Eigen::Map<Eigen::VectorXd>(residuals, r.size()) = r;
    if (jacobians && jacobians[0]) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jacobians[0], r.size(),
                                                                                          kept_.size()) =
          residual_jacobian(robot_, m_.kind, m_.q[k_], eps, kept_);
    }
    return true;
  }

 private:
  const Robot& robot_;
  const Measurements& m_;
  std::size_t k_;
  const std::vector<int>& kept_;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

Measurements read_measurements(const std::string& path, const ChainModel& model, std::vector<std::string>* warnings) {
  std::vector<std::string> header;
  const auto rows = read_table(path, model.dof() + 3, header);
  Measurements m;
  const std::size_t n = model.dof();
  if (header.size() == n + 3) {
    m.kind = Measurement::Position;
  } else if (header.size() == n + 6) {
    m.kind = Measurement::Pose;
  } else {
    throw MeasurementFileError(where(path, 1, 1) + "robot '" + model.name + "' has " + std::to_string(n) +
                               " joints: expected " + std::to_string(n + 3) + " columns (q1..q" + std::to_string(n) +
                               ",x,y,z) or " + std::to_string(n + 6) + " (with rx,ry,rz), got " +
                               std::to_string(header.size()));
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& row = rows[k];
    Eigen::VectorXd q(n);
    for (std::size_t i = 0; i < n; ++i) {
      q[i] = row[i];
      if (warnings && (q[i] < model.joints[i].lower || q[i] > model.joints[i].upper)) {
        warnings->push_back(path + ": pose " + std::to_string(k + 1) + ": joint " + std::to_string(i + 1) + " = " +
                            number_text(q[i]) + " is outside its limits (kept)");
      }
    }
    m.q.push_back(q);
    m.position.emplace_back(row[n], row[n + 1], row[n + 2]);
    if (m.kind == Measurement::Pose) m.rotation.emplace_back(row[n + 3], row[n + 4], row[n + 5]);
  }
  return m;
}

std::vector<Eigen::VectorXd> read_configurations(const std::string& path, const ChainModel& model) {
  std::vector<std::string> header;
  const auto rows = read_table(path, model.dof(), header);
  std::vector<Eigen::VectorXd> qs;
  for (const auto& row : rows) {
    Eigen::VectorXd q(model.dof());
    for (int i = 0; i < model.dof(); ++i) q[i] = row[i];
    qs.push_back(q);
  }
  return qs;
}

void write_measurements(const std::string& path, const ChainModel& model, const Measurements& m) {
  std::string text = joint_header(model) + ",x,y,z" + (m.kind == Measurement::Pose ? ",rx,ry,rz" : "") + "\n";
  for (std::size_t k = 0; k < m.size(); ++k) {
    for (int i = 0; i < model.dof(); ++i) text += number_text(m.q[k][i]) + ",";
    text += number_text(m.position[k].x()) + "," + number_text(m.position[k].y()) + "," +
            number_text(m.position[k].z());
    if (m.kind == Measurement::Pose) {
      text += "," + number_text(m.rotation[k].x()) + "," + number_text(m.rotation[k].y()) + "," +
              number_text(m.rotation[k].z());
    }
    text += "\n";
  }
  write_atomically(path, text);
}

void write_configurations(const std::string& path, const ChainModel& model, const std::vector<Eigen::VectorXd>& qs) {
  std::string text = joint_header(model) + "\n";
  for (const auto& q : qs) {
    for (int i = 0; i < model.dof(); ++i) text += (i ? "," : "") + number_text(q[i]);
    text += "\n";
  }
  write_atomically(path, text);
}

Eigen::VectorXd draw_errors(const ChainModel& model, double translation_sigma, double rotation_sigma,
                            std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::VectorXd e(kErrorsPerFrame * (model.dof() + 1));
  for (int i = 0; i < e.size(); ++i) e[i] = n(rng) * (is_rotation(i) ? rotation_sigma : translation_sigma);
  return e;
}

Measurements simulate_measurements(const Robot& robot, const Eigen::VectorXd& truth,
                                   const std::vector<Eigen::VectorXd>& configurations, const SimulationOptions& options,
                                   std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  const double reach = robot.model().reach();
  Measurements m;
  m.kind = options.kind;
  for (const auto& q : configurations) {
    const Eigen::Isometry3d T = robot.fk_errors(q, truth);
    Eigen::Vector3d p = T.translation() + options.noise * Eigen::Vector3d(n(rng), n(rng), n(rng));
    if (options.outlier_fraction > 0 && u(rng) < options.outlier_fraction) {
      p += options.outlier_size * Eigen::Vector3d(n(rng), n(rng), n(rng));
    }
    m.q.push_back(q);
    m.position.push_back(p);
    if (options.kind == Measurement::Pose) {
      const Eigen::Vector3d noise = options.noise / reach * Eigen::Vector3d(n(rng), n(rng), n(rng));
      const Eigen::AngleAxisd a(Eigen::AngleAxisd(noise.norm(), noise.norm() > 0 ? noise.normalized()
                                                                                : Eigen::Vector3d::UnitX())
                                    .toRotationMatrix() *
                                T.linear());
      m.rotation.push_back(a.angle() * a.axis());
    }
  }
  return m;
}

Eigen::MatrixXd error_jacobian_at(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& eps) {
  const ChainModel& model = robot.model();
  const std::vector<Eigen::Isometry3d> links = robot.link_transforms(q);
  // Frames after each error transform: W_0 = base E_0, W_k = W_{k-1} A_k E_k.
  std::vector<Eigen::Isometry3d> W;
  W.push_back(model.base * error_isometry(eps.data()));
  for (int k = 1; k <= model.dof(); ++k) {
    W.push_back(W.back() * links[k - 1] * error_isometry(eps.data() + kErrorsPerFrame * k));
  }
  return numeric::error_jacobian_from_frames(W, model.tool);
}

CalibrationResult calibrate(const Robot& robot, const Measurements& m, const CalibrationOptions& options) {
  const ChainModel& model = robot.model();
  const int count = kErrorsPerFrame * (model.dof() + 1);
  const int rows = m.kind == Measurement::Position ? 3 : 6;
  CalibrationResult result;
  result.identifiability = analyze_identifiability(model, m.kind);
  const std::vector<int>& kept = result.identifiability.kept;
  const int p = static_cast<int>(kept.size());
  if (static_cast<int>(m.size()) * rows < p) {
    throw std::invalid_argument(std::to_string(m.size()) + " " + to_string(m.kind) + " measurements give " +
                                std::to_string(m.size() * rows) + " equations, fewer than the " + std::to_string(p) +
                                " identifiable parameters");
  }
  // The poses must excite every identifiable parameter.
  {
    const Eigen::MatrixXd A = scaled_identification_matrix(model, result.identifiability, m.q);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    qr.setThreshold(1e-9);
    if (qr.rank() < p) {
      std::string names;
      for (int i = static_cast<int>(qr.rank()); i < p; ++i) {
        names += (names.empty() ? "" : ", ") + error_parameter_name(kept[qr.colsPermutation().indices()[i]]);
      }
      throw std::invalid_argument("these poses leave " + std::to_string(p - qr.rank()) +
                                  " parameter(s) unidentifiable (repeated or degenerate poses): " + names +
                                  "; use more varied poses (kinegen plan-poses)");
    }
  }

  auto stacked_residual = [&](const Eigen::VectorXd& eps) {
    Eigen::VectorXd r(rows * m.size());
    for (std::size_t k = 0; k < m.size(); ++k) r.segment(rows * k, rows) = residual(robot, m, k, eps);
    return r;
  };
  auto position_rms = [&](const Eigen::VectorXd& eps) {
    double sum = 0;
    for (std::size_t k = 0; k < m.size(); ++k) sum += residual(robot, m, k, eps).head<3>().squaredNorm();
    return std::sqrt(sum / m.size());
  };
  Eigen::VectorXd eps = Eigen::VectorXd::Zero(count);
  result.rms_before = position_rms(eps);

  if (options.method == CalibrationMethod::Linear) {
    // The seed's method: the identification matrix at the nominal model,
    // residuals from the nonlinear model, iterated until the step vanishes.
    Eigen::MatrixXd G(rows * m.size(), p);
    for (std::size_t k = 0; k < m.size(); ++k) {
      const Eigen::MatrixXd J = robot.error_jacobian(m.q[k]);
      for (int c = 0; c < p; ++c) {
        G.block(rows * k, c, 3, 1) = J.block(0, kept[c], 3, 1);
        if (rows == 6) G.block(rows * k + 3, c, 3, 1) = J.block(3, kept[c], 3, 1) * model.reach();
      }
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(G);
    for (result.iterations = 1; result.iterations <= options.max_iterations; ++result.iterations) {
      const Eigen::VectorXd step = qr.solve(-stacked_residual(eps));
      for (int c = 0; c < p; ++c) eps[kept[c]] += step[c];
      if (step.norm() <= 1e-13 * (1 + eps.norm())) break;
    }
  } else {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(p);
    auto solve = [&](ceres::LossFunction* (*make_loss)(double), double scale) {
      ceres::Problem problem;
      for (std::size_t k = 0; k < m.size(); ++k) {
        problem.AddResidualBlock(new MeasurementCost(robot, m, k, kept), make_loss ? make_loss(scale) : nullptr,
                                 x.data());
      }
      ceres::Solver::Options so;
      so.minimizer_type = ceres::TRUST_REGION;
      so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
      so.linear_solver_type = ceres::DENSE_QR;
      so.max_num_iterations = options.max_iterations;
      so.function_tolerance = 1e-16;
      so.parameter_tolerance = 1e-15;
      so.gradient_tolerance = 1e-16;
      so.logging_type = ceres::SILENT;
      ceres::Solver::Summary summary;
      ceres::Solve(so, &problem, &summary);
      result.iterations += static_cast<int>(summary.iterations.size());
    };
    solve(nullptr, 0);
    if (options.loss != RobustLoss::None) {
      // Iteratively reweighted: the loss scale follows the residuals' robust
      // spread (MAD), re-estimated after each robust fit.
      auto huber = [](double a) -> ceres::LossFunction* { return new ceres::HuberLoss(a); };
      auto cauchy = [](double a) -> ceres::LossFunction* { return new ceres::CauchyLoss(a); };
      for (int round = 0; round < 3; ++round) {
        Eigen::VectorXd full = Eigen::VectorXd::Zero(count);
        for (int c = 0; c < p; ++c) full[kept[c]] = x[c];
        const Eigen::VectorXd r = stacked_residual(full);
        std::vector<double> magnitudes(r.data(), r.data() + r.size());
        for (double& v : magnitudes) v = std::abs(v);
        const double sigma = 1.4826 * median(magnitudes);
        solve(options.loss == RobustLoss::Huber ? +huber : +cauchy, 2.0 * sigma);
      }
    }
    for (int c = 0; c < p; ++c) eps[kept[c]] = x[c];
  }

  result.errors = eps;
  result.rms_after = position_rms(eps);
  const Eigen::VectorXd r = stacked_residual(eps);
  if (options.loss == RobustLoss::None) {
    result.sigma = std::sqrt(r.squaredNorm() / std::max(1, static_cast<int>(r.size()) - p));
  } else {
    std::vector<double> magnitudes(r.data(), r.data() + r.size());
    for (double& v : magnitudes) v = std::abs(v);
    result.sigma = 1.4826 * median(magnitudes);
  }
  Eigen::MatrixXd J(rows * m.size(), p);
  for (std::size_t k = 0; k < m.size(); ++k) J.middleRows(rows * k, rows) = residual_jacobian(robot, m.kind, m.q[k], eps, kept);
  const Eigen::MatrixXd information = J.transpose() * J;
  result.covariance = result.sigma * result.sigma * information.inverse();
  result.stddev = Eigen::VectorXd::Zero(count);
  for (int c = 0; c < p; ++c) {
    result.stddev[kept[c]] = std::sqrt(result.covariance(c, c));
    // Variance inflation: how much correlation with other parameters inflates this one's variance.
    const double inflation = information(c, c) * information.inverse()(c, c);
    if (inflation > 100) {
      result.warnings.push_back(error_parameter_name(kept[c]) + " is poorly observable from these poses (variance "
                                "inflated " + number_text(std::round(inflation)) + "x by correlation); plan poses");
    }
  }
  return result;
}

ErrorStatistics position_errors(const Robot& robot, const Eigen::VectorXd& eps, const Measurements& m) {
  std::vector<double> d;
  for (std::size_t k = 0; k < m.size(); ++k) d.push_back((robot.fk_errors(m.q[k], eps).translation() - m.position[k]).norm());
  ErrorStatistics s;
  if (d.empty()) return s;
  double sum = 0, squares = 0;
  for (double v : d) sum += v, squares += v * v;
  s.mean = sum / d.size();
  s.rms = std::sqrt(squares / d.size());
  s.max = *std::max_element(d.begin(), d.end());
  std::sort(d.begin(), d.end());
  s.p95 = d[std::min(d.size() - 1, static_cast<std::size_t>(std::ceil(0.95 * d.size())) - 1)];
  return s;
}

std::string calibrated_robot_text(const ChainModel& model, const Eigen::VectorXd& errors, const std::string& comment) {
  ChainModel total = model;
  apply_errors(total, errors);
  // The nominal text without an `errors` section written before (always last).
  std::string text = model.source_text;
  const auto at = text.find("\n# Calibrated by kinegen");
  if (at != std::string::npos) text = text.substr(0, at + 1);
  if (!text.empty() && text.back() != '\n') text += "\n";
  const double to_file = model.file_angle_unit == AngleUnit::Degree ? 180.0 / M_PI : 1.0;
  text += "\n# Calibrated by kinegen: " + comment + "\n# Identified error parameters (translations in " +
          to_string(model.length_unit) + ", rotations in " + to_string(model.file_angle_unit) + ").\nerrors:\n";
  for (int i = 0; i < total.errors.size(); ++i) {
    if (total.errors[i] == 0) continue;
    text += "  " + error_parameter_name(i) + ": " + number_text(total.errors[i] * (is_rotation(i) ? to_file : 1.0)) + "\n";
  }
  return text;
}

std::vector<Eigen::VectorXd> plan_poses(const ChainModel& model, Measurement kind, int count, PlanCriterion criterion,
                                        std::uint64_t seed, int candidates) {
  const IdentifiabilityReport report = analyze_identifiability(model, kind);
  const int p = static_cast<int>(report.kept.size());
  const int rows = kind == Measurement::Position ? 3 : 6;
  std::mt19937_64 rng(seed);
  std::vector<Eigen::VectorXd> pool;
  for (int k = 0; k < candidates; ++k) pool.push_back(random_configuration(model, rng));
  const Eigen::MatrixXd A = scaled_identification_matrix(model, report, pool);
  auto block = [&](int k) { return A.middleRows(rows * k, rows); };
  auto score = [&](const Eigen::MatrixXd& M) {
    const Eigen::VectorXd l = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M, Eigen::EigenvaluesOnly).eigenvalues();
    if (criterion == PlanCriterion::O1) return l.array().max(1e-300).log().sum();
    if (criterion == PlanCriterion::O3) return l.minCoeff();
    return 1.0 / (1.0 / l.array().max(1e-300)).sum();
  };
  Eigen::MatrixXd M = 1e-9 * Eigen::MatrixXd::Identity(p, p);
  std::vector<int> chosen;
  std::vector<char> used(candidates, 0);
  // Greedy: the candidate that raises the criterion most (a random subset of
  // candidates per step keeps it fast; D-optimal uses the determinant lemma).
  for (int step = 0; step < count; ++step) {
    const Eigen::MatrixXd Minv = M.inverse();
    int best = -1;
    double best_score = -INFINITY;
    for (int k = 0; k < candidates; ++k) {
      if (used[k]) continue;
      double s;
      if (criterion == PlanCriterion::O1) {
        const Eigen::MatrixXd B = block(k);
        s = std::log((Eigen::MatrixXd::Identity(rows, rows) + B * Minv * B.transpose()).determinant());
      } else {
        if (k % 5 != step % 5) continue;
        s = score(M + block(k).transpose() * block(k));
      }
      if (s > best_score) best_score = s, best = k;
    }
    used[best] = 1;
    chosen.push_back(best);
    M += block(best).transpose() * block(best);
  }
  // One exchange pass: swap a chosen pose for a better unused one.
  double current = score(M);
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const Eigen::MatrixXd without = M - block(chosen[i]).transpose() * block(chosen[i]);
    for (int trial = 0; trial < 40; ++trial) {
      const int k = static_cast<int>(rng() % candidates);
      if (used[k]) continue;
      const Eigen::MatrixXd with = without + block(k).transpose() * block(k);
      const double s = score(with);
      if (s > current) {
        used[chosen[i]] = 0;
        used[k] = 1;
        chosen[i] = k;
        M = with;
        current = s;
        break;
      }
    }
  }
  std::vector<Eigen::VectorXd> result;
  for (int k : chosen) result.push_back(pool[k]);
  return result;
}

}  // namespace kinegen
