// The Robot interface over the numeric reference.
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen {

void Robot::fk_many(const double* q, std::size_t count, double* out) const {
  const int n = model().dof();
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Matrix4d T = fk(Eigen::Map<const Eigen::VectorXd>(q + k * n, n)).matrix();
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(out + 16 * k) = T;
  }
}

void Robot::jacobian_many(const double* q, std::size_t count, double* out) const {
  const int n = model().dof();
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::MatrixXd J = jacobian(Eigen::Map<const Eigen::VectorXd>(q + k * n, n));
    Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>>(out + 6 * n * k, 6, n) = J;
  }
}

void Robot::error_jacobian_many(const double* q, std::size_t count, double* out) const {
  const int n = model().dof(), e = 6 * (n + 1);
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::MatrixXd J = error_jacobian(Eigen::Map<const Eigen::VectorXd>(q + k * n, n));
    Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>>(out + 6 * e * k, 6, e) = J;
  }
}

namespace {

class NumericRobot final : public Robot {
 public:
  explicit NumericRobot(ChainModel model) : model_(std::move(model)) {}
  const ChainModel& model() const override { return model_; }
  const char* backend() const override { return "numeric"; }
  Eigen::Isometry3d fk(const Eigen::VectorXd& q) const override { return numeric::fk(model_, q); }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const override { return numeric::jacobian(model_, q); }
  std::vector<Eigen::Isometry3d> frames(const Eigen::VectorXd& q) const override { return numeric::frames(model_, q); }
  Eigen::Isometry3d fk_errors(const Eigen::VectorXd& q, const Eigen::VectorXd& eps) const override {
    return numeric::fk_errors(model_, q, eps);
  }
  Eigen::MatrixXd error_jacobian(const Eigen::VectorXd& q) const override { return numeric::error_jacobian(model_, q); }
  std::vector<Eigen::Isometry3d> link_transforms(const Eigen::VectorXd& q) const override {
    if (q.size() != model_.dof()) numeric::frames(model_, q);  // throws the size error
    std::vector<Eigen::Isometry3d> links;
    for (int i = 0; i < model_.dof(); ++i) {
      const Joint& j = model_.joints[i];
      links.push_back(j.before * numeric::joint_motion(j, q[i] + j.offset) * j.after);
    }
    return links;
  }

 private:
  ChainModel model_;
};

}  // namespace

std::unique_ptr<Robot> numeric_robot(ChainModel model) { return std::make_unique<NumericRobot>(std::move(model)); }

}  // namespace kinegen
