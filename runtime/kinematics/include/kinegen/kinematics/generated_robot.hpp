// GeneratedRobot<G>: the Robot interface over one robot's generated code (the
// struct kinegen_add_robot emits), for any program that compiles it in: the
// run-time registry (kinegen/registry/registry.hpp), the tests, a user's project.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

#include "kinegen/codegen/pose.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen {

template <class Generated>
class GeneratedRobot final : public Robot {
 public:
  explicit GeneratedRobot(ChainModel model) : model_(std::move(model)) {}
  const ChainModel& model() const override { return model_; }
  const char* backend() const override { return "generated"; }
  Eigen::Isometry3d fk(const Eigen::VectorXd& q) const override {
    return to_isometry(Generated::template fk<double>(joints(q)));
  }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const override {
    return Generated::template jacobian<double>(joints(q));
  }
  std::vector<Eigen::Isometry3d> frames(const Eigen::VectorXd& q) const override {
    std::vector<Eigen::Isometry3d> result;
    for (const auto& pose : Generated::template frames<double>(joints(q))) result.push_back(to_isometry(pose));
    return result;
  }
  Eigen::Isometry3d fk_errors(const Eigen::VectorXd& q, const Eigen::VectorXd& eps) const override {
    if (eps.size() != Generated::kErrorParameters) {
      throw std::invalid_argument("robot '" + model_.name + "' has " + std::to_string(Generated::kErrorParameters) +
                                  " error parameters, got " + std::to_string(eps.size()));
    }
    return to_isometry(Generated::template fk_errors<double>(joints(q), eps));
  }
  Eigen::MatrixXd error_jacobian(const Eigen::VectorXd& q) const override {
    return Generated::template error_jacobian_pose<double>(joints(q));
  }
  std::vector<Eigen::Isometry3d> link_transforms(const Eigen::VectorXd& q) const override {
    std::vector<Eigen::Isometry3d> links;
    for (const auto& pose : Generated::template link_transforms<double>(joints(q))) links.push_back(to_isometry(pose));
    return links;
  }
  std::optional<std::vector<IkSolution>> analytic_ik(const Eigen::Isometry3d& target, const Eigen::VectorXd& current,
                                                     double tolerance) const override {
    if constexpr (Generated::kAnalyticIk) {
      const auto found = Generated::ik(to_pose(target), joints(current), tolerance);
      return std::vector<IkSolution>(found.begin(), found.end());
    } else {
      return std::nullopt;
    }
  }

 private:
  typename Generated::template JointVector<double> joints(const Eigen::VectorXd& q) const {
    if (q.size() != Generated::kDof) {
      throw std::invalid_argument("robot '" + model_.name + "' has " + std::to_string(Generated::kDof) +
                                  " joints, got " + std::to_string(q.size()) + " joint values");
    }
    return q;
  }
  ChainModel model_;
};

}  // namespace kinegen
