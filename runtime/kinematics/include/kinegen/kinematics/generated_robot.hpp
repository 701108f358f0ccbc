// GeneratedRobot<G>: the Robot interface over one robot's generated code (the
// struct kinegen_add_robot emits), for any program that compiles it in: the
// run-time registry (kinegen/registry/registry.hpp), the tests, a user's project.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <cstddef>

#include "kinegen/codegen/batch.hpp"
#include "kinegen/kinematics/batch_kernels.hpp"
#include "kinegen/codegen/pose.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen {

template <class Generated>
class GeneratedRobot final : public Robot {
 public:
  // `kernels`: the batch kernels compiled for this CPU's level (the registry's);
  // without them the batch calls use this program's own instantiation.
  explicit GeneratedRobot(ChainModel model, const BatchKernels* kernels = nullptr)
      : model_(std::move(model)), kernels_(kernels) {}
  const ChainModel& model() const override { return model_; }
  const char* backend() const override { return "generated"; }
  const JointTerms* applied_terms() const override { return Generated::kJointTerms ? &model_.joint_terms : nullptr; }
  Eigen::Isometry3d fk(const Eigen::VectorXd& q) const override { return to_isometry(Generated::template fk<double>(joints(q))); }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const override { return Generated::template jacobian<double>(joints(q)); }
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
  // Whole blocks of W configurations through the kernels (the registry's,
  // chosen for this CPU, or this program's own instantiation), the remainder
  // one configuration at a time.
  void fk_many(const double* q, std::size_t count, double* out) const override {
    const std::size_t done = blocks(count, kernels_ ? kernels_->fk : &Own::fk, q, out);
    for (std::size_t k = done; k < count; ++k) {
      const Pose<double> pose = Generated::template fk<double>(row(q, k));
      Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(out + 16 * k) = to_isometry(pose).matrix();
    }
  }
  void jacobian_many(const double* q, std::size_t count, double* out) const override {
    constexpr int n = Generated::kDof;
    const std::size_t done = blocks(count, kernels_ ? kernels_->jacobian : &Own::jacobian, q, out);
    for (std::size_t k = done; k < count; ++k) {
      Eigen::Map<Eigen::Matrix<double, 6, n, n == 1 ? Eigen::ColMajor : Eigen::RowMajor>>(out + 6 * n * k) =
          Generated::template jacobian<double>(row(q, k));
    }
  }
  void error_jacobian_many(const double* q, std::size_t count, double* out) const override {
    constexpr int e = Generated::kErrorParameters;
    const std::size_t done = blocks(count, kernels_ ? kernels_->error_jacobian : &Own::error_jacobian, q, out);
    for (std::size_t k = done; k < count; ++k) {
      Eigen::Map<Eigen::Matrix<double, 6, e, Eigen::RowMajor>>(out + 6 * e * k) =
          Generated::template error_jacobian_pose<double>(row(q, k));
    }
  }
  IsaLevel batch_level() const override { return kernels_ ? kernels_->level : kOwnLevel; }
  std::optional<std::vector<IkSolution>> analytic_ik(const Eigen::Isometry3d& target, const Eigen::VectorXd& current,
                                                     double tolerance, std::string* note = nullptr) const override {
    if constexpr (Generated::kAnalyticIk) {
      const auto found = Generated::ik(to_pose(target), joints(current), tolerance);
      if (note && found.exact_reason) *note = found.exact_reason;
      if (found.failure) return std::nullopt;  // the run-time solver then says why, and searches numerically
      return std::vector<IkSolution>(found.begin(), found.end());
    } else {
      (void)note;
      return std::nullopt;
    }
  }
  std::string_view analytic_ik_method() const override {
    if constexpr (Generated::kAnalyticIk) {
      return Generated::kIkMethod;
    } else {
      return {};
    }
  }

 private:
  using Own = batch_blocks<Generated, kNativeBatchWidth>;
  static constexpr IsaLevel kOwnLevel = isa_level_of_width(kNativeBatchWidth);
  using Kernel = void (*)(const double*, std::size_t, double*);
  // Runs the kernel over the whole blocks of `count`; returns how many configurations it did.
  std::size_t blocks(std::size_t count, Kernel kernel, const double* q, double* out) const {
    const std::size_t width = kernels_ ? static_cast<std::size_t>(kernels_->width) : kNativeBatchWidth;
    const std::size_t whole = count / width;
    if (whole > 0) kernel(q, whole, out);
    return whole * width;
  }
  static Eigen::Map<const typename Generated::template JointVector<double>> row(const double* q, std::size_t k) {
    return Eigen::Map<const typename Generated::template JointVector<double>>(q + k * Generated::kDof);
  }
  typename Generated::template JointVector<double> joints(const Eigen::VectorXd& q) const {
    if (q.size() != Generated::kDof) {
      throw std::invalid_argument("robot '" + model_.name + "' has " + std::to_string(Generated::kDof) + " joints, got " +
                                  std::to_string(q.size()) + " joint values");
    }
    return q;
  }
  ChainModel model_;
  const BatchKernels* kernels_;
};

}  // namespace kinegen
