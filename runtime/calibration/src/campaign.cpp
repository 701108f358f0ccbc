#include "kinegen/calibration/campaign.hpp"

#include "kinegen/kinematics/joint_terms.hpp"

#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/core/limits.hpp"
#include "kinegen/core/value_checks.hpp"

#include <cmath>
#include <stdexcept>

namespace kinegen {

Eigen::VectorXd draw_errors(const ChainModel& model, double translation_sigma, double rotation_sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::VectorXd e(error_parameter_count(model.dof()));
  for (int i = 0; i < e.size(); ++i) e[i] = n(rng) * (is_rotation_parameter(i) ? rotation_sigma : translation_sigma);
  return e;
}

namespace {

// "" or "NAME: REASON, got V" for a value outside [low, high] or not finite.
std::string range_problem(const char* name, double v, double low, double high) {
  if (std::isfinite(v) && v >= low && v <= high) return "";
  return std::string(name) + ": expected a finite value from " + number_text(low) + " to " + number_text(high) + ", got " +
         number_text(v);
}

std::string terms_problem(const JointTerms& t, int dof) {
  for (const Eigen::VectorXd* v : {&t.compliance, &t.sine, &t.cosine}) {
    if (v->size() != 0 && v->size() != dof) return "joint terms: expected one value per joint (" + std::to_string(dof) + ")";
  }
  for (Eigen::Index i = 0; i < t.compliance.size(); ++i) {
    if (auto p = range_problem("compliance", t.compliance[i], -1, 1); !p.empty()) return p;
  }
  for (const Eigen::VectorXd* v : {&t.sine, &t.cosine}) {
    for (Eigen::Index i = 0; i < v->size(); ++i) {
      if (auto p = range_problem("harmonics", (*v)[i], -limits::kMaxAngle, limits::kMaxAngle); !p.empty()) return p;
    }
  }
  return "";
}

}  // namespace

std::string simulation_problem(const ChainModel& model, const Eigen::VectorXd& truth,
                               const std::vector<Eigen::VectorXd>& configurations, const SimulationOptions& options) {
  if (auto p = range_problem("noise", options.noise, 0, 1e6); !p.empty()) return p;
  if (options.rotation_noise >= 0 || !std::isfinite(options.rotation_noise)) {
    if (auto p = range_problem("rotation noise", options.rotation_noise, 0, 1); !p.empty()) return p;
  }
  if (auto p = range_problem("outlier fraction", options.outlier_fraction, 0, 1); !p.empty()) return p;
  if (auto p = range_problem("outlier size", options.outlier_size, 0, 1e6); !p.empty()) return p;
  if (auto p = terms_problem(options.terms, model.dof()); !p.empty()) return p;
  if (truth.size() != error_parameter_count(model.dof())) {
    return "truth: expected " + std::to_string(error_parameter_count(model.dof())) + " error parameters, got " +
           std::to_string(truth.size());
  }
  for (Eigen::Index i = 0; i < truth.size(); ++i) {
    const double max = is_rotation_parameter(static_cast<int>(i)) ? limits::kMaxAngle : length_value_max(model);
    const std::string p =
        limits::range_problem(truth[i], max, is_rotation_parameter(static_cast<int>(i)) ? "rad" : to_string(model.length_unit));
    if (!p.empty()) return "truth: " + error_parameter_name(static_cast<int>(i)) + " " + p + ", got " + number_text(truth[i]);
  }
  for (std::size_t k = 0; k < configurations.size(); ++k) {
    if (configurations[k].size() != model.dof()) {
      return "configuration " + std::to_string(k) + ": expected " + std::to_string(model.dof()) + " joint values, got " +
             std::to_string(configurations[k].size());
    }
    const std::string p = configuration_problem(model, configurations[k].data(), 1);
    if (!p.empty()) return "configuration " + std::to_string(k) + ": " + p;
  }
  return "";
}

Measurements simulate_measurements(const Robot& robot, const Eigen::VectorXd& truth,
                                   const std::vector<Eigen::VectorXd>& configurations, const SimulationOptions& options,
                                   std::mt19937_64& rng) {
  if (const std::string p = simulation_problem(robot.model(), truth, configurations, options); !p.empty()) {
    throw std::invalid_argument("simulate: " + p);
  }
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  const double reach = robot.model().reach();
  Measurements m;
  m.kind = options.kind;
  for (const auto& q : configurations) {
    const Eigen::Isometry3d T = robot.fk_errors(effective_joints(robot.model(), options.terms, q), truth);
    Eigen::Vector3d p = T.translation() + options.noise * Eigen::Vector3d(n(rng), n(rng), n(rng));
    if (options.outlier_fraction > 0 && u(rng) < options.outlier_fraction) {
      p += options.outlier_size * Eigen::Vector3d(n(rng), n(rng), n(rng));
    }
    m.q.push_back(q);
    m.position.push_back(p);
    if (options.kind == Measurement::Pose) {
      const double sigma = options.rotation_noise >= 0 ? options.rotation_noise : options.noise / reach;
      const Eigen::Vector3d noise = sigma * Eigen::Vector3d(n(rng), n(rng), n(rng));
      m.rotation.push_back(so3::log(so3::exp(noise) * T.linear()));
    }
  }
  return m;
}

}  // namespace kinegen
