// A simulated ball pushed into sockets by a true arm (MUKCa's two-socket tool),
// for the fixed-point tests: each row's configuration holds the true tool at
// its socket, off its centre by the play.
#pragma once

#include <optional>
#include <random>
#include <string>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/io/point_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen::testing {

inline bool within_limits(const ChainModel& model, const Eigen::VectorXd& q) {
  for (int i = 0; i < model.dof(); ++i) {
    if (q[i] < model.joints[i].lower || q[i] > model.joints[i].upper) return false;
  }
  return true;
}

// A configuration of the true arm (errors eps) whose tool point is `target`, from q.
inline std::optional<Eigen::VectorXd> hold(const ChainModel& model, const Eigen::VectorXd& eps, const Eigen::Vector3d& target,
                                           Eigen::VectorXd q) {
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d e = target - numeric::fk_errors(model, q, eps).translation();
    if (e.norm() < 1e-9 * model.reach()) return within_limits(model, q) ? std::optional(q) : std::nullopt;
    q += linalg::min_norm_solve(numeric::jacobian(model, q).topRows(3), e);
  }
  return std::nullopt;
}

// The true arm's ball pushed into sockets "<tag>0" and "<tag>1" (50 mm apart,
// the pair placed at random in reach) in `per_socket` configurations each;
// each row sits off the socket centre by the play (RMS distance). The
// configurations start from random ones, or from plan_point_poses (planned
// on the nominal model), and the true arm is pushed into the socket from there.
inline void add_sockets(const ChainModel& model, const Eigen::VectorXd& eps, const std::string& tag, int per_socket, double play,
                        bool planned, std::mt19937_64& rng, PointContacts& out) {
  const double mm = model.length_unit == LengthUnit::Millimetre ? 1 : 1e-3;
  std::normal_distribution<double> normal(0, 1);
  while (true) {
    const Eigen::Vector3d c0 = numeric::fk_errors(model, random_configuration(model, rng), eps).translation();
    const Eigen::Vector3d c1 = c0 + 50 * mm * Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    std::vector<std::vector<Eigen::VectorXd>> starts(2);
    try {
      if (planned) starts = plan_point_poses(model, {{tag + "0", c0}, {tag + "1", c1}}, per_socket, rng());
    } catch (const std::invalid_argument&) {
      continue;  // a socket out of reach: place the pair again
    }
    PointContacts trial = out;
    for (int s = 0; s < 2; ++s) {
      trial.names.push_back(tag + std::to_string(s));
      int found = 0;
      for (int attempt = 0; attempt < 40 * per_socket && found < per_socket; ++attempt) {
        const Eigen::Vector3d off = play / std::sqrt(3.0) * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
        const Eigen::VectorXd start = planned ? starts[s][found] : random_configuration(model, rng);
        const auto q = hold(model, eps, (s ? c1 : c0) + off, start);
        if (!q) {
          if (planned) break;
          continue;
        }
        trial.q.push_back(*q);
        trial.point.push_back(static_cast<int>(trial.names.size()) - 1);
        trial.line.push_back(0);
        ++found;
      }
      if (found < per_socket) break;
    }
    if (trial.names.size() == out.names.size() + 2 && static_cast<int>(trial.size() - out.size()) == 2 * per_socket) {
      out = trial;
      return;
    }
  }
}

}  // namespace kinegen::testing
